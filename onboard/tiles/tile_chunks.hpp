// What both tile versions' chunk decoders share (internal to the tile
// reader): a block's cells, a chunk's checked bytes, and the decoding of one
// plane (shared/glidepath/tile_format.hpp: a predictor bit, a Rice parameter
// and one residual per valid cell).
#pragma once

#include <cstddef>
#include <cstdint>

#include "tiles/bit_reader.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "tiles/tile_reader.hpp"

namespace glidepath::tile {

// The cells of one block: [x0, x1) x [y0, y1) of the file's grid.
struct BlockCells {
    std::size_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;

    std::size_t width() const { return x1 - x0; }
    std::size_t count() const { return (x1 - x0) * (y1 - y0); }
};

inline TileError tile_failure(Status status, TileSection section, std::uint32_t block_index = 0) {
    TileError error;
    error.status = status;
    error.section = section;
    error.block_index = block_index;
    return error;
}

inline BlockCells block_cells_of(const TileHeader& header, std::uint32_t block_index) {
    BlockCells b;
    b.x0 = static_cast<std::size_t>(block_index % header.blocks_x()) * header.block_cells;
    b.y0 = static_cast<std::size_t>(block_index / header.blocks_x()) * header.block_cells;
    b.x1 = (b.x0 + header.block_cells < header.nx) ? b.x0 + header.block_cells : header.nx;
    b.y1 = (b.y0 + header.block_cells < header.ny) ? b.y0 + header.block_cells : header.ny;
    return b;
}

// True when the block and the window share a cell.
inline bool block_meets_window(const BlockCells& b, const TileWindow& w) {
    return b.x0 < static_cast<std::size_t>(w.x0) + w.nx && w.x0 < b.x1 && b.y0 < static_cast<std::size_t>(w.y0) + w.ny &&
           w.y0 < b.y1;
}

// The bytes of directory entry `index` (directory already CRC-checked),
// their bounds and CRC checked.
inline TileError chunk_bytes(const TileHeader& header, const std::uint8_t* bytes, std::size_t size_bytes,
                             std::size_t index, const std::uint8_t*& chunk, std::size_t& chunk_size) {
    const std::uint8_t* entry = bytes + header.directory_offset + kDirectoryEntryBytes * index;
    const std::uint32_t offset = le::load_u32(entry);
    const std::uint32_t size = le::load_u32(entry + 4);
    const auto at = static_cast<std::uint32_t>(index);
    if (offset < kHeaderSizeBytes || static_cast<std::uint64_t>(offset) + size > size_bytes) {
        return tile_failure(Status::tile_inconsistent_sizes, TileSection::block, at);
    }
    if (crc32(bytes + offset, size) != le::load_u32(entry + 8)) return tile_failure(Status::tile_crc_mismatch, TileSection::block, at);
    chunk = bytes + offset;
    chunk_size = size;
    return {};
}

// The deepest valid level count among a block's cells.
inline std::uint8_t deepest_levels_of(const TileHeader& header, const std::uint8_t* file_levels, const BlockCells& b) {
    std::uint8_t deepest = 0;
    for (std::size_t y = b.y0; y < b.y1; ++y) {
        for (std::size_t x = b.x0; x < b.x1; ++x) {
            if (file_levels[y * header.nx + x] > deepest) deepest = file_levels[y * header.nx + x];
        }
    }
    return deepest;
}

// Reads the residuals of the cells of `cells` for which valid(x, y), in
// raster order, predicting each from neighbours' field(x, y) (already
// decoded), and hands prediction + residual to store(x, y, value), which
// returns false when the value is out of range. False on a corrupt stream.
template <class Valid, class Field, class Store>
bool decode_plane_residuals(BitReader& bits, bool planar, std::uint32_t rice_k, const BlockCells& cells, Valid valid,
                            Field field, Store store) {
    for (std::size_t y = cells.y0; y < cells.y1; ++y) {
        for (std::size_t x = cells.x0; x < cells.x1; ++x) {
            if (!valid(x, y)) continue;
            const bool has_a = x > cells.x0 && valid(x - 1, y);
            const bool has_b = y > cells.y0 && valid(x, y - 1);
            const bool has_c = has_a && has_b && valid(x - 1, y - 1);
            const std::int32_t prediction =
                predict_from_neighbours(planar, has_a, has_a ? field(x - 1, y) : 0, has_b, has_b ? field(x, y - 1) : 0,
                                        has_c, has_c ? field(x - 1, y - 1) : 0);
            const std::uint32_t quotient = bits.read_unary(kRiceEscapeQuotient);
            const std::uint32_t code = quotient >= kRiceEscapeQuotient ? bits.read_bits(kRiceEscapeBits)
                                                                       : (quotient << rice_k) | bits.read_bits(rice_k);
            if (bits.overrun()) return false;
            if (!store(x, y, prediction + zigzag_decode(code))) return false;
        }
    }
    return true;
}

}  // namespace glidepath::tile
