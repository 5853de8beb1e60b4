// Cosine and sine of a phase given in cycles, from a 256-entry table with
// linear interpolation: within 7.6e-5 of std::cos/std::sin, for a few
// instructions instead of a libm call. For harmonics evaluated at every
// current sample (the estimate's tides); no heap, no state.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

namespace glidepath {

namespace cycle_cosine_detail {

inline constexpr int kEntries = 256;  // a power of two: the quarter-cycle shift is a mask

// cos(2 pi k / kEntries) by Taylor series about the nearest multiple of a quarter cycle (exact to ~1e-16).
constexpr double cosine_at(int k) {
    constexpr double kTwoPi = 6.283185307179586476925;
    const int quarter = (k + kEntries / 8) / (kEntries / 4);  // nearest quarter cycle: 0..4
    const double x = kTwoPi * (static_cast<double>(k) / kEntries - 0.25 * quarter);  // |x| <= pi/4
    double cos_x = 1.0, sin_x = x, term_c = 1.0, term_s = x;
    for (int n = 1; n < 12; ++n) {
        term_c *= -x * x / ((2 * n - 1) * (2 * n));
        term_s *= -x * x / ((2 * n) * (2 * n + 1));
        cos_x += term_c;
        sin_x += term_s;
    }
    switch (quarter % 4) {
        case 0: return cos_x;
        case 1: return -sin_x;
        case 2: return -cos_x;
        default: return sin_x;
    }
}

constexpr std::array<double, kEntries + 1> make_table() {
    std::array<double, kEntries + 1> table{};
    for (int k = 0; k <= kEntries; ++k) table[static_cast<std::size_t>(k)] = cosine_at(k);
    return table;
}

inline constexpr std::array<double, kEntries + 1> kCosines = make_table();

}  // namespace cycle_cosine_detail

struct CosineSine {
    double cos = 1.0, sin = 0.0;
};

// cos and sin of 2 pi `cycles` (any finite value; |cycles| below ~1e9 keeps
// the fraction to 1e-7 of a cycle).
inline CosineSine cycle_cosine_sine(double cycles) {
    using namespace cycle_cosine_detail;
    const double position = (cycles - std::floor(cycles)) * kEntries;  // [0, kEntries]
    int index = static_cast<int>(position);
    if (index >= kEntries) index = kEntries - 1;
    const double f = position - index;
    // sin(a) = cos(a - a quarter cycle).
    const int sine_index = (index + 3 * kEntries / 4) & (kEntries - 1);
    const auto at = [&](int k) { return kCosines[static_cast<std::size_t>(k)] + f * (kCosines[static_cast<std::size_t>(k) + 1] - kCosines[static_cast<std::size_t>(k)]); };
    return CosineSine{at(index), at(sine_index)};
}

}  // namespace glidepath
