// The time-optimal path planner shared by host and glider: the paper's TVE
// search (an earliest-arrival, time-dependent Dijkstra, or A* with an
// admissible heuristic) over an implicit lattice graph, then Table II path
// smoothing and an optional waypoint-count reduction.
//
// The graph: vertices on a regular lattice of `lattice_spacing_m` over the
// request's region (independent of the forecast's spacing); each vertex has
// edges to its neighbours in a stencil of primitive offsets (dx, dy) with
// max(|dx|, |dy|) <= stencil_radius: 8, 16, 32, 48 or 80 directions for radius
// 1 to 5, and where the current is so much faster than the glider that
// those cannot cross it, the longer offsets of the strong-current fan that
// point where the glider can hold its track (lattice_stencil.hpp). Nothing is stored per edge. An edge is unusable when it leaves the
// region or crosses a navigability-mask cell (half the lattice spacing) that
// is land, shallower than min_dive_depth_m, or touched by a restricted area.
// Start and goal need not be lattice points: they connect to every lattice
// vertex within stencil_radius + 1 lattice steps.
//
// A* takes the larger of two admissible bounds on the time to the goal: the
// field's global ones (distance over V plus its speed or directional bound),
// and, in strong currents where the capacity gives it blocks, a bound over
// the lattice itself (bound_times_to_goal, docs/planning.md).
//
// Memory: everything (per-vertex arrival, predecessor, profile, heap, mask,
// the lattice bound's blocks, smoothing scratch) lives in one block handed
// to setup(); plan() and smooth() never allocate. No exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"
#include "flight/dive_profiles.hpp"
#include "search/coastline_clearance.hpp"
#include "search/held_track_bound.hpp"
#include "base/bucket_queue.hpp"
#include "base/indexed_heap.hpp"
#include "search/lattice_stencil.hpp"
#include "base/mission_defaults.hpp"
#include "search/planning_space.hpp"
#include "base/transverse_mercator.hpp"
#include "flight/travel_time.hpp"

namespace glidepath {

enum class PlanStatus : std::uint8_t {
    reached = 0,           // a path to the goal
    impassable,            // no path: every route is blocked (by land, areas or current)
    budget_exhausted,      // expansions or time ran out: the best partial path
    capacity_exceeded,     // the graph or path is larger than setup() allowed
    invalid_request,       // see PlanProblem
    internal_error,        // a broken invariant (GLIDEPATH_ASSERT): a bug, reported, never a wrong plan
};

enum class PlanProblem : std::uint8_t {
    none = 0,
    start_outside_region,
    goal_outside_region,
    start_not_navigable,
    goal_not_navigable,
    departure_outside_forecast,
    bad_parameters,
};

const char* plan_status_name(PlanStatus status);
const char* plan_problem_name(PlanProblem problem);

enum class SearchAlgorithm : std::uint8_t { dijkstra, astar };

// A restricted area or obstacle: a simple polygon in plane metres (project
// lat/lon with the tile's TransverseMercator first). Caller-owned vertices.
struct RestrictedArea {
    const PlanePoint* vertices = nullptr;
    std::size_t vertex_count = 0;
};

struct PlannerCapacity {
    std::uint32_t max_vertices = 40000;        // lattice vertices (nx * ny)
    std::uint32_t max_waypoints = 4096;        // longest path kept and smoothed
    // Blocks of regional current bounds for the strong-current bound on the
    // time to the goal (A* in fields where the fan starts); 0: none, and A*
    // uses the field's global bounds alone. 4 bytes a vertex, 192 a block
    // and 32 KB.
    std::uint32_t max_bound_blocks = 0;
    // Room for the blocks' tables of held-track speed bounds (floats: one per
    // fixed offset and per incoming fan offset of a block); a block that
    // finds no room computes them when asked. 4 bytes each.
    std::uint32_t max_bound_speeds = 0;
};

struct PlanRequest {
    PlanePoint start, goal;
    double depart_utc_s = 0.0;
    PlanePoint region_min, region_max;  // lattice bounds, plane metres
    double lattice_spacing_m = defaults::kLatticeSpacingM;
    std::uint8_t stencil_radius = defaults::kStencilRadius;
    // Strong-current fan (lattice_stencil.hpp): rings up to this radius where
    // the current is too fast for the fixed stencil; stencil_radius or less: none.
    std::uint8_t fan_radius = kMaxFanRadius;
    // A lattice refined where the current is strong: with coarse_factor
    // F > 1 and the lattice bound (its blocks), a block whose current stays
    // below the glider's speed uses only every F-th vertex along each axis,
    // joined by the fixed stencil scaled by F; the other blocks use every
    // vertex, the fixed stencil and the fan. 1 (or no lattice bound): every
    // vertex everywhere.
    std::uint8_t coarse_factor = 1;
    // A*'s weight w >= 1 on its bound (keys are arrival + w x bound): the
    // lattice path found arrives within w times the lattice's best, and far
    // fewer vertices are expanded where the bound is loose. 1: the best.
    double search_weight = 1.0;
    double min_dive_depth_m = defaults::kMinDiveDepthM;  // cells shallower than this are unusable
    const RestrictedArea* areas = nullptr;
    std::size_t area_count = 0;
    const Coastline* coastline = nullptr;  // cells near it are blocked (coastline_clearance.hpp); null: none
    const DiveProfileSet* profiles = nullptr;
    TravelSettings travel;
    SearchAlgorithm algorithm = SearchAlgorithm::astar;
    std::uint64_t max_expansions = 0;   // 0: unlimited
    double max_compute_s = 0.0;         // wall-clock budget, 0: unlimited
};

struct PlanWaypoint {
    PlanePoint position;
    double arrival_utc_s = 0.0;
    std::int16_t profile_index = -1;  // dive profile of the leg that ends here (-1 at the start)
};

struct PlanResult {
    PlanStatus status = PlanStatus::impassable;
    PlanProblem problem = PlanProblem::none;
    std::size_t waypoint_count = 0;  // written to the caller's buffer
    double arrival_utc_s = 0.0;      // at the last waypoint
    double path_length_m = 0.0;
    std::uint64_t expansions = 0;
    std::uint64_t edges_evaluated = 0;
    std::uint64_t fan_vertices = 0;  // expansions that added the strong-current fan
    std::uint64_t bound_expansions = 0;  // vertices settled by the backward pass bounding the time to the goal
    std::uint64_t edges_bounded_out = 0;  // edges not costed: their bound arrives no earlier than the tentative
    std::uint64_t deferred_expansions = 0;  // returns to a settled vertex for the edges its first expansion deferred
    bool used_held_forecast = false;
};

class Planner {
public:
    Planner() = default;
    Planner(const Planner&) = delete;  // owns views into its memory block
    Planner& operator=(const Planner&) = delete;

