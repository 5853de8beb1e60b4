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
// is never skipped. If the chosen target is impassable the next is tried;
// the last is searched again in the grown areas of region_margins.hpp (the
// host's rule) before the replan reports no target left.
//
// Routes: the search at the glider's speed, then as for 0.8 and 0.65 of it,
// until one is flown to the target by the vehicle model (glider_flight.hpp);
// if none is, the target itself as a one-point list, then both with the
// list switching wider (kWideListRadiiM), then the approach from upstream
// (kUpstreamLeadS), the first whose flight arrives; else the ideal route,
// or, given the list being flown, that list (status kept). A route flown is
// taken over the list being flown only when clearly earlier
// (kReplaceMarginS). A fix past the tile's forecast replans with its last
// currents held for up to the plan's forecast_hold_s (default 0).
//
// Correction: the forecast-error estimate of the mission's recent dives
// (forecast_error_estimate.hpp): each DAC against the forecast averaged
// along its dive, a fit of bias, amplitude, phase and displacement, a gate
// on wild DACs, and the newest dive's unexplained residual spread around
// the fix. The corrected field is what the replan searches and predicts its
// ETA with.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"
#include "replan/dac_history.hpp"
#include "ocean/forecast_error_estimate.hpp"
#include "flight/glider_flight.hpp"
#include "search/planner.hpp"
#include "replan/progress_watch.hpp"
#include "replan/replan_inputs.hpp"
#include "ocean/tile_current_model.hpp"

namespace glidepath {

enum class ReplanStatus : std::uint8_t {
    planned = 0,       // a route to the chosen target
    kept,              // the list being flown is predicted no later than a new route: keep it
    partial,           // compute deadline: the best partial route toward it
    no_target_left,    // every target passed, unmet or impassable
    bad_request,       // the fix is outside the tile or not navigable, bad plan values
    capacity_exceeded, // the replanning area needs more than the configured capacity
    internal_error,    // a broken invariant (GLIDEPATH_ASSERT): reported, nothing written
};

// The goto list the glider is flying (its waypoints in order, plane
// metres), for the replan to compare a new route with.
struct CurrentGotoList {
    const PlanePoint* waypoints = nullptr;
    std::size_t count = 0;
    double climb_to_m = 0.0, dive_to_m = 100.0;
    double waypoint_radius_m = 0.0;  // its list_when_wpt_dist (0: the plan's waypoint_radius_m)
};

// A new route replaces the list being flown only when it is predicted
// earlier by more than this, or by this fraction of the time to go.
inline constexpr double kReplaceMarginS = 900.0;
inline constexpr double kReplaceMarginFraction = 0.01;

// Where nothing else is flown to a target in a current the glider cannot
// stem, the list approaches it from upstream: via the point this long
// upstream of it in the current there (a pilot's aim-off), tried in order,
// the shortest first. The longer leads are for a current that sweeps the
// glider past the target while it crosses into it (about the crossing's
// width over the glider's speed: 8 h is some 9 km at 0.3 m/s).
inline constexpr double kUpstreamLeadS[] = {2.0 * 3600.0, 4.0 * 3600.0, 6.0 * 3600.0, 8.0 * 3600.0};
// The list switches from that point to the target within the plan's radius
// (0) or, where only so does the glider arrive, the wider ones: the point
// lies in the current, and is only to be passed.
inline constexpr double kUpstreamAimRadiiM[] = {0.0, kWideListRadiiM[0], kWideListRadiiM[1]};

// A subordinate target short of the last counts as reached within its
// list's switching radius, but never wider than this: a list switching at
// 5 km would otherwise count a glider 10 km off the target (in a gyre, on
// the wrong side of it) as there.
inline constexpr double kMaxPassedTargetRadiusM = 2000.0;

// The longest goto list a replan writes.
inline constexpr std::size_t kMaxReplanWaypoints = 64;

const char* replan_status_name(ReplanStatus status);

// The last time a replan at `now` may use a tile whose forecast ends at
// `forecast_end_utc_s`: that end; or, where the fix is already past it, that
// end plus the plan's forecast_hold_s, the tile's last currents held
// (persistence, corrected by the DAC estimate), as the host plan holds them.
inline double usable_forecast_end_utc_s(double forecast_end_utc_s, double now_utc_s, const MissionPlanFile& plan) {
    return now_utc_s > forecast_end_utc_s ? forecast_end_utc_s + plan.forecast_hold_s : forecast_end_utc_s;
}

// The first of `count` targets not yet passed from `fix`: a target is passed
// when a later one is nearer the fix than to it.
std::size_t first_target_not_passed(PlanePoint fix, const PlanePoint* targets, std::size_t count);

struct ReplanResult {
    ReplanStatus status = ReplanStatus::no_target_left;
    PlanStatus plan_status = PlanStatus::impassable;
    int target_index = -1;           // into the plan's targets
    double eta_utc_s = 0.0;          // at the target (or the partial route's end), as the glider flies the list
    double kept_eta_utc_s = 0.0;     // the list being flown, flown on to the target (0: no list given, or it does not arrive)
    double ideal_eta_utc_s = 0.0;    // the search's, with ideal steering and no surfacings
    bool eta_flown = false;          // eta from the vehicle model (false: it did not arrive; eta is ideal)
    // The list also flown with the glider's own estimate errors both ways
    // (onboard/flight/glider_flight.hpp EstimateErrors): how many of the two
    // arrive, and the latest arrival (with eta's) when eta is flown.
    std::size_t error_flights_arrived = 0;
    double eta_latest_utc_s = 0.0;
    FlightEnd flight_end = FlightEnd::out_of_time;  // how the vehicle model's flight of the list ended
    double lateness_s = 0.0;         // eta minus the target's planned time
    std::size_t waypoint_count = 0;  // goto waypoints (the fix excluded)
    PlanWaypoint waypoints[kMaxReplanWaypoints];  // the route: where and when the glider will be
    // What the goto list commands for each waypoint: the waypoint itself, or
    // where displaced (GENIoS-style) so that the glider's own steering and
    // dead reckoning carry it through the waypoint.
    PlanePoint commanded[kMaxReplanWaypoints];
    std::size_t displaced_count = 0;
    double climb_to_m = 0.0, dive_to_m = 0.0;  // profile of the first leg
    // The list's list_when_wpt_dist: 0 for the plan's waypoint_radius_m; wider
    // (kWideListRadiiM) where only so does the vehicle model's glider arrive.
    double list_when_wpt_dist_m = 0.0;
    double region_margin_m = 0.0;    // the route's search area: the fix-target box plus this (above the plan's: grown)
    double dac_delta_u_m_s = 0.0, dac_delta_v_m_s = 0.0;  // the newest DAC minus the forecast's dive average (plane x/y)
    ForecastErrorEstimate estimate;                        // what the replan corrected the forecast with
    std::uint64_t expansions = 0;
    bool work_cut = false;  // the plan's max_replan_expansions ran out: the searches were cut short
    bool sampled_beyond_window = false;  // the tile was a window and the replan needed more of the file
    // The watch on progress toward the target chosen first, and what the
    // replan did about a hold.
    ProgressCheck progress;
    HeldAction held_action = HeldAction::none;
};

class Replanner {
public:
    Replanner() = default;
    Replanner(const Replanner&) = delete;  // owns views into its memory block
    Replanner& operator=(const Replanner&) = delete;

