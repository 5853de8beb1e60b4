// A leg's cost over all dive profiles with the profiles evaluated on a
// thread pool; the same answer as onboard leg_travel_time.
#pragma once

#include "thread_pool.hpp"
#include "travel_time.hpp"

namespace glidepath {

LegTime parallel_leg_travel_time(ThreadPool& pool, const CurrentField& field, PlanePoint from, PlanePoint to,
                                 const DiveProfileSet& profiles, double t_start_utc_s, const TravelSettings& settings);

}  // namespace glidepath
