// The onboard replanner: after a surfacing, from the GPS fix toward the next
// subordinate target of the mission plan, with the shared search and
// smoothing, optionally correcting the forecast near the glider with the
// depth-averaged current it measured. No heap after setup(); no exceptions.
//
// Target choice: targets already passed (a later target is nearer the fix
// than the target itself is to that later target) are skipped; a target
// closer than target_close_m is skipped for the next; an intermediate target
// whose earliest possible arrival (distance / (V + the tile's largest
// current)) is later than its planned time plus lateness_tolerance_s, or
// later than the forecast's end, can no longer be met and is skipped. The goal
// is never skipped. If the chosen target is impassable the next is tried.
//
// Correction: delta = measured DAC - the forecast's depth-averaged current at
// the fix and time (mean over the mission's dive depths); the corrected
// current is forecast + delta * exp(-distance / dac_length_scale_m) *
// exp(-|t - t_fix| / dac_time_scale_s).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "current_field.hpp"
#include "glider_flight.hpp"
#include "planner.hpp"
#include "replan_inputs.hpp"
#include "tile_current_model.hpp"

namespace glidepath {

enum class ReplanStatus : std::uint8_t {
    planned = 0,       // a route to the chosen target
    partial,           // compute deadline: the best partial route toward it
    no_target_left,    // every target passed, unmet or impassable
    bad_request,       // the fix is outside the tile or not navigable, bad plan values
    capacity_exceeded, // the replanning area needs more than the configured capacity
    internal_error,    // a broken invariant (GLIDEPATH_ASSERT): reported, nothing written
};

// The longest goto list a replan writes.
inline constexpr std::size_t kMaxReplanWaypoints = 64;

const char* replan_status_name(ReplanStatus status);

// The forecast plus a measured depth-averaged current difference that decays
// with distance from the fix and with time.
class CorrectedField final : public CurrentField {
public:
    CorrectedField(const CurrentField& forecast, PlanePoint fix, double t_fix_utc_s, double delta_u_m_s,
                   double delta_v_m_s, double length_scale_m, double time_scale_s);
    CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const override;
    double seabed_depth_m(double x_m, double y_m) const override { return forecast_.seabed_depth_m(x_m, y_m); }
    // The correction adds at most |delta| anywhere.
    double speed_bound_m_s() const override {
        return forecast_.speed_bound_m_s() + std::hypot(delta_u_m_s_, delta_v_m_s_);
    }
    double directional_bound_m_s(double ex, double ey) const override {
        return forecast_.directional_bound_m_s(ex, ey) + std::hypot(delta_u_m_s_, delta_v_m_s_);
    }
    bool varies_with_depth() const override { return forecast_.varies_with_depth(); }  // the correction is depth-uniform
    double first_time_utc_s() const override { return forecast_.first_time_utc_s(); }
    double last_time_utc_s() const override { return forecast_.last_time_utc_s(); }

private:
    const CurrentField& forecast_;
    PlanePoint fix_;
    double t_fix_utc_s_, delta_u_m_s_, delta_v_m_s_, length_scale_m_, time_scale_s_;
};

// The forecast's depth-averaged current at a place and time over
// [top_m, bottom_m] (clipped to the seabed): the mean of 11 samples.
bool depth_averaged_current(const CurrentField& field, PlanePoint p, double t_utc_s, double top_m, double bottom_m,
                            double& u_m_s, double& v_m_s);

struct ReplanResult {
    ReplanStatus status = ReplanStatus::no_target_left;
    PlanStatus plan_status = PlanStatus::impassable;
    int target_index = -1;           // into the plan's targets
    double eta_utc_s = 0.0;          // at the target (or the partial route's end), as the glider flies the list
    double ideal_eta_utc_s = 0.0;    // the search's, with ideal steering and no surfacings
    bool eta_flown = false;          // eta from the vehicle model (false: it did not arrive; eta is ideal)
    FlightEnd flight_end = FlightEnd::out_of_time;  // how the vehicle model's flight of the list ended
    double lateness_s = 0.0;         // eta minus the target's planned time
    std::size_t waypoint_count = 0;  // goto waypoints (the fix excluded)
    PlanWaypoint waypoints[kMaxReplanWaypoints];
    double climb_to_m = 0.0, dive_to_m = 0.0;  // profile of the first leg
    double dac_delta_u_m_s = 0.0, dac_delta_v_m_s = 0.0;
    std::uint64_t expansions = 0;
};

class Replanner {
public:
    Replanner() = default;
    Replanner(const Replanner&) = delete;  // owns views into its memory block
    Replanner& operator=(const Replanner&) = delete;

    // Bytes setup() needs for a plan's capacities.
    static std::size_t required_bytes(const MissionPlanFile& plan);
    [[nodiscard]] Status setup(void* memory, std::size_t bytes, const MissionPlanFile& plan);

    // Replans from `state` through `tile` (the planner never allocates).
    [[nodiscard]] ReplanResult replan(const tile::Tile& tile, const MissionPlanFile& plan, const SurfacingState& state);

private:
    // The tile's largest current, scanned once per tile (it bounds A*).
    double max_current_m_s(const tile::Tile& tile);

    static PlannerCapacity capacity_for(const MissionPlanFile& plan);
    // The search request from the fix toward one target, its lattice
    // coarsened until it fits the configured capacity.
    PlanRequest replan_request(const tile::TileHeader& h, const MissionPlanFile& plan, PlanePoint fix, PlanePoint target,
                               double now) const;
    // Smooths (and if asked, reduces) the path the planner found, and takes
    // its first waypoints, ideal ETA and first profile into `result`.
    void take_route(const MissionPlanFile& plan, std::size_t found_count, bool refine, ReplanResult& result);
    // `result`'s goto list flown from the fix by the vehicle model, with
    // `estimate_m_s` (the measured DAC) as the glider's first estimate.
    static FlightPrediction flown_eta(const CurrentField& field, const MissionPlanFile& plan, const ReplanResult& result,
                                      PlanePoint fix, double now, PlanePoint target, PlanePoint estimate_m_s);

    Planner planner_;
    PlanningSpace space_;
    const std::int16_t* max_current_samples_ = nullptr;
    std::int64_t max_current_created_utc_s_ = 0;
    double max_current_m_s_ = 0.0;
    PlanWaypoint* path_ = nullptr;
    std::size_t path_capacity_ = 0;
    DiveProfileSet profiles_;
};

}  // namespace glidepath
