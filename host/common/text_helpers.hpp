// Small text helpers the host's parsers share.
#pragma once

#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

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

// `value` with `decimals` digits after the point ("%.*f").
inline std::string fixed_text(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

// `value` in the shortest of fixed and exponent form, to `significant` digits.
inline std::string number_text(double value, int significant = 6) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", significant, value);
    return text;
}

// `text` as one CSV cell (RFC 4180): quoted, its quotes doubled, when it
// holds a comma, a quote or a line break; else as it is.
inline std::string csv_cell(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// True if `part` occurs in `text`.
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// `text` split at blanks into words.
inline std::vector<std::string> split_words(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            if (!word.empty()) words.push_back(word);
            word.clear();
        } else {
            word += c;
        }
    }
    if (!word.empty()) words.push_back(word);
    return words;
}

}  // namespace glidepath
