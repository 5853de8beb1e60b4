#include <doctest/doctest.h>

#include <cstdint>

#include "tiles/bit_reader.hpp"

using glidepath::BitReader;

TEST_CASE("bit reader reads least significant bits first") {
    const std::uint8_t bytes[] = {0b10110010, 0b00000001};
    BitReader bits(bytes, sizeof bytes);
    CHECK(bits.read_bit() == 0u);
    CHECK(bits.read_bit() == 1u);
    CHECK(bits.read_bits(3) == 0b100u);  // bits 2..4 of 0b10110010
    CHECK(bits.read_bits(4) == 0b1101u); // bits 5..7, then bit 0 of the next byte
    CHECK_FALSE(bits.overrun());
    CHECK(bits.bit_position() == 9u);
}

TEST_CASE("bit reader counts unary runs and stops at the limit") {
    const std::uint8_t bytes[] = {0b00000111, 0xFF};
    BitReader bits(bytes, sizeof bytes);
    CHECK(bits.read_unary(24) == 3u);  // three ones, then the zero is consumed
    CHECK(bits.bit_position() == 4u);
    BitReader capped(bytes + 1, 1);
    CHECK(capped.read_unary(5) == 5u);  // limit reached, nothing more consumed
    CHECK(capped.bit_position() == 5u);
}

TEST_CASE("bit reader flags reading past the end instead of reading memory") {
    const std::uint8_t bytes[] = {0xFF};
    BitReader bits(bytes, sizeof bytes);
    CHECK(bits.read_bits(8) == 0xFFu);
    CHECK_FALSE(bits.overrun());
    CHECK(bits.read_bit() == 0u);
    CHECK(bits.overrun());
}
