// Small text helpers the host's parsers share.
#pragma once

#include <cctype>
#include <string>

namespace glidepath {

// `text` with ASCII letters in lower case.
inline std::string to_lower(std::string text) {
    for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

// `text` without leading and trailing blanks (space, tab, CR, LF).
inline std::string trim_blanks(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

}  // namespace glidepath
