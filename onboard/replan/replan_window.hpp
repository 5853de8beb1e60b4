// The part of a tile a replan is expected to need: the box and times around
// the fix, the next target, the dives the forecast-error estimate looks
// back on and the list being flown. A replan that needs more (the model
// says so: TileCurrentModel::sampled_beyond_window) is rerun on the whole
// tile, so the window only saves memory, never changes a result.
#pragma once

#include "replan/dac_history.hpp"
#include "replan/replan_inputs.hpp"
#include "replan/replanner.hpp"
#include "tiles/tile_reader.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

struct ReplanReach {
    PlanePoint min{}, max{};  // plane metres
    double start_utc_s = 0.0, end_utc_s = 0.0;
};

// Expected reach of a replan from `state` (its dive not yet in `history`).
// `current` (may be null) is the list being flown, plane metres.
ReplanReach replan_reach(const TransverseMercator& frame, const MissionPlanFile& plan, const SurfacingState& state,
                         const DacHistory& history, const CurrentGotoList* current, double forecast_end_utc_s);

}  // namespace glidepath
