#include "ingest/plane_coder.hpp"

namespace glidepath {

std::uint64_t rice_bits(std::uint32_t code, std::uint32_t k) {
    const std::uint32_t quotient = code >> k;
    if (quotient >= tile::kRiceEscapeQuotient) return tile::kRiceEscapeQuotient + tile::kRiceEscapeBits;
    return quotient + 1u + k;
}

void write_rice(BitWriter& writer, std::uint32_t code, std::uint32_t k) {
    const std::uint32_t quotient = code >> k;
    if (quotient >= tile::kRiceEscapeQuotient) {
        writer.write_ones(tile::kRiceEscapeQuotient);
        writer.write_bits(code, tile::kRiceEscapeBits);
        return;
    }
    writer.write_ones(quotient);
    writer.write_bit(0);
    writer.write_bits(code & ((1u << k) - 1u), k);
}

std::pair<std::uint32_t, std::uint64_t> best_rice(const std::vector<std::uint32_t>& codes) {
    std::uint32_t best_k = 0;
    std::uint64_t best_bits = UINT64_MAX;
    for (std::uint32_t k = 0; k < (1u << tile::kRiceParameterBits); ++k) {
        std::uint64_t bits = 0;
        for (std::uint32_t code : codes) bits += rice_bits(code, k);
        if (bits < best_bits) {
            best_bits = bits;
            best_k = k;
        }
    }
    return {best_k, best_bits};
}

void write_plane(BitWriter& writer, bool difference, const std::vector<std::uint32_t>& median_codes,
                 const std::vector<std::uint32_t>& planar_codes) {
    const auto [median_k, median_bits] = best_rice(median_codes);
    const auto [planar_k, planar_bits] = best_rice(planar_codes);
    const bool planar = planar_bits < median_bits;
    const std::vector<std::uint32_t>& codes = planar ? planar_codes : median_codes;
    const std::uint32_t k = planar ? planar_k : median_k;
    writer.write_bit(difference ? 1u : 0u);
    writer.write_bit(planar ? 1u : 0u);
    writer.write_bits(k, tile::kRiceParameterBits);
    for (std::uint32_t code : codes) write_rice(writer, code, k);
}

}  // namespace glidepath
