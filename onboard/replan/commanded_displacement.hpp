// Commanded (displaced) waypoints, GENIoS-style: a goto list's points moved
// so that the glider's own steering and dead reckoning carry it through the
// route's points. One iteration of the displacement, shared by the host's
// mission plan (host/plan/flown_plan.cpp) and the onboard replanner.
#pragma once

#include <cstddef>

#include "search/planning_space.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

// Each commanded point is moved by this fraction of the miss the glider
// makes at it per iteration (1 oscillates: a moved point moves the
// surfacings), at most this many iterations, done when every miss is under
// the converged distance, and never further than the largest displacement
// from its waypoint.
inline constexpr int kDisplacementIterations = 6;
inline constexpr double kDisplacementGain = 0.5;
inline constexpr double kDisplacementConvergedM = 50.0;
inline constexpr double kMaxDisplacementM = 20000.0;

struct DisplacementStep {
    double worst_miss_m = 0.0;  // over the points the glider switched past
    bool moved = false;         // some commanded point moved
    bool done() const { return worst_miss_m < kDisplacementConvergedM || !moved; }
};

// One iteration over `count` points: `planned[k]` is where the route wants
// the glider, `passed_at[k]` where it truly was when its dead reckoning
// switched past commanded point k (NaN x: never), `commanded[k]` (in and
// out) what the list commands. Each point passed moves by the gain times
// its miss (planned minus passed), at most kMaxDisplacementM from its
// planned point, unless the way from the planned point crosses what is not
// navigable in `space`. A point never passed ends the step when the flight
// did not arrive (it ended short of it: no miss to correct); when it did,
// the glider reached the goal before its reckoning got there, and it is
// skipped.
DisplacementStep displace_step(const PlanningSpace& space, const PlanePoint* planned, const PlanePoint* passed_at,
                               std::size_t count, bool flight_arrived, PlanePoint* commanded);

}  // namespace glidepath