    // Bytes setup() needs for `capacity`.
    static std::size_t required_bytes(const PlannerCapacity& capacity);
    // Hands over the planner's memory, once. invalid_parameters if too small.
    [[nodiscard]] Status setup(void* memory, std::size_t bytes, const PlannerCapacity& capacity);

    // Plans in `space` (built for the request) from its start at its
    // departure to its goal; writes the lattice path (start and goal
    // included) to waypoints[0..capacity).
    [[nodiscard]] PlanResult plan(const PlanningSpace& space, PlanWaypoint* waypoints, std::size_t waypoint_capacity);

    // Table II smoothing of a path from plan() in the same space, in place;
    // returns the new waypoint count. Arrival times and profiles are those of
    // flying the smoothed path.
    [[nodiscard]] std::size_t smooth(const PlanningSpace& space, PlanWaypoint* waypoints, std::size_t count);

    // Waypoint refinement, after smooth(): each interior waypoint
    // moves (8 directions, from half the lattice spacing down to 1/32) while
    // that brings the next waypoint earlier, so legs leave the lattice's
    // directions (in a jet faster than the glider, the best track lies
    // beside the edge of what it can hold, between them). Keeps the path
    // unless the goal is reached no later.
    void refine(const PlanningSpace& space, PlanWaypoint* waypoints, std::size_t count);

    // The optional second pass (Table II marker V): removes waypoints while
    // the arrival at the goal gets later by no more than extra_time_s in
    // total, until at most max_waypoints remain (start and goal count).
    // The waypoints must be as flown (simulate, smooth and refine leave them so).
    [[nodiscard]] std::size_t reduce(const PlanningSpace& space, PlanWaypoint* waypoints, std::size_t count,
                                     std::size_t max_waypoints, double extra_time_s);

private:
    // One plan()'s forward search (planner.cpp).
    struct ForwardSearch;
    // One bound_times_to_goal() pass (planner_goal_bound.cpp).
    struct GoalBoundPass;
    // The path ending at vertex `last`, written into waypoints; `result` with
    // the count, arrival and length filled in (or capacity_exceeded).
    PlanResult write_path(const PlanningSpace& space, std::uint32_t last, PlanWaypoint* waypoints,
                          std::size_t waypoint_capacity, PlanResult result) const;

    // Fills to_go_bound_s_ for the request: for every lattice vertex a lower
    // bound on the time from it to the goal over the lattice (a backward
    // Dijkstra from the goal over every edge the search may use, each costed
    // at its length over the held-track speed bound of the current blocks it
    // crosses); +infinity where no lattice path reaches the goal. `settled`:
    // the vertices it settled. False (no bound) if its heap failed.
    // With coarse_factor > 1 it also marks the blocks the lattice is refined
    // in (LatticeBoundBlock::refined); vertices it leaves out get +infinity.
    bool bound_times_to_goal(const PlanningSpace& space, bool fan, std::uint32_t coarse_factor, std::uint64_t& settled);

    PlannerCapacity capacity_;
    bool ready_ = false;
    // Per-vertex arrays (lattice vertices, then start and goal).
    double* arrival_ = nullptr;
    double* key_ = nullptr;
    std::uint32_t* predecessor_ = nullptr;
    std::int16_t* profile_ = nullptr;
    std::uint8_t* settled_ = nullptr;
    float* to_go_bound_s_ = nullptr;         // per vertex, when max_bound_blocks > 0
    LatticeBoundBlock* bound_blocks_ = nullptr;  // max_bound_blocks of them
    float* bound_speeds_ = nullptr;              // max_bound_speeds of them
    LatticeBoundGrid bound_grid_;               // over them, as the last bound pass cut the lattice
    // The coarse lattice's offsets (the fixed stencil scaled by the coarse
    // factor), after the stencil's in the per-offset arrays below.
    LatticeOffset coarse_offsets_[kMaxFixedOffsets] = {};
    std::size_t coarse_count_ = 0;
    BoundDirection offset_directions_[kMaxLatticeOffsets + kMaxFixedOffsets] = {};  // fixed, fan, then coarse
    double offset_lengths_m_[kMaxLatticeOffsets + kMaxFixedOffsets] = {};
    IndexedHeap heap_;
    // The backward pass's queue, on the heap's two per-vertex arrays (the
    // forward search resets the heap after it) and its own bucket heads.
    BucketQueue buckets_;
    static constexpr std::size_t kBoundBuckets = 8192;
    LatticeStencil stencil_;
    // Smoothing scratch.
    PlanWaypoint* scratch_ = nullptr;
    double* scratch_times_ = nullptr;
};

}  // namespace glidepath
