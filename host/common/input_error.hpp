// The host tools' two error channels: InputError for what bad input can
// cause (the message names the file, the variable or the field, and what is
// wrong; exit 2), InternalError for a broken invariant of glidepath's own
// (a bug; exit 3). Commands turn them into the exit codes the README gives.
#pragma once

#include <stdexcept>
#include <string>

namespace glidepath {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class InternalError : public std::logic_error {
public:
    explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

}  // namespace glidepath
