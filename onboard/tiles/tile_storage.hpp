// Sizing and carving the memory a decoded tile or window needs
// (tile::TileStorage) from one byte block: the one place that knows what a
// tile's header asks for, used by the glider's start-up block, the host's
// tile loader and the tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/memory_carving.hpp"
#include "tiles/tile_reader.hpp"

namespace glidepath {

// Bytes of one block that carve_window_storage() can always carve the
// storage of `window` of `header`'s file from (alignment slack included).
inline std::size_t window_storage_bytes(const tile::TileHeader& header, const tile::TileWindow& window) {
    const std::size_t samples = window.cell_count() * header.nz * window.nt * 2u;
    return window.nt * sizeof(std::int64_t) + header.nz * sizeof(float) + window.cell_count() +
           samples * sizeof(std::int16_t) + tile::tile_scratch_bytes(header) + 5 * alignof(std::int64_t);
}

// Carves the storage of `window` from [cursor, end) and moves cursor past
// it; false (storage incomplete) if the block is too small.
inline bool carve_window_storage(const tile::TileHeader& header, const tile::TileWindow& window, std::uint8_t*& cursor,
                                 const std::uint8_t* end, tile::TileStorage& storage) {
    const std::size_t samples = window.cell_count() * header.nz * window.nt * 2u;
    const std::size_t scratch = tile::tile_scratch_bytes(header);
    storage.times_utc_s = carve<std::int64_t>(cursor, end, window.nt);
    storage.time_capacity = window.nt;
    storage.scratch = reinterpret_cast<std::uint8_t*>(carve<std::int64_t>(cursor, end, (scratch + 7u) / 8u));
    storage.scratch_capacity = scratch;
    storage.depths_m = carve<float>(cursor, end, header.nz);
    storage.depth_capacity = header.nz;
    storage.samples = carve<std::int16_t>(cursor, end, samples);
    storage.sample_capacity = samples;
    storage.valid_levels = carve<std::uint8_t>(cursor, end, window.cell_count());
    storage.cell_capacity = window.cell_count();
    return storage.times_utc_s != nullptr && storage.depths_m != nullptr && storage.samples != nullptr &&
           storage.valid_levels != nullptr && storage.scratch != nullptr;
}

// The same for the whole tile.
inline std::size_t tile_storage_bytes(const tile::TileHeader& header) {
    return window_storage_bytes(header, tile::whole_tile_window(header));
}
inline bool carve_tile_storage(const tile::TileHeader& header, std::uint8_t*& cursor, const std::uint8_t* end,
                               tile::TileStorage& storage) {
    return carve_window_storage(header, tile::whole_tile_window(header), cursor, end, storage);
}

}  // namespace glidepath
