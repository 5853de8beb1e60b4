#include "flight/travel_time.hpp"

#include <cmath>
#include <limits>

namespace glidepath {

namespace {

constexpr double kMinGroundSpeedM_s = 1e-6;

struct GroundSpeed {
    double speed_m_s = 0.0;
    LegOutcome outcome = LegOutcome::passable;
    SampleStatus status = SampleStatus::ok;
};

// Ground speed along unit direction (dx, dy) at a point, depth and time;
// kSeabed: field.has_seabed_depths() (where false, the sample's status
// alone says whether there is water).
template <bool kSeabed>
GroundSpeed ground_speed(const CurrentField& field, double x, double y, double nominal_depth_m, double t,
                         double dx, double dy, const TravelSettings& settings) {
    GroundSpeed result;
    CurrentSample c;
    if (kSeabed) {
        const WaterSample water = field.sample_in_water(x, y, nominal_depth_m, settings.altitude_margin_m, t);
        c = water.current;
        if (!water.water) {
            result.outcome = LegOutcome::not_navigable;
            result.status = c.status;
            return result;
        }
    } else {
        c = field.sample(x, y, nominal_depth_m, t);
    }
    result.status = c.status;
    if (!has_current(c.status)) {
        result.outcome = LegOutcome::not_navigable;
        return result;
    }
    const double along = c.u_m_s * dx + c.v_m_s * dy;
    const double cross = -c.u_m_s * dy + c.v_m_s * dx;
    const double v = settings.speed_m_s;
    if (std::fabs(cross) > v) {
        result.outcome = LegOutcome::impassable_cross_current;
        return result;
    }
    result.speed_m_s = std::sqrt(v * v - cross * cross) + along;
    if (result.speed_m_s <= kMinGroundSpeedM_s) result.outcome = LegOutcome::impassable_head_current;
    return result;
}

LegTime blocked(const GroundSpeed& speed) {
    LegTime result;
    result.outcome = speed.outcome;
    result.blocking_status = speed.status;
    return result;
}

// Table I's ceil(1/h) segments (dives) of a leg.
long segment_count(const TravelSettings& settings) {
    const double h = settings.segment_fraction > 0.0 && settings.segment_fraction <= 1.0 ? settings.segment_fraction : 1.0;
    return static_cast<long>(std::ceil(1.0 / h - 1e-12));
}

bool held(SampleStatus status) {
    return status == SampleStatus::held_first_step || status == SampleStatus::held_last_step;
}

// travel_time_segment, for a field with (kSeabed) or without seabed depths.
template <bool kSeabed>
LegTime segment_time(const CurrentField& field, PlanePoint from, PlanePoint to, double from_depth_m, double to_depth_m,
                     double t_start_utc_s, const TravelSettings& settings, double speed_hint_m_s, double limit_s) {
    LegTime result;
    const double ex = to.x_m - from.x_m, ey = to.y_m - from.y_m;
    const double length_m = std::sqrt(ex * ex + ey * ey);  // (not hypot: see distance())
    if (length_m <= 0.0) return result;
    const double dx = ex / length_m, dy = ey / length_m;
    const double step_limit_m = settings.step_m > 0.0 ? settings.step_m : length_m;
    const double step_limit_s = settings.step_s > 0.0 ? settings.step_s : 1e300;
    double t = t_start_utc_s;
    double s = 0.0;
    double previous_speed_m_s = speed_hint_m_s;
    if (!(previous_speed_m_s > 0.0)) {
        // No hint: sample the start once to time the first step.
        const GroundSpeed start = ground_speed<kSeabed>(field, from.x_m, from.y_m, from_depth_m, t, dx, dy, settings);
        if (start.outcome != LegOutcome::passable) return blocked(start);
        previous_speed_m_s = start.speed_m_s;
    }
    while (s < length_m) {
        // Steps of at most step_m and of about step_s at the previous speed;
        // a last sliver is folded into the step before it.
        // (Both positive and finite: a plain comparison, not fmin's call.)
        const double step_by_time_m = previous_speed_m_s * step_limit_s;
        double step_m = step_limit_m < step_by_time_m ? step_limit_m : step_by_time_m;
        if (length_m - s < 1.5 * step_m) step_m = length_m - s;
        // One sample per step, at its middle, at the time the glider gets
        // there if it keeps the previous step's speed.
        const double s_mid = s + 0.5 * step_m;
        const double t_mid_estimate = t + 0.5 * step_m / previous_speed_m_s;
        const GroundSpeed mid = ground_speed<kSeabed>(field, from.x_m + dx * s_mid, from.y_m + dy * s_mid,
                                             from_depth_m + (to_depth_m - from_depth_m) * (s_mid / length_m),
                                             t_mid_estimate, dx, dy, settings);
        if (mid.outcome != LegOutcome::passable) return blocked(mid);
        result.used_held_forecast = result.used_held_forecast || held(mid.status);
        t += step_m / mid.speed_m_s;
        s += step_m;
        previous_speed_m_s = mid.speed_m_s;
        if (t - t_start_utc_s > limit_s) {
            result.outcome = LegOutcome::over_time_limit;
            return result;
        }
    }
    result.end_speed_m_s = previous_speed_m_s;
    result.time_s = t - t_start_utc_s;
    return result;
}

// start_speeds' answer: which profiles can start (the rest's times are
// their blocked results).
struct StartSpeeds {
    bool passable[kMaxDiveProfiles] = {};
};

template <bool kSeabed>
StartSpeeds start_speeds_in(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfileSet& profiles,
                            std::size_t flown, double t_utc_s, const TravelSettings& settings, double* speed_m_s,
                            LegTime* times) {
    StartSpeeds result;
    // The direction exactly as segment_time finds it.
    const double ex = to.x_m - from.x_m, ey = to.y_m - from.y_m;
    const double length_m = std::sqrt(ex * ex + ey * ey);
    if (length_m <= 0.0) {  // no segment: segment_time returns at once
        for (std::size_t i = 0; i < flown; ++i) {
            result.passable[i] = true;
            speed_m_s[i] = 0.0;
        }
        return result;
    }
    const double dx = ex / length_m, dy = ey / length_m;
    GroundSpeed speeds[kMaxDiveProfiles];
    for (std::size_t i = 0; i < flown; ++i) {
        const double depth_m = profiles[i].climb_to_m;
        std::size_t same = 0;
        while (same < i && profiles[same].climb_to_m != depth_m) ++same;
        speeds[i] = same < i ? speeds[same] : ground_speed<kSeabed>(field, from.x_m, from.y_m, depth_m, t_utc_s, dx, dy, settings);
        result.passable[i] = speeds[i].outcome == LegOutcome::passable;
        speed_m_s[i] = speeds[i].speed_m_s;
        if (!result.passable[i]) times[i] = blocked(speeds[i]);
    }
    return result;
}

// The start speed of each of the first `flown` profiles over the segment
// from-to at t (into speed_m_s), or its blocked time (into times).
StartSpeeds start_speeds(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfileSet& profiles,
                         std::size_t flown, double t_utc_s, const TravelSettings& settings, double* speed_m_s,
                         LegTime* times) {
    return field.has_seabed_depths()
               ? start_speeds_in<true>(field, from, to, profiles, flown, t_utc_s, settings, speed_m_s, times)
               : start_speeds_in<false>(field, from, to, profiles, flown, t_utc_s, settings, speed_m_s, times);
}

}  // namespace

const char* navigability_block_name(NavigabilityBlock block) {
    switch (block) {
        case NavigabilityBlock::none: return "none";
        case NavigabilityBlock::outside_region: return "outside_region";
        case NavigabilityBlock::land: return "land";
        case NavigabilityBlock::shallow_water: return "shallow_water";
        case NavigabilityBlock::restricted_area: return "restricted_area";
        case NavigabilityBlock::coastline: return "coastline";
    }
    return "unknown";
}

const char* leg_outcome_name(LegOutcome outcome) {
    switch (outcome) {
        case LegOutcome::passable: return "passable";
        case LegOutcome::impassable_cross_current: return "impassable_cross_current";
        case LegOutcome::impassable_head_current: return "impassable_head_current";
        case LegOutcome::not_navigable: return "not_navigable";
        case LegOutcome::over_time_limit: return "over_time_limit";
    }
    return "unknown";
}

LegTime travel_time_segment(const CurrentField& field, PlanePoint from, PlanePoint to, double from_depth_m,
                            double to_depth_m, double t_start_utc_s, const TravelSettings& settings,
                            double speed_hint_m_s, double limit_s) {
    return field.has_seabed_depths()
               ? segment_time<true>(field, from, to, from_depth_m, to_depth_m, t_start_utc_s, settings, speed_hint_m_s, limit_s)
               : segment_time<false>(field, from, to, from_depth_m, to_depth_m, t_start_utc_s, settings, speed_hint_m_s, limit_s);
}

LegTime travel_time_glider(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfile& profile,
                           double t_start_utc_s, const TravelSettings& settings, double limit_s) {
    const long segments = segment_count(settings);
    const double sx = (to.x_m - from.x_m) / static_cast<double>(segments);
    const double sy = (to.y_m - from.y_m) / static_cast<double>(segments);
    LegTime result;
    double t = t_start_utc_s;
    PlanePoint start = from;
    for (long i = 0; i < segments; ++i) {
        const PlanePoint end{start.x_m + sx, start.y_m + sy};
        const LegTime segment = travel_time_segment(field, start, end, profile.climb_to_m, profile.dive_to_m, t,
                                                    settings, result.end_speed_m_s, limit_s - (t - t_start_utc_s));
        if (!segment.passable()) return segment;
        result.end_speed_m_s = segment.end_speed_m_s;
        result.used_held_forecast = result.used_held_forecast || segment.used_held_forecast;
        t += segment.time_s;
        start = end;
    }
    result.time_s = t - t_start_utc_s;
    return result;
}

LegTime choose_profile(const LegTime* times, const DiveProfileSet& profiles, const TravelSettings& settings) {
    int best = -1;
    for (std::size_t i = 0; i < profiles.size(); ++i) {
        if (times[i].passable() && (best < 0 || times[i].time_s < times[best].time_s)) best = static_cast<int>(i);
    }
    if (best < 0) {
        // Report the most telling reason: a leg abandoned over the caller's
        // limit (it may be passable), then a current that defeats the glider
        // over a missing-water one, since it may change with another profile.
        LegTime result = profiles.size() ? times[0] : LegTime{};
        for (std::size_t i = 0; i < profiles.size(); ++i) {
            if (times[i].outcome != LegOutcome::not_navigable && result.outcome != LegOutcome::over_time_limit) {
                result = times[i];
            }
        }
        result.profile_index = -1;
        return result;
    }
    int chosen = best;
    if (settings.choice == ProfileChoice::deepest_within_margin) {
        const double limit_s = times[best].time_s * (1.0 + settings.deep_margin_fraction);
        for (std::size_t i = 0; i < profiles.size(); ++i) {
            if (!times[i].passable() || times[i].time_s > limit_s) continue;
            const double amplitude = profiles[i].amplitude_m(), chosen_amplitude = profiles[chosen].amplitude_m();
            if (amplitude > chosen_amplitude || (amplitude == chosen_amplitude && times[i].time_s < times[chosen].time_s)) {
                chosen = static_cast<int>(i);
            }
        }
    }
    LegTime result = times[chosen];
    result.profile_index = chosen;
    return result;
}

LegTime leg_travel_time(const CurrentField& field, PlanePoint from, PlanePoint to, const DiveProfileSet& profiles,
                        double t_start_utc_s, const TravelSettings& settings, double limit_s) {
    // A profile slower than `bound_s` can be neither chosen nor kept: for
    // fastest, slower than the fastest so far or than the caller's limit; for
    // deepest_within_margin, outside the margin of the fastest so far (the
    // caller's limit is not applied there, as a deeper, slower choice over the
    // limit must still be reported as such and not replaced by a faster one).
    const bool fastest = settings.choice == ProfileChoice::fastest;
    double bound_s = fastest ? limit_s : kNoTimeLimit;
    LegTime times[kMaxDiveProfiles];
    const std::size_t flown = field.varies_with_depth() ? profiles.size() : (profiles.size() > 0 ? 1 : 0);
    // Segment by segment, every profile before the next segment (Table I's
    // dives, as travel_time_glider flies them one profile at a time): the
    // points a segment samples are then still in the current model's column
    // cache when the next profile samples them at its depths, where a leg
    // longer than the cache holds would have evicted them between profiles.
    // Until the last segment no profile is done, so none can bound another;
    // in the last, each finished profile bounds the ones after it. The
    // answer is the one profile after profile gives.
    const long segments = segment_count(settings);
    const double sx = (to.x_m - from.x_m) / static_cast<double>(segments);
    const double sy = (to.y_m - from.y_m) / static_cast<double>(segments);
    double t_s[kMaxDiveProfiles];
    bool flying[kMaxDiveProfiles];
    for (std::size_t i = 0; i < flown; ++i) {
        times[i] = LegTime{};
        t_s[i] = t_start_utc_s;
        flying[i] = true;
    }
    PlanePoint start = from;
    // The first segment's start speed, one sample per climb depth: profiles
    // that climb to the same depth sample the same point (what the segment
    // would sample itself, given no hint, to the bit).
    double start_speed_m_s[kMaxDiveProfiles];
    if (segments > 0) {
        const StartSpeeds first = start_speeds(field, from, PlanePoint{from.x_m + sx, from.y_m + sy}, profiles, flown,
                                               t_start_utc_s, settings, start_speed_m_s, times);
        for (std::size_t i = 0; i < flown; ++i) flying[i] = first.passable[i];
    }
    for (long k = 0; k < segments; ++k) {
        const PlanePoint end{start.x_m + sx, start.y_m + sy};
        const bool last = k + 1 == segments;
        for (std::size_t i = 0; i < flown; ++i) {
            if (!flying[i]) continue;
            const double elapsed_s = t_s[i] - t_start_utc_s;
            const double hint_m_s = k == 0 ? start_speed_m_s[i] : times[i].end_speed_m_s;
            const LegTime segment = travel_time_segment(field, start, end, profiles[i].climb_to_m, profiles[i].dive_to_m,
                                                        t_s[i], settings, hint_m_s, bound_s - elapsed_s);
            if (!segment.passable()) {
                times[i] = segment;
                flying[i] = false;
                continue;
            }
            times[i].end_speed_m_s = segment.end_speed_m_s;
            times[i].used_held_forecast = times[i].used_held_forecast || segment.used_held_forecast;
            t_s[i] += segment.time_s;
            if (!last) continue;
            times[i].time_s = t_s[i] - t_start_utc_s;
            const double profile_bound_s = fastest ? times[i].time_s : times[i].time_s * (1.0 + settings.deep_margin_fraction);
            if (profile_bound_s < bound_s) bound_s = profile_bound_s;
        }
        start = end;
    }
    for (std::size_t i = flown; i < profiles.size(); ++i) times[i] = times[0];
    LegTime result = choose_profile(times, profiles, settings);
    if (result.passable() && result.time_s > limit_s) {
        result = LegTime{};
        result.outcome = LegOutcome::over_time_limit;
    }
    return result;
}

}  // namespace glidepath
