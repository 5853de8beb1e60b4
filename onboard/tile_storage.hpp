// Sizing and carving the memory a decoded tile needs (tile::TileStorage)
// from one byte block: the one place that knows what a tile's header asks
// for, used by the glider's start-up block, the host's tile loader and the
// tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "memory_carving.hpp"
#include "tile_reader.hpp"

namespace glidepath {

// Bytes of one block that carve_tile_storage() can always carve `header`'s
// storage from (alignment slack included).
inline std::size_t tile_storage_bytes(const tile::TileHeader& header) {
    return header.nt * sizeof(std::int64_t) + header.nz * sizeof(float) + header.cell_count() +
           header.sample_count() * sizeof(std::int16_t) + 4 * alignof(std::int64_t);
}

// Carves `header`'s storage from [cursor, end) and moves cursor past it;
// false (storage incomplete) if the block is too small.
inline bool carve_tile_storage(const tile::TileHeader& header, std::uint8_t*& cursor, const std::uint8_t* end,
                               tile::TileStorage& storage) {
    storage.times_utc_s = carve<std::int64_t>(cursor, end, header.nt);
    storage.time_capacity = header.nt;
    storage.depths_m = carve<float>(cursor, end, header.nz);
    storage.depth_capacity = header.nz;
    storage.samples = carve<std::int16_t>(cursor, end, header.sample_count());
    storage.sample_capacity = header.sample_count();
    storage.valid_levels = carve<std::uint8_t>(cursor, end, header.cell_count());
    storage.cell_capacity = header.cell_count();
    return storage.times_utc_s != nullptr && storage.depths_m != nullptr && storage.samples != nullptr &&
           storage.valid_levels != nullptr;
}

}  // namespace glidepath
