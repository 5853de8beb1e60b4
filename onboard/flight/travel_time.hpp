// The glider's travel time along a straight leg through a time-varying,
// depth-varying current: the paper's cost (Section II, Table I, III.B).
//
// The glider holds the ground track by crabbing into the cross-track current,
// so its ground speed is sqrt(V^2 - c_cross^2) + c_along for through-water
// speed V; a leg is impassable where |c_cross| > V or that speed is not
// positive. Time advances as the glider goes: the current is sampled where and
// when the glider is. Integration is by the midpoint rule: steps of at most
// `step_m` (default 250 m, a tenth of a 2.5 km forecast cell) and of at most
// about `step_s` of travel (default 900 s, a quarter of an hourly forecast
// step, so slow legs through a changing tide are resolved in time); each step
// samples the current once, at its middle, at the time the glider reaches it
// at the previous step's speed, and advances by step / ground speed there.
// Exact for uniform currents; against an analytic M2 tide at 0.1-0.5 m/s
// ground speed a 20 km leg errs by 0.7% at the defaults, 0.1% at 100 m steps
// (tests/onboard/flight/travel_time_test.cpp).
// No heap, no exceptions.
#pragma once

#include <cstdint>

#include "base/current_field.hpp"
#include "flight/dive_profiles.hpp"
#include "base/mission_defaults.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

enum class LegOutcome : std::uint8_t {
    passable = 0,
    impassable_cross_current,  // |c_cross| > V somewhere on the leg
    impassable_head_current,   // ground speed not positive somewhere on the leg
    not_navigable,             // outside the tile, land, or too shallow (see blocking_status)
    over_time_limit,           // abandoned: it would take longer than the caller's limit_s
};

// Why a point or a leg is not navigable.
enum class NavigabilityBlock : std::uint8_t {
    none = 0,
    outside_region,   // beyond the request's region or the tile
    land,             // no water
    shallow_water,    // water shallower than min_dive_depth_m
    restricted_area,  // inside or on the boundary of a restricted area
    coastline,        // within the clearance of a coastline (land the forecast's grid misses)
};
const char* navigability_block_name(NavigabilityBlock block);

// No limit on a leg's travel time.
constexpr double kNoTimeLimit = 1e300;

const char* leg_outcome_name(LegOutcome outcome);

enum class ProfileChoice : std::uint8_t {
    fastest,                // the least travel time over the profiles
    deepest_within_margin,  // the largest amplitude within deep_margin_fraction of the fastest
};

struct TravelSettings {
    double speed_m_s = defaults::kSpeedMS;  // V: horizontal speed through the water
    double step_m = 250.0;               // integration step along a segment, at most
    double step_s = 900.0;               // integration step in travel time, about, at most
    double segment_fraction = 0.5;       // Table I's h: a leg is ceil(1/h) dives
    double altitude_margin_m = defaults::kAltitudeMarginM;  // dives stop this far above the seabed
    ProfileChoice choice = ProfileChoice::fastest;
    double deep_margin_fraction = 0.05;  // for deepest_within_margin: accepted extra time
};

struct LegTime {
    double time_s = 0.0;               // valid when passable
    double end_speed_m_s = 0.0;        // ground speed over the last step (times the next segment)
    int profile_index = -1;            // chosen profile (leg_travel_time), else -1
    LegOutcome outcome = LegOutcome::passable;
    SampleStatus blocking_status = SampleStatus::ok;  // why not navigable, as the current field says
    NavigabilityBlock blocked_by = NavigabilityBlock::none;  // why not navigable, as the planner's mask says
    bool used_held_forecast = false;   // sampled beyond the forecast's time span
    bool passable() const { return outcome == LegOutcome::passable; }
};

// TRAVELTIME: a straight segment from `from` at depth from_depth_m to `to` at
// to_depth_m (depth varies linearly along it, clipped to the seabed minus the
// altitude margin), starting at t_start_utc_s. `speed_hint_m_s`, the ground
// speed just before (a previous segment's end_speed_m_s), times the first
// step; without one (0) the start is sampled once for it. Integration stops
// with over_time_limit as soon as the time so far exceeds limit_s.
LegTime travel_time_segment(const CurrentField& field, PlanePoint from, PlanePoint to, double from_depth_m,
                            double to_depth_m, double t_start_utc_s, const TravelSettings& settings,
                            double speed_hint_m_s = 0.0, double limit_s = kNoTimeLimit);

// TRAVELTIME-GLIDER (Table I): the leg as ceil(1/h) segments, each a dive from
// the profile's climb-to to its dive-to depth, each starting when the previous
// ended; impassable propagates, and so does over_time_limit (limit_s).
LegTime travel_time_glider(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfile& profile,
                           double t_start_utc_s, const TravelSettings& settings, double limit_s = kNoTimeLimit);

// Chooses among per-profile results (`times[i]` for profiles[i]) as
// settings.choice says; the result's profile_index names the choice.
LegTime choose_profile(const LegTime* times, const DiveProfileSet& profiles, const TravelSettings& settings);

// The leg's cost over all profiles (Section III.B), sequentially, as
// choose_profile would pick it from every profile's full result. Profiles
// that cannot be chosen are abandoned early (branch and bound): slower than
// the fastest so far (or than its margin, for deepest_within_margin). With
// limit_s, a caller that discards legs slower than limit_s gets
// over_time_limit instead of a time it would discard; the answer for any leg
// it keeps is unchanged.
LegTime leg_travel_time(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfileSet& profiles,
                        double t_start_utc_s, const TravelSettings& settings, double limit_s = kNoTimeLimit);

}  // namespace glidepath
