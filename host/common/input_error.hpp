// The host tools' error for bad input: the message names the file, the
// variable or the field, and what is wrong. Commands turn it into a non-zero
// exit with that message.
#pragma once

#include <stdexcept>
#include <string>

namespace glidepath {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace glidepath
