#include "ingest/lz4_blocks.hpp"

#include <lz4.h>

#include "common/input_error.hpp"

namespace glidepath::slocum {

std::vector<std::uint8_t> decompress_lz4_blocks(const std::vector<std::uint8_t>& compressed, const std::string& name,
                                                std::vector<std::size_t>* block_starts) {
    // Reserved once for every block at its largest: no copy while growing.
    std::size_t blocks = 0;
    for (std::size_t scan = 0; scan + 2 <= compressed.size(); ++blocks) {
        scan += 2 + ((std::size_t{compressed[scan]} << 8) | compressed[scan + 1]);
    }
    std::vector<std::uint8_t> plain;
    plain.reserve((blocks + 1) * kMaxLz4BlockBytes);
    std::size_t at = 0, block = 0;
    while (at < compressed.size()) {
        if (compressed.size() - at < 2) {
            throw InputError(name + ": compressed block " + std::to_string(block) + " at byte " + std::to_string(at) +
                             " is cut short (no room for its 2-byte length)");
        }
        const std::size_t length = (std::size_t{compressed[at]} << 8) | compressed[at + 1];
        if (length == 0 || compressed.size() - at - 2 < length) {
            throw InputError(name + ": compressed block " + std::to_string(block) + " at byte " + std::to_string(at) +
                             (length == 0 ? " has length 0" : " is cut short: it says " + std::to_string(length) +
                                                                 " bytes, the file has " +
                                                                 std::to_string(compressed.size() - at - 2)));
        }
        const std::size_t before = plain.size();
        if (block_starts != nullptr) block_starts->push_back(before);
        plain.resize(before + kMaxLz4BlockBytes);
        const int produced = LZ4_decompress_safe(reinterpret_cast<const char*>(compressed.data() + at + 2),
                                                 reinterpret_cast<char*>(plain.data() + before), static_cast<int>(length),
                                                 static_cast<int>(kMaxLz4BlockBytes));
        if (produced < 0) {
            throw InputError(name + ": compressed block " + std::to_string(block) + " at byte " + std::to_string(at) +
                             " is damaged (LZ4 cannot decompress its " + std::to_string(length) + " bytes)");
        }
        plain.resize(before + static_cast<std::size_t>(produced));
        at += 2 + length;
        ++block;
    }
    return plain;
}

}  // namespace glidepath::slocum
