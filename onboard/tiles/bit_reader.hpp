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
        if (count == 0) return 0;
        const std::size_t byte_index = bit_position_ >> 3;
        if (byte_index + 4 <= size_bytes_) {  // the bits are within the next four bytes (7 + 24 <= 32)
            const std::uint32_t window = load_le32(bytes_ + byte_index) >> (bit_position_ & 7u);
            bit_position_ += count;
            return window & ((std::uint32_t{1} << count) - 1u);
        }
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
        // Whole runs of ones 25 bits at a time while four bytes remain.
        while (ones < limit && (bit_position_ >> 3) + 4 <= size_bytes_) {
            const std::uint32_t window = (load_le32(bytes_ + (bit_position_ >> 3)) >> (bit_position_ & 7u)) & 0x1FFFFFFu;
            std::uint32_t run = 0;  // ones at the bottom of the window
            while (run < 25u && ((window >> run) & 1u)) ++run;
            if (run > limit - ones) run = limit - ones;
            ones += run;
            bit_position_ += run;
            if (run < 25u) {
                if (ones == limit) return ones;
                ++bit_position_;  // the terminating zero
                return ones;
            }
        }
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
    static std::uint32_t load_le32(const std::uint8_t* p) {
        return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
               static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
    }

    const std::uint8_t* bytes_;
    std::size_t size_bytes_;
    std::size_t bit_position_ = 0;
    bool overrun_ = false;
};

}  // namespace glidepath
