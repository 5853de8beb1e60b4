// "No route" only when it is true: where the search finds none in the
// default region (the start-goal box grown by the margin), the region is
// grown and the mission planned again before that is reported. Crossing a
// jet faster than the glider carries it far downstream (100 km of core at
// 1.2 m/s drifts a 0.3 m/s glider about 400 km), well outside the default box.
#pragma once

#include <functional>
#include <memory>

#include "ingest/forecast_loading.hpp"
#include "plan/mission_planner.hpp"

namespace glidepath {

// The forecast over an area, as a tile (a netCDF file converted for it, or a
// tile file as it is).
using ForecastLoader = std::function<std::unique_ptr<LoadedTile>(const ForecastArea&)>;

struct GrownPlan {
    std::unique_ptr<LoadedTile> tile;     // the forecast of the grown region; null: the caller's was used
    std::unique_ptr<MissionField> field;  // over `tile`
    PlannedMission plan;
    const LoadedTile& tile_or(const LoadedTile& given) const { return tile ? *tile : given; }
    const MissionField& field_or(const MissionField& given) const { return field ? *field : given; }
};

// The margins tried after `margin_km` for a start-goal distance
// (grown_region_margin, onboard/search/region_margins.hpp), each wider than the last.
std::vector<double> grown_margins_km(double margin_km, double distance_km);

// plan_mission over `tile`; where it finds no route and the mission names
// no region, again with the grown margins, each over the forecast `load`
// gives for it, saying so on stderr and in the plan's notes. Throws the
// last NoRouteError, naming the largest region tried, if none has a route.
GrownPlan plan_mission_growing_region(const LoadedTile& tile, const MissionField& field, const Mission& mission,
                                      const ForecastLoader& load);

}  // namespace glidepath
