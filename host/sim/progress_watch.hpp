// The watch on progress (issue 37), as the harness reports it: how long a
// flown glider was held, making good less than a tenth of what its speed
// covers toward the goal over every day of a stretch.
#pragma once

#include <vector>

#include "replan/progress_watch.hpp"
#include "sim/glider_simulator.hpp"

namespace glidepath {

// (kHeldWindowS: the onboard watch's window, replan/progress_watch.hpp.)
// The longest stretch of `track` (time-ordered) over every kHeldWindowS
// window of which the glider's distance to `goal` shrank by less than
// kHeldProgressFraction (onboard flight/glider_flight.hpp) of speed_m_s x the
// window; such a stretch is at least a window long. 0 if never held (or
// the track is shorter than a window).
double longest_held_s(const std::vector<TrackPoint>& track, PlanePoint goal, double speed_m_s);

}  // namespace glidepath
