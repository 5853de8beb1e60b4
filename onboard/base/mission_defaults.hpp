// The one set of mission defaults: the host's mission file (host/plan/
// mission.hpp), the onboard mission plan file (replan/replan_inputs.hpp) and the
// planner's request (search/planner.hpp), the forecast-error estimate (ocean/forecast_error_estimate.hpp) all start from these values.
#pragma once

#include <cstdint>

namespace glidepath::defaults {

inline constexpr double kSpeedMS = 0.3;              // Slocum's usual planning speed through water
inline constexpr double kAltitudeMarginM = 5.0;      // clearance kept above the seabed
inline constexpr double kMinDiveDepthM = 10.0;       // cells shallower than this are not navigable
inline constexpr double kLatticeSpacingM = 2000.0;   // search lattice spacing
inline constexpr int kStencilRadius = 3;             // 32 directions (docs/planning.md)
// Onboard replans use at most 16 directions: a glider's processor is slow,
// and a replan covers one subordinate leg, not the whole mission.
inline constexpr int kOnboardMaxStencilRadius = 2;
inline constexpr double kVerticalSpeedMS = 0.15;     // dive and climb rate (unverified; 0.1-0.2 seen)
inline constexpr double kSurfaceIntervalS = 4 * 3600.0;  // surfacing timer (coastal missions: 2-6 h)
inline constexpr double kSurfaceTimeS = 15 * 60.0;   // GPS fix and Iridium call (10-20 min seen)
// A plan's and a replan's predicted flights (the vehicle model; the
// harness flies at 10 s): 20 s steps move the demo's 188 h arrival by 60 s
// and the flight bench's depth shear's 5 days by 80 s against 10 s steps
// (30 s: an hour early there, each yo turning a step past its depth); and a
// prediction held two days ends (VehicleModel::held_window_s).
inline constexpr double kPredictionStepS = 20.0;
inline constexpr double kPredictionHeldWindowS = 2 * 86400.0;
inline constexpr int kMaxWaypointsPerList = 8;       // stock GliderDOS goto list limit
inline constexpr double kWaypointRadiusM = 500.0;    // list_when_wpt_dist
inline constexpr double kRegionMarginKm = 50.0;      // host: start-goal box grown by this
inline constexpr double kSubordinateTargetSpacingKm = 50.0;
inline constexpr double kDacMemoryS = 2 * 86400.0;   // a dive's weight in the estimate falls by e over this age
inline constexpr double kDacNoiseMS = 0.04;          // one DAC's error (per component) against the dive-averaged truth
// The prior spread of each tidal term of the estimate (M2, K1; m/s): small,
// so that a current the forecast has wrong along the track is not taken for a
// tide; raise it (mission plan dac_tide_sigma_m_s) where tides are strong.
inline constexpr double kDacTideSigmaMS = 0.02;
inline constexpr double kDacGate = 5.0;              // innovations beyond this many standard deviations are rejected

}  // namespace glidepath::defaults
