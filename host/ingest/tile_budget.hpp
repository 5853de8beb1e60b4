// The most faithful budgeted tile that fits a byte budget: tries
// representations (cell averaging, depth modes, knot spacing, tidal terms),
// finds for each the finest coefficient step that fits, measures each one's
// error against the full tile, and keeps the best.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ingest/budgeted_tile_encoder.hpp"
#include "ingest/tile_content.hpp"
#include "ingest/tile_fidelity.hpp"

namespace glidepath {

struct BudgetedTile {
    std::vector<std::uint8_t> bytes;  // the version-2 file, its measured errors in the header (or the full version-1 tile)
    bool lossless = false;            // the full tile fitted: `bytes` is it, version 1
    BudgetedRepresentation representation;
    TileFidelity fidelity;            // against the full tile, every sample
    std::size_t candidates_tried = 0;
    std::vector<std::string> notes;   // the runners-up, for the report
};

// Throws InputError when no representation fits `max_bytes` (naming the
// smallest size reached).
BudgetedTile make_budgeted_tile(const TileContent& full, std::size_t max_bytes);

}  // namespace glidepath