    // Bytes setup() needs for a plan's capacities.
    static std::size_t required_bytes(const MissionPlanFile& plan);
    [[nodiscard]] Status setup(void* memory, std::size_t bytes, const MissionPlanFile& plan);

    // Replans from `state` through `tile` (the planner never allocates),
    // adding the state's dive to `history` (the mission's recent dives, kept
    // by the caller between surfacings) and estimating the forecast's error
    // from it.
    // With `current` (may be null), a route predicted no earlier than
    // flying on with that list is not taken: status kept.
    [[nodiscard]] ReplanResult replan(const tile::Tile& tile, const MissionPlanFile& plan, const SurfacingState& state,
                                      DacHistory& history, const CurrentGotoList* current = nullptr);
    // The same with no history: the state's dive alone.
    [[nodiscard]] ReplanResult replan(const tile::Tile& tile, const MissionPlanFile& plan, const SurfacingState& state);

    // The coastline every replan keeps its clearance from, in the tile's
    // plane (the mission plan file's, converted; must outlive the replans);
    // null: none.
    void set_coastline(const Coastline* coastline) { coastline_ = coastline; }
    // The restricted areas every replan keeps out of (the mission plan
    // file's, in the tile's plane; must outlive the replans).
    void set_restricted_areas(const RestrictedArea* areas, std::size_t count) {
        areas_ = areas;
        area_count_ = count;
    }

private:
    const Coastline* coastline_ = nullptr;
    const RestrictedArea* areas_ = nullptr;
    std::size_t area_count_ = 0;
    // replan() through the forecast model made from `tile`.
    ReplanResult replan_through(const tile::Tile& tile, const TileCurrentModel& forecast, const MissionPlanFile& plan,
                                const SurfacingState& state, DacHistory& history, const CurrentGotoList* current);
    // The routes searched toward one target (replan_through).
    struct TargetSearch {
        bool have_route = false;                   // a route was found; the one taken is in the result
        ReplanResult first_try;                    // the ideal route, when no flight arrives
        FlightSpread result_spread, first_spread;  // the flights of the one taken and of the ideal
    };
    // Searches from `fix` toward target `k` (plane `target`; the mission's
    // last when `final_target`): the ideal route, then a slower glider's,
    // until one is flown there; in the fix-target box plus the plan's
    // margin and, for the last target where that holds none, the grown
    // boxes. Fills `result` and `search`; false when the replan ends here
    // with `result` (its status, or sampled_beyond_window, says why).
    bool search_target(const tile::TileHeader& h, const CurrentField& corrected, const MissionPlanFile& plan, PlanePoint fix,
                       double now, PlanePoint target, std::size_t k, bool final_target, PlanePoint measured,
                       ReplanResult& result, TargetSearch& search);
    // Held (result.progress), as the plan's held_response asks: routes
    // `result` (toward target `k`) to the next subordinate target through
    // `corrected` (1, 2), else through `forecast` corrected with the
    // estimate trusted kHeldTrustScale times farther and longer (2),
    // whichever first is flown there; says which in result.held_action.
    // True when it took one (the list being flown is then not kept).
    bool respond_to_hold(const tile::TileHeader& h, const TileCurrentModel& forecast, const CurrentField& corrected,
                         double forecast_end_utc_s, const MissionPlanFile& plan, PlanePoint fix, double now,
                         const PlanePoint* targets, std::size_t k, PlanePoint measured, ReplanResult& result);
    // True when `h` is a decoded window that holds less of the search area
    // (the box of `fix` and `target` plus `margin_m`) than its file does.
    static bool window_cuts_area(const tile::TileHeader& h, double margin_m, PlanePoint fix, PlanePoint target);
    // The tile's largest current, scanned once per tile (it bounds A*).
    double max_current_m_s(const tile::Tile& tile);

