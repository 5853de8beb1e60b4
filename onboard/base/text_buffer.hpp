// printf-style text appended into caller-provided storage: no heap, and a
// text that does not fit is reported, never silently cut into a file.
#pragma once

#include <cstdarg>
#include <cstddef>
#include <cstdio>

namespace glidepath {

class TextBuffer {
public:
    // Writes into out[0, capacity); the text is always NUL-terminated.
    TextBuffer(char* out, std::size_t capacity) : out_(out), capacity_(capacity) {
        if (capacity_ > 0) out_[0] = '\0';
    }

    // Appends; false (and overflowed() from then on) if it did not fit.
    // C-style variadic on purpose: the compiler checks format and arguments.
    __attribute__((format(printf, 2, 3))) bool append(const char* format, ...) {  // NOLINT(cert-dcl50-cpp)
        if (overflowed_ || capacity_ == 0) {
            overflowed_ = true;
            return false;
        }
        va_list arguments;
        va_start(arguments, format);
        const int n = std::vsnprintf(out_ + used_, capacity_ - used_, format, arguments);
        va_end(arguments);
        if (n < 0 || used_ + static_cast<std::size_t>(n) >= capacity_) {
            overflowed_ = true;
            return false;
        }
        used_ += static_cast<std::size_t>(n);
        return true;
    }

    const char* c_str() const { return out_; }
    std::size_t size() const { return used_; }
    bool overflowed() const { return overflowed_; }

private:
    char* out_;
    std::size_t capacity_;
    std::size_t used_ = 0;
    bool overflowed_ = false;
};

}  // namespace glidepath
