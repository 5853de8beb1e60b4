#include <doctest/doctest.h>
#include <zlib.h>

#include <random>
#include <vector>

#include "glidepath/crc32.hpp"

TEST_CASE("the shared CRC-32 equals zlib's crc32 on random buffers") {
    std::mt19937 random(12345);
    for (std::size_t size : {0u, 1u, 7u, 256u, 4097u, 100000u}) {
        std::vector<std::uint8_t> bytes(size);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(random());
        const uLong expected = ::crc32(::crc32(0L, Z_NULL, 0), bytes.data(), static_cast<uInt>(bytes.size()));
        CAPTURE(size);
        CHECK(glidepath::crc32(bytes.data(), bytes.size()) == expected);
    }
    // Continuing a CRC over two pieces equals one pass.
    std::vector<std::uint8_t> bytes(1000, 0x5A);
    const std::uint32_t whole = glidepath::crc32(bytes.data(), bytes.size());
    CHECK(glidepath::crc32_update(glidepath::crc32(bytes.data(), 300), bytes.data() + 300, 700) == whole);
}
