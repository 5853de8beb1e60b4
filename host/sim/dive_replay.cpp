#include "sim/dive_replay.hpp"

#include <algorithm>
#include <cmath>

#include "base/current_field.hpp"
#include "base/transverse_mercator.hpp"
#include "glidepath/units.hpp"
#include "flight/glider_flight.hpp"
#include "ocean/dive_history.hpp"
#include "ocean/forecast_error_estimate.hpp"

namespace glidepath {

namespace {

using slocum::Deployment;
using slocum::Dive;

bool known(double v) { return v == v; }

constexpr double kWgs84A = 6378137.0, kWgs84InvF = 298.257223563;
constexpr double kDefaultSwitchM = 1000.0;  // when no dive of the deployment switched waypoints (or under 1 m)
constexpr double kReplayStepS = 10.0;
constexpr std::size_t kMinDivesForErrorModel = 10;  // fewer replayed dives: no fit (the defaults stay)

// The same current everywhere, at every depth and time (plane x/y); no seabed.
class UniformCurrent final : public CurrentField {
public:
    UniformCurrent(double u_m_s, double v_m_s) : u_(u_m_s), v_(v_m_s) {}
    CurrentSample sample(double, double, double, double) const override { return CurrentSample{u_, v_, SampleStatus::ok}; }
    double seabed_depth_m(double, double) const override { return std::numeric_limits<double>::infinity(); }
    double speed_bound_m_s() const override { return std::hypot(u_, v_); }
    bool varies_with_depth() const override { return false; }
    bool has_seabed_depths() const override { return false; }

private:
    double u_, v_;
};

// The DAC the onboard estimate predicts for `dive` from `history` (the
// dives before it) with no forecast: its estimated field averaged over the
// dive's time at its start fix (east, north).
bool estimated_dac(const DacHistory& before, const Dive& dive, double& east, double& north) {
    if (before.count == 0) return false;
    const TransverseMercator frame(dive.start.lat_deg, dive.start.lon_deg, kWgs84A, kWgs84InvF, 1.0);
    DacHistory history = before;
    // The estimate judges its newest dive against the others: give it the
    // newest known one (the dive before this) as the newest.
    const UniformCurrent no_forecast(0.0, 0.0);
    const EstimateSettings settings;
    const ForecastErrorEstimate estimate =
        estimate_forecast_error(no_forecast, frame, history, settings, dive.dive_utc_s);
    const EstimatedField field(no_forecast, estimate, 20000.0, 6 * 3600.0);
    constexpr int kSamples = 5;
    double u = 0.0, v = 0.0;
    for (int s = 0; s < kSamples; ++s) {
        const double t = dive.dive_utc_s + (s + 0.5) / kSamples * dive.underwater_s();
        const CurrentSample c = field.sample(0.0, 0.0, 0.0, t);
        u += c.u_m_s / kSamples;
        v += c.v_m_s / kSamples;
    }
    // Plane x/y at the start fix back to east/north (the basis is orthonormal).
    const EastNorthBasis basis = frame.east_north_basis(GeoPoint{dive.start.lat_deg, dive.start.lon_deg});
    const PlanePoint e = basis.to_plane(1.0, 0.0), n = basis.to_plane(0.0, 1.0);
    east = u * e.x_m + v * e.y_m;
    north = u * n.x_m + v * n.y_m;
    return true;
}

// Flies `dive` again through the uniform current (east, north); the miss
// of the predicted surfacing from the real end fix, along and across the
// track from the start fix to the end fix.
SurfacingMiss replay_miss(const Dive& dive, double speed_m_s, double switch_radius_m, double current_east, double current_north) {
    const TransverseMercator frame(dive.start.lat_deg, dive.start.lon_deg, kWgs84A, kWgs84InvF, 1.0);
    const GeoPoint start_geo{dive.start.lat_deg, dive.start.lon_deg};
    const EastNorthBasis basis = frame.east_north_basis(start_geo);
    const PlanePoint start = frame.forward(start_geo);
    const PlanePoint current = basis.to_plane(current_east, current_north);
    const UniformCurrent field(current.x_m, current.y_m);
    std::vector<PlanePoint> waypoints;
    for (const slocum::CommandedWaypoint& w : dive.waypoints) waypoints.push_back(frame.forward(GeoPoint{w.lat_deg, w.lon_deg}));
    VehicleModel vehicle;
    vehicle.speed_m_s = speed_m_s;
    vehicle.surface_interval_s = dive.underwater_s() + 3600.0;  // no timer surfacing before the real one
    vehicle.waypoint_radius_m = switch_radius_m;
    vehicle.goal_radius_m = 1.0;
    vehicle.step_s = kReplayStepS;
    vehicle.current_correction = dive.current_correction == 1.0;
    // Correcting, the glider drifts its dead reckoning by its m_water_vx/vy
    // numbers as if east/north (of three readings tried on modena and
    // osu684, docs/glider-data.md, the one that turns only the currents
    // flown to true east/north misses least).
    vehicle.initial_estimate_m_s = basis.to_plane(dive.dac_used_east_m_s, dive.dac_used_north_m_s);
    FlightList list;
    list.waypoints = waypoints.data();
    list.count = waypoints.size();
    list.climb_to_m = known(dive.yo_min_depth_m) ? dive.yo_min_depth_m : 0.0;
    list.dive_to_m = known(dive.depth_max_m) ? dive.depth_max_m : 100.0;
    // Past its last waypoint the glider goes on that way (the next point of
    // its list, unknown here): a goal far beyond it.
    const PlanePoint last = waypoints.back();
    const double away = std::hypot(last.x_m - start.x_m, last.y_m - start.y_m);
    const double scale = away > 1.0 ? 1e7 / away : 0.0;
    const PlanePoint goal{start.x_m + (last.x_m - start.x_m) * scale, start.y_m + (last.y_m - start.y_m) * scale + (scale == 0 ? 1e7 : 0)};
    const FlightPrediction flown =
        predict_flight(field, vehicle, start, dive.dive_utc_s, goal, &list, 1, dive.underwater_s());
    const GeoPoint surfaced = frame.inverse(flown.final_position);
    SurfacingMiss miss;
    miss.distance_m = slocum::surface_distance_m(surfaced.lat_deg, surfaced.lon_deg, dive.end.lat_deg, dive.end.lon_deg);
    const PlanePoint end = frame.forward(GeoPoint{dive.end.lat_deg, dive.end.lon_deg});
    const double tx = end.x_m - start.x_m, ty = end.y_m - start.y_m, track = std::hypot(tx, ty);
    const double mx = flown.final_position.x_m - end.x_m, my = flown.final_position.y_m - end.y_m;
    if (track > 1.0) {
        miss.along_m = (mx * tx + my * ty) / track;
        miss.across_m = (tx * my - ty * mx) / track;  // positive: left of the track
    }
    miss.water_run_m = speed_m_s * dive.underwater_s();
    return miss;
}

double rms(double sum_squared, std::size_t count) {
    return count == 0 ? slocum::kUnknown : std::sqrt(sum_squared / (2.0 * static_cast<double>(count)));
}

// The estimate errors whose flights miss as the hindsight replays do: the
// glider's own errors once the current is known (docs/glider-data.md).
void fit_error_model(GliderCheck& check) {
    // Shares of the run weighted by it (sums of squares over sums of
    // squared runs): a long dive says more than a short one.
    double along = 0, across = 0, runs = 0, sum_along = 0, sum_across = 0, forward_along = 0, forward_across = 0;
    std::size_t n = 0;
    std::vector<double> before_fix;
    for (const DiveReplay& r : check.dives) {
        before_fix.push_back(r.before_fix_fraction);
        if (!known(r.hindsight.along_m) || !known(r.forward.along_m) || !(r.hindsight.water_run_m > 0)) continue;
        along += r.hindsight.along_m * r.hindsight.along_m;
        across += r.hindsight.across_m * r.hindsight.across_m;
        forward_along += r.forward.along_m * r.forward.along_m;
        forward_across += r.forward.across_m * r.forward.across_m;
        runs += r.hindsight.water_run_m * r.hindsight.water_run_m;
        sum_along += r.hindsight.along_m;
        sum_across += r.hindsight.across_m;
        ++n;
    }
    if (n < kMinDivesForErrorModel) return;
    ErrorModelFit& fit = check.error_model;
    fit.dives = n;
    fit.hindsight_along_bias_m = sum_along / static_cast<double>(n);
    fit.hindsight_across_bias_m = sum_across / static_cast<double>(n);
    fit.errors.dr_speed_error_fraction = std::sqrt(along / runs);
    fit.errors.compass_bias_deg = std::atan(std::sqrt(across / runs)) / kDegToRad;
    const double share = percentile(before_fix, 0.5);
    if (known(share)) fit.errors.surface_drift_in_dac_fraction = std::fmin(1.0, share);
    fit.forward_along_rms_fraction = std::sqrt(forward_along / runs);
    fit.forward_across_rms_fraction = std::sqrt(forward_across / runs);
}

}  // namespace

double percentile(std::vector<double> values, double fraction) {
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !known(v); }), values.end());
    if (values.empty()) return slocum::kUnknown;
    std::sort(values.begin(), values.end());
    if (fraction == 0.5) {
        const std::size_t n = values.size();
        return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }
    const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
    return values[std::min(values.size(), std::max<std::size_t>(rank, 1)) - 1];
}

