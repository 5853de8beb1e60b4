#include "base/text_lines.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace glidepath {

TextLine next_text_line(const char* text, std::size_t size, std::size_t& pos) {
    TextLine line;
    int word = -1;
    std::size_t length = 0;
    bool in_word = false, comment = false;
    for (; pos < size && text[pos] != '\n'; ++pos) {
        const char c = text[pos];
        if (comment) continue;
        if (c == '#') {
            comment = true;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r') {
            in_word = false;
            continue;
        }
        if (!in_word) {
            in_word = true;
            if (++word >= kMaxLineWords) {
                line.too_long = true;
                continue;
            }
            length = 0;
        }
        if (word < kMaxLineWords) {
            if (length + 1 >= kMaxWordBytes) {
                line.too_long = true;
                continue;
            }
            line.words[word][length++] = c;
            line.words[word][length] = '\0';
        }
    }
    if (pos < size) ++pos;  // the newline
    line.count = word + 1 > kMaxLineWords ? kMaxLineWords : word + 1;
    return line;
}

bool is_format_line(const TextLine& line, const char* name) {
    return line.count == 2 && std::strcmp(line.words[0], "format") == 0 && std::strcmp(line.words[1], name) == 0;
}

bool decimal_number(const char* word, double& out) {
    for (const char* c = word; *c != '\0'; ++c) {
        const bool decimal = (*c >= '0' && *c <= '9') || *c == '-' || *c == '+' || *c == '.' || *c == 'e' || *c == 'E';
        if (!decimal) return false;
    }
    char* end = nullptr;
    const double value = std::strtod(word, &end);
    if (end == word || *end != '\0' || !std::isfinite(value)) return false;
    out = value;
    return true;
}

}  // namespace glidepath
