#include "tiles/tile_update.hpp"

#include <cstring>

#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_update_format.hpp"

namespace glidepath {

namespace {

namespace u = tile_update;

UpdateOutcome outcome(UpdateStatus status, const char* what) {
    UpdateOutcome o;
    o.status = status;
    o.what = what;
    return o;
}

struct UpdateLayout {
    std::uint32_t base_size, base_crc, result_size, result_crc, prefix_size, chunk_count, payload_size;
    const std::uint8_t* prefix;
    const std::uint8_t* sources;
    const std::uint8_t* payload;
};

// Checks the update's header, sizes and CRCs; fills `layout`.
UpdateOutcome read_layout(const std::uint8_t* update, std::size_t size, UpdateLayout& layout) {
    if (update == nullptr || size < u::kUpdateHeaderBytes + 4) return outcome(UpdateStatus::bad_update, "shorter than an update header");
    if (std::memcmp(update, u::kMagic, sizeof u::kMagic) != 0) return outcome(UpdateStatus::bad_update, "not a tile update (magic)");
    if (le::load_u16(update + u::offset::format_version) != u::kFormatVersion) {
        return outcome(UpdateStatus::bad_update, "unsupported update version");
    }
    if (crc32(update, u::kUpdateHeaderCrcOffset) != le::load_u32(update + u::offset::header_crc)) {
        return outcome(UpdateStatus::bad_update, "header CRC mismatch");
    }
    layout.base_size = le::load_u32(update + u::offset::base_size);
    layout.base_crc = le::load_u32(update + u::offset::base_crc);
    layout.result_size = le::load_u32(update + u::offset::result_size);
    layout.result_crc = le::load_u32(update + u::offset::result_crc);
    layout.prefix_size = le::load_u32(update + u::offset::prefix_size);
    layout.chunk_count = le::load_u32(update + u::offset::chunk_count);
    layout.payload_size = le::load_u32(update + u::offset::payload_size);
    const std::uint64_t expected = static_cast<std::uint64_t>(u::kUpdateHeaderBytes) + layout.prefix_size +
                                   4ull * layout.chunk_count + layout.payload_size + 4u;
    if (expected != size) return outcome(UpdateStatus::bad_update, "sizes in the header do not add up to the file");
    if (layout.prefix_size < tile::kHeaderSizeBytes || layout.prefix_size > layout.result_size) {
        return outcome(UpdateStatus::bad_update, "result prefix size out of range");
    }
    layout.prefix = update + u::kUpdateHeaderBytes;
    layout.sources = layout.prefix + layout.prefix_size;
    layout.payload = layout.sources + 4ull * layout.chunk_count;
    if (crc32(layout.prefix, size - u::kUpdateHeaderBytes - 4) != le::load_u32(update + size - 4)) {
        return outcome(UpdateStatus::bad_update, "body CRC mismatch");
    }
    return outcome(UpdateStatus::applied, "");
}

}  // namespace

const char* update_status_name(UpdateStatus status) {
    switch (status) {
        case UpdateStatus::applied: return "applied";
        case UpdateStatus::bad_update: return "bad_update";
        case UpdateStatus::wrong_base: return "wrong_base";
        case UpdateStatus::bad_result: return "bad_result";
        case UpdateStatus::capacity_too_small: return "capacity_too_small";
    }
    return "unknown";
}

bool update_result_header(const std::uint8_t* update, std::size_t update_size, std::size_t& result_size,
                          tile::TileHeader& result_header) {
    result_size = 0;
    UpdateLayout layout{};
    if (!read_layout(update, update_size, layout).ok()) return false;
    // The prefix holds the whole header; its section bounds are checked
    // against the result's declared size.
    const tile::TileError e = tile::parse_tile_header(layout.prefix, layout.prefix_size, result_header);
    if (!e.ok() && e.status != Status::tile_truncated) return false;
    if (result_header.file_size != layout.result_size) return false;
    result_size = layout.result_size;
    return true;
}

UpdateOutcome apply_tile_update(const std::uint8_t* base, std::size_t base_size, const std::uint8_t* update,
                                std::size_t update_size, std::uint8_t* result, std::size_t result_capacity,
                                const tile::TileStorage& verify) {
    UpdateLayout layout{};
    UpdateOutcome checked = read_layout(update, update_size, layout);
    if (!checked.ok()) return checked;
    if (base == nullptr || base_size != layout.base_size || crc32(base, base_size) != layout.base_crc) {
        return outcome(UpdateStatus::wrong_base, "the update was made for another tile (size or CRC-32 differ)");
    }
    tile::TileHeader base_header;
    if (!tile::parse_tile_header(base, base_size, base_header).ok()) {
        return outcome(UpdateStatus::wrong_base, "the base tile does not read");
    }
    if (result == nullptr || result_capacity < layout.result_size) return outcome(UpdateStatus::capacity_too_small, "result buffer");
    tile::TileHeader header;
    const tile::TileError parsed = tile::parse_tile_header(layout.prefix, layout.prefix_size, header);
    if ((!parsed.ok() && parsed.status != Status::tile_truncated) || header.file_size != layout.result_size ||
        header.chunk_count() != layout.chunk_count ||
        static_cast<std::uint64_t>(header.directory_offset) + header.directory_size > layout.prefix_size) {
        return outcome(UpdateStatus::bad_update, "the result header in the update is inconsistent");
    }
    std::memcpy(result, layout.prefix, layout.prefix_size);
    std::memset(result + layout.prefix_size, 0, layout.result_size - layout.prefix_size);
    std::uint64_t payload_used = 0;
    for (std::uint32_t i = 0; i < layout.chunk_count; ++i) {
        const std::uint8_t* entry = result + header.directory_offset + tile::kDirectoryEntryBytes * i;
        const std::uint32_t offset = le::load_u32(entry), size = le::load_u32(entry + 4);
        if (offset < layout.prefix_size || static_cast<std::uint64_t>(offset) + size > layout.result_size) {
            return outcome(UpdateStatus::bad_update, "a result chunk lies outside the result");
        }
        const std::uint32_t source = le::load_u32(layout.sources + 4ull * i);
        const std::uint8_t* from = nullptr;
        if (source == tile_update::kChunkInUpdate) {
            if (payload_used + size > layout.payload_size) return outcome(UpdateStatus::bad_update, "payload shorter than its chunks");
            from = layout.payload + payload_used;
            payload_used += size;
        } else {
            if (source >= base_header.chunk_count()) return outcome(UpdateStatus::bad_update, "a source beyond the base's chunks");
            const std::uint8_t* base_entry = base + base_header.directory_offset + tile::kDirectoryEntryBytes * source;
            const std::uint32_t base_offset = le::load_u32(base_entry), base_chunk_size = le::load_u32(base_entry + 4);
            if (base_chunk_size != size || static_cast<std::uint64_t>(base_offset) + size > base_size) {
                return outcome(UpdateStatus::bad_update, "a reused base chunk does not fit its place");
            }
            from = base + base_offset;
        }
        std::memcpy(result + offset, from, size);
    }
    if (payload_used != layout.payload_size) return outcome(UpdateStatus::bad_update, "payload longer than its chunks");
    if (crc32(result, layout.result_size) != layout.result_crc) {
        return outcome(UpdateStatus::bad_result, "the built tile's CRC-32 is not the one the update names");
    }
    const tile::TileError verified = tile::verify_tile(result, layout.result_size, verify);
    if (!verified.ok()) {
        UpdateOutcome o = outcome(UpdateStatus::bad_result, "the built tile does not read");
        o.tile_error = verified;
        return o;
    }
    return outcome(UpdateStatus::applied, "");
}

}  // namespace glidepath
