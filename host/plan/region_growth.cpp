#include "plan/region_growth.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "common/geo_types.hpp"
#include "glidepath/units.hpp"
#include "search/region_margins.hpp"

namespace glidepath {

namespace {

std::string km_text(double km) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f km", km);
    return text;
}

}  // namespace

std::vector<double> grown_margins_km(double margin_km, double distance_km) {
    std::vector<double> margins;
    for (std::size_t step = 0; step < kRegionGrowthSteps; ++step) {
        const double grown = grown_region_margin(margin_km, distance_km, step);
        if (grown > (margins.empty() ? margin_km : margins.back())) margins.push_back(grown);
    }
    return margins;
}

GrownPlan plan_mission_growing_region(const LoadedTile& tile, const MissionField& field, const Mission& mission,
                                      const ForecastLoader& load) {
    GrownPlan result;
    try {
        result.plan = plan_mission(tile, field, mission);
        relink(result.plan);
        return result;
    } catch (const NoRouteError&) {
        if (mission.region || !mission.start || !mission.goal) throw;
        const double distance_km = great_circle_km(*mission.start, *mission.goal);
        const std::vector<double> margins_km = grown_margins_km(mission.region_margin_km, distance_km);
        if (margins_km.empty()) throw;
        std::string last_error;
        for (const double margin_km : margins_km) {
            std::fprintf(stderr, "glidepath: no route within the start-goal box + %s; searching the box + %s\n",
                         km_text(mission.region_margin_km).c_str(), km_text(margin_km).c_str());
            Mission grown = mission;
            grown.region_margin_km = margin_km;
            auto grown_tile = load(forecast_area(grown));
            auto grown_field = std::make_unique<MissionField>(*grown_tile, grown);
            try {
                result.plan = plan_mission(*grown_tile, *grown_field, grown);
                relink(result.plan);
            } catch (const NoRouteError& error) {
                last_error = error.what();
                continue;
            }
            result.plan.notes.insert(result.plan.notes.begin(),
                                     "no route within the start-goal box + " + km_text(mission.region_margin_km) +
                                         ": planned in the box + " + km_text(margin_km) + ", clipped to the forecast");
            result.tile = std::move(grown_tile);
            result.field = std::move(grown_field);
            return result;
        }
        throw NoRouteError(last_error + "; the start-goal box was grown by up to " +
                           km_text(margins_km.back()) +
                           " and no route was found");
    }
}

}  // namespace glidepath
