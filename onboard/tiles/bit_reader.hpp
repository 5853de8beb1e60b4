// LSB-first bit reader over a caller-owned byte range; reading past the end
// sets overrun() instead of touching memory outside the range.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidepath {

class BitReader {
public:
    BitReader(const std::uint8_t* bytes, std::size_t size_bytes) : bytes_(bytes), size_bytes_(size_bytes) {}

    // Returns the next `count` (<= 24) bits as an unsigned value, LSB first.
    std::uint32_t read_bits(std::uint32_t count) {
        std::uint32_t value = 0;
        for (std::uint32_t i = 0; i < count; ++i) value |= static_cast<std::uint32_t>(read_bit()) << i;
        return value;
    }

    // Returns the next bit (0 on overrun, which is then flagged).
    std::uint32_t read_bit() {
        const std::size_t byte_index = bit_position_ >> 3;
        if (byte_index >= size_bytes_) {
            overrun_ = true;
            return 0;
        }
        const std::uint32_t bit = (bytes_[byte_index] >> (bit_position_ & 7u)) & 1u;
        ++bit_position_;
        return bit;
    }

    // Counts one-bits up to the first zero-bit or `limit` ones, consuming them
    // (and the terminating zero when it came first).
    std::uint32_t read_unary(std::uint32_t limit) {
        std::uint32_t ones = 0;
        while (ones < limit) {
            if (read_bit() == 0u) return ones;
            if (overrun_) return ones;
            ++ones;
        }
        return ones;
    }

    bool overrun() const { return overrun_; }
    std::size_t bit_position() const { return bit_position_; }

private:
    const std::uint8_t* bytes_;
    std::size_t size_bytes_;
    std::size_t bit_position_ = 0;
    bool overrun_ = false;
};

}  // namespace glidepath
