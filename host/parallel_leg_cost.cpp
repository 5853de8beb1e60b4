#include "parallel_leg_cost.hpp"

namespace glidepath {

LegTime parallel_leg_travel_time(ThreadPool& pool, const CurrentField& field, PlanePoint from, PlanePoint to,
                                 const DiveProfileSet& profiles, double t_start_utc_s, const TravelSettings& settings) {
    LegTime times[kMaxDiveProfiles];
    pool.run(profiles.size(), [&](std::size_t i) {
        times[i] = travel_time_glider(field, from, to, profiles[i], t_start_utc_s, settings);
    });
    return choose_profile(times, profiles, settings);
}

}  // namespace glidepath
