// How faithfully a tile reproduces the full tile it was made from: each full
// sample (cell centre, level, step) against the tile as the planner samples
// it (bilinear, linear in depth and time).
#pragma once

#include <cstddef>

#include "ingest/tile_content.hpp"
#include "tiles/tile_reader.hpp"

namespace glidepath {

struct TileFidelity {
    double max_error_m_s = 0.0;  // largest |(u, v) - full (u, v)|
    double rms_error_m_s = 0.0;
    std::size_t compared = 0;    // samples compared
    std::size_t uncovered = 0;   // full samples the tile calls land, outside or below its seabed
    double covered_fraction() const { return compared + uncovered == 0 ? 0.0 : double(compared) / double(compared + uncovered); }
};

// Compares every cell_stride-th cell along x and y and every time_stride-th
// step of `full` (1, 1: all) with `approximation`.
TileFidelity measure_fidelity(const TileContent& full, const tile::Tile& approximation, std::size_t cell_stride = 1,
                              std::size_t time_stride = 1);

}  // namespace glidepath
