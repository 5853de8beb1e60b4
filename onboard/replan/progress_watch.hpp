// The replanner's watch on progress (issue 37): the glider is held when,
// over the last day, it came nearer its target by less than
// kHeldProgressFraction of what its speed covers in that time. Read from the
// fixes the DAC history keeps (each dive's start and end) and the newest
// fix. No heap.
#pragma once

#include "base/transverse_mercator.hpp"
#include "ocean/dive_history.hpp"

namespace glidepath {

inline constexpr double kHeldWindowS = 86400.0;  // the watch's window: a day

struct ProgressCheck {
    bool known = false;       // the history reaches a window back
    bool held = false;
    double window_s = 0.0;    // from the fix looked back to, to now (at least kHeldWindowS)
    double progress_m = 0.0;  // how much nearer the target the glider is now (negative: farther)
    double expected_m = 0.0;  // its speed over the window
};

// What a replan did about a hold (Replanner, replanner_held.cpp).
enum class HeldAction : unsigned char {
    none = 0,          // not held, or not known
    not_asked,         // held, and the plan's held_response is 0: the usual replan
    next_target,       // routed to the next subordinate target, which its flight reaches
    trusted_dacs,      // routed through the forecast corrected as the DACs measured it, trusted kHeldTrustScale times farther and longer
    nothing_better,    // what the plan's held_response allows reaches no target: the usual replan stands
};
const char* held_action_name(HeldAction action);

// How much farther and longer a held replan trusts the newest DAC's
// residual than the plan's dac_length_scale_m and dac_time_scale_s: the
// forecast has been wrong near the track for a day.
inline constexpr double kHeldTrustScale = 4.0;

// The check at `fix` (plane metres of `frame`) at `now_utc_s` toward
// `target`, against the newest of the history's fixes at least a window
// old; not known (and not held) when the history holds none.
ProgressCheck check_progress(const DacHistory& history, const TransverseMercator& frame, PlanePoint fix, double now_utc_s,
                             PlanePoint target, double speed_m_s);

}  // namespace glidepath
