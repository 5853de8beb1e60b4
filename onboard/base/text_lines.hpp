// The line reader behind the onboard's text inputs (mission plan, surfacing
// state, DAC history): whitespace-separated words, '#' comments, decimal
// numbers only. In place, no heap.
#pragma once

#include <cstddef>

namespace glidepath {

inline constexpr int kMaxLineWords = 12;
inline constexpr std::size_t kMaxWordBytes = 64;

// One line split into at most kMaxLineWords words.
struct TextLine {
    char words[kMaxLineWords][kMaxWordBytes] = {};
    int count = 0;
    bool too_long = false;  // more words, or a longer word, than fit
};

// Reads the line starting at text[pos]; advances pos past its newline.
TextLine next_text_line(const char* text, std::size_t size, std::size_t& pos);

// True if `line` is "format NAME" (the first line of every onboard text file).
bool is_format_line(const TextLine& line, const char* name);

// Decimal only (digits, sign, point, exponent), as GliderDOS and science-bay
// scripts write numbers: strtod alone would also take hex, inf and nan.
bool decimal_number(const char* word, double& out);

}  // namespace glidepath