GliderCheck check_glider(const Deployment& deployment) {
    GliderCheck check;
    check.glider = deployment.glider;
    std::vector<double> switches;
    for (const Dive& d : deployment.dives) {
        for (const slocum::CommandedWaypoint& w : d.waypoints) switches.push_back(w.distance_at_switch_m);
    }
    const double median_switch = percentile(switches, 0.5);
    const double switch_radius_m = known(median_switch) && median_switch > 1.0 ? median_switch : kDefaultSwitchM;
    DacHistory before;
    double squared_estimator = 0, squared_persistence = 0, squared_mean = 0, sum_east = 0, sum_north = 0;
    std::size_t dacs = 0;
    const Dive* previous = nullptr;  // the dive before, clean or not: its m_speed
    for (std::size_t k = 0; k < deployment.dives.size(); ++k) {
        const Dive& d = deployment.dives[k];
        const Dive* prior = previous;
        previous = &d;
        if (!d.clean() || !known(d.dac_refined_east_m_s)) continue;
        // (DACs as true east/north: the files' lie along the glider's axes.)
        const EastNorth reported = d.refined_dac_east_north();
        double est_east = slocum::kUnknown, est_north = slocum::kUnknown;
        const bool estimated = estimated_dac(before, d, est_east, est_north);
        if (dacs > 0) {
            const double pe = before.newest().dac_east_m_s, pn = before.newest().dac_north_m_s;
            const double me = sum_east / static_cast<double>(dacs), mn = sum_north / static_cast<double>(dacs);
            const auto sq = [&](double e, double n) {
                return (e - reported.east) * (e - reported.east) + (n - reported.north) * (n - reported.north);
            };
            squared_persistence += sq(pe, pn);
            squared_mean += sq(me, mn);
            squared_estimator += sq(est_east, est_north);
            ++check.dac.predicted;
        }
        // The replay needs the glider's waypoints, its speed and its correction mode.
        const double speed = prior != nullptr && known(prior->mean_speed_m_s) ? prior->mean_speed_m_s : d.mean_speed_m_s;
        const char* lacking = d.waypoints.empty() ? "c_wpt_lat/lon"
                              : !known(speed)      ? "m_speed"
                              : !known(d.current_correction) ? "u_use_current_correction"
                              : !known(d.dac_used_east_m_s)  ? "m_water_vx/vy before the dive"
                                                              : nullptr;
        if (lacking != nullptr) {
            ++check.dives_skipped;
            if (check.skipped_for.find(lacking) == std::string::npos) {
                check.skipped_for += (check.skipped_for.empty() ? "" : ", ") + std::string(lacking);
            }
        } else {
            DiveReplay replay;
            replay.dive = k + 1;
            const EastNorth used = d.used_dac_east_north();
            replay.forward = replay_miss(d, speed, switch_radius_m, used.east, used.north);
            replay.hindsight = replay_miss(d, speed, switch_radius_m, reported.east, reported.north);
            replay.estimated = estimated ? replay_miss(d, speed, switch_radius_m, est_east, est_north) : replay.forward;
            replay.forward_miss_m = replay.forward.distance_m;
            replay.hindsight_miss_m = replay.hindsight.distance_m;
            replay.estimated_miss_m = replay.estimated.distance_m;
            if (known(d.surface_time_s) && d.surface_time_s > 0 && d.end.utc_s >= d.surface_utc_s) {
                replay.before_fix_fraction = (d.end.utc_s - d.surface_utc_s) / d.surface_time_s;
            }
            replay.dead_reckoning_miss_m = d.dr_error_m;
            check.dives.push_back(replay);
        }
        before.add(slocum::dive_record(d), kMaxHistoryDives);
        sum_east += reported.east;
        sum_north += reported.north;
        ++dacs;
    }
    fit_error_model(check);
    check.dac.estimator_rms_m_s = rms(squared_estimator, check.dac.predicted);
    check.dac.persistence_rms_m_s = rms(squared_persistence, check.dac.predicted);
    check.dac.mean_rms_m_s = rms(squared_mean, check.dac.predicted);
    return check;
}

}  // namespace glidepath
