// Counts heap allocations made by the test binary: every operator new, and
// every malloc/calloc/realloc (the binary links with -Wl,--wrap for those),
// so a test can prove that a call allocates nothing.
#pragma once

namespace glidepath::test {

// Total allocations since the program started.
long allocation_count();

// Allocations made while an instance lives.
class AllocationScope {
public:
    AllocationScope() : start_(allocation_count()) {}
    long allocations() const { return allocation_count() - start_; }

private:
    long start_;
};

}  // namespace glidepath::test
