// The host side of the tiles' plane code (shared/glidepath/tile_format.hpp):
// bit writing, Rice coding and the cheapest predictor/Rice parameter for one
// plane of values, shared by the version-1 and version-2 encoders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "glidepath/tile_format.hpp"

namespace glidepath {

// LSB-first bit writer into a growing byte vector.
class BitWriter {
public:
    void write_bits(std::uint32_t value, std::uint32_t count) {
        for (std::uint32_t i = 0; i < count; ++i) write_bit((value >> i) & 1u);
    }
    void write_bit(std::uint32_t bit) {
        if ((bit_count_ & 7u) == 0) bytes_.push_back(0);
        if (bit) bytes_.back() = static_cast<std::uint8_t>(bytes_.back() | (1u << (bit_count_ & 7u)));
        ++bit_count_;
    }
    void write_ones(std::uint32_t count) {
        for (std::uint32_t i = 0; i < count; ++i) write_bit(1);
    }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }

private:
    std::vector<std::uint8_t> bytes_;
    std::size_t bit_count_ = 0;
};

// Bits needed to Rice-code `code` with parameter k (with the escape).
std::uint64_t rice_bits(std::uint32_t code, std::uint32_t k);

void write_rice(BitWriter& writer, std::uint32_t code, std::uint32_t k);

// Best Rice parameter and its cost in bits for a list of codes.
std::pair<std::uint32_t, std::uint64_t> best_rice(const std::vector<std::uint32_t>& codes);

// The cells of one block, [x0, x1) x [y0, y1).
struct PlaneBounds {
    std::size_t x0, x1, y0, y1;
};

// Residual codes of one plane, in raster order of the cells where
// valid(x, y), predicted from neighbours' field(x, y) as the decoder does.
template <class Valid, class Field>
std::vector<std::uint32_t> plane_residual_codes(const PlaneBounds& b, Valid valid, Field field, bool planar) {
    std::vector<std::uint32_t> codes;
    for (std::size_t y = b.y0; y < b.y1; ++y) {
        for (std::size_t x = b.x0; x < b.x1; ++x) {
            if (!valid(x, y)) continue;
            const bool has_a = x > b.x0 && valid(x - 1, y);
            const bool has_b = y > b.y0 && valid(x, y - 1);
            const bool has_c = has_a && has_b && valid(x - 1, y - 1);
            const std::int32_t prediction =
                tile::predict_from_neighbours(planar, has_a, has_a ? field(x - 1, y) : 0, has_b, has_b ? field(x, y - 1) : 0,
                                              has_c, has_c ? field(x - 1, y - 1) : 0);
            codes.push_back(tile::zigzag_encode(field(x, y) - prediction));
        }
    }
    return codes;
}

// Writes one plane (field bit, predictor bit, Rice parameter, residuals)
// with the cheaper of the two predictors for the given field.
void write_plane(BitWriter& writer, bool difference, const std::vector<std::uint32_t>& median_codes,
                 const std::vector<std::uint32_t>& planar_codes);

}  // namespace glidepath