    static PlannerCapacity capacity_for(const MissionPlanFile& plan);
    // The search request from the fix toward one target over their box
    // plus `margin_m`, its lattice coarsened until it fits the capacity.
    PlanRequest replan_request(const tile::TileHeader& h, const MissionPlanFile& plan, PlanePoint fix, PlanePoint target,
                               double now, double margin_m) const;
    // Smooths (and if asked, reduces) the path the planner found, and takes
    // its first waypoints, ideal ETA and first profile into `result`.
    void take_route(const MissionPlanFile& plan, std::size_t found_count, bool refine, ReplanResult& result);
    // `result`'s goto list flown from the fix by the vehicle model, with
    // `estimate_m_s` (the measured DAC) as the glider's first estimate.
    // Moves `result`'s commanded points by half the miss the vehicle
    // model's glider makes at each (the waypoint less where it truly is when
    // its dead reckoning switches past), up to kDisplacementIterations times,
    // never across what is not navigable (displace_step, as the host does); keeps the soonest flight if it
    // flies better than `spread` (which it then replaces). Returns whether.
    bool displace_commanded(const CurrentField& field, const MissionPlanFile& plan, PlanePoint fix, double now,
                            PlanePoint target, PlanePoint estimate_m_s, ReplanResult& result, FlightSpread& spread) const;
    // Flown exactly and with the glider's estimate errors both ways.
    static FlightSpread flown_eta(const CurrentField& field, const MissionPlanFile& plan, const ReplanResult& result,
                                  PlanePoint fix, double now, PlanePoint target, PlanePoint estimate_m_s);
    // No route toward `target` is flown there by the glider's own steering
    // (`result` holds the ideal one, `first_try`): the target itself as the
    // list, then the route or the target with the list switching wider, then
    // the target approached from upstream; the first that arrives is taken.
    void fly_fallback_lists(const CurrentField& corrected, const MissionPlanFile& plan, PlanePoint fix, double now,
                            PlanePoint target, double target_planned_utc_s, PlanePoint measured, const ReplanResult& first_try,
                            const FlightSpread& first_spread, ReplanResult& result, FlightSpread& result_spread) const;
    // The list being flown (`current`, if any) is kept unless `result` flies
    // better with the estimate errors too, its latest arrival earlier by the
    // margin; or when neither flies to the target (status kept).
    static void keep_current_unless_beaten(const CurrentField& corrected, const MissionPlanFile& plan,
                                           const CurrentGotoList* current, PlanePoint fix, double now, PlanePoint target,
                                           double target_planned_utc_s, bool final_target, PlanePoint measured,
                                           const FlightSpread& result_spread, ReplanResult& result);
    // `current`, from its first waypoint not yet passed, flown on from the
    // fix to `target` (the mission's last when `final_target`) by the
    // vehicle model, exactly and with the errors.
    static FlightSpread kept_flight(const CurrentField& field, const MissionPlanFile& plan, const CurrentGotoList& current,
                                    PlanePoint fix, double now, PlanePoint target, PlanePoint estimate_m_s,
                                    double max_duration_s, bool final_target);

    Planner planner_;
    PlanningSpace space_;
    const std::int16_t* max_current_samples_ = nullptr;
    std::int64_t max_current_created_utc_s_ = 0;
    std::uint64_t max_current_shape_ = 0;
    double max_current_m_s_ = 0.0;
    PlanWaypoint* path_ = nullptr;
    std::size_t path_capacity_ = 0;
    DiveProfileSet profiles_;
    DiveResidualField* residual_field_ = nullptr;  // in the block, when the set-up plan's dac_field is 1
};

}  // namespace glidepath
