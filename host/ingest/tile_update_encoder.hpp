// A tile update (shared/glidepath/tile_update_format.hpp) from the budgeted
// tile a glider has to a newer forecast, within a byte budget: the newer
// forecast on the base's own representation (grid, depth modes, knots,
// harmonics, coefficient step), the chunks of new knots and those that
// changed most sent, at the base's step or a power of two coarser, whichever
// brings the result nearest the newer forecast; the rest reuse the base's
// bytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ingest/tile_content.hpp"
#include "ingest/tile_fidelity.hpp"

namespace glidepath {

struct TileUpdate {
    std::vector<std::uint8_t> bytes;   // the update file
    std::vector<std::uint8_t> result;  // the tile the glider will have after applying it
    std::size_t chunks_total = 0, chunks_sent = 0, chunks_new_knots = 0;
    TileFidelity result_fidelity;      // the result against the newer full forecast
    TileFidelity stale_fidelity;       // the base against it (no update), where the base covers
    double largest_unsent_change_m_s = 0.0;
    int step_shift = 0;                // the sent chunks' step is the base's times 2^step_shift
};

// Chunks whose change is below this are never sent.
inline constexpr double kUpdateToleranceMS = 0.005;

// Throws InputError when the base is not a budgeted tile, the newer
// forecast's grid differs from it, or the chunks of new knots alone exceed
// max_bytes.
TileUpdate make_tile_update(const std::vector<std::uint8_t>& base_bytes, const TileContent& newer_full, std::size_t max_bytes);

}  // namespace glidepath
