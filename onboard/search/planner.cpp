#include "search/planner.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "base/memory_carving.hpp"

namespace glidepath {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
// How far past its own key an expansion costs its deferred edges: a glider
// hour (docs/benchmarks.md: an hour spares more costing than it adds returns).
constexpr double kDeferralWindowS = 3600.0;

}  // namespace

std::size_t Planner::required_bytes(const PlannerCapacity& c) {
    const std::size_t vertices = static_cast<std::size_t>(c.max_vertices) + 2;
    const std::size_t bound_bytes =
        c.max_bound_blocks > 0 ? vertices * sizeof(float) + c.max_bound_blocks * sizeof(LatticeBoundBlock) +
                                     c.max_bound_speeds * sizeof(float) + kBoundBuckets * sizeof(std::uint32_t) + 192
                               : 0;
    return vertices * (2 * sizeof(double) + 3 * sizeof(std::uint32_t) + sizeof(std::int16_t) + 1) +
           c.max_waypoints * (sizeof(PlanWaypoint) + 2 * sizeof(double)) + 64 + bound_bytes;
}

Status Planner::setup(void* memory, std::size_t bytes, const PlannerCapacity& capacity) {
    ready_ = false;
    if (memory == nullptr || bytes < required_bytes(capacity) || capacity.max_vertices == 0 ||
        capacity.max_waypoints < 2) {
        return Status::invalid_parameters;
    }
    std::uint8_t* cursor = static_cast<std::uint8_t*>(memory);
    std::uint8_t* const end = cursor + bytes;
    const std::size_t vertices = static_cast<std::size_t>(capacity.max_vertices) + 2;
    arrival_ = carve<double>(cursor, end, vertices);
    key_ = carve<double>(cursor, end, vertices);
    scratch_times_ = carve<double>(cursor, end, 2 * static_cast<std::size_t>(capacity.max_waypoints));
    scratch_ = carve<PlanWaypoint>(cursor, end, capacity.max_waypoints);
    predecessor_ = carve<std::uint32_t>(cursor, end, vertices);
    std::uint32_t* heap_storage = carve<std::uint32_t>(cursor, end, vertices);
    std::uint32_t* positions = carve<std::uint32_t>(cursor, end, vertices);
    profile_ = carve<std::int16_t>(cursor, end, vertices);
    settled_ = carve<std::uint8_t>(cursor, end, vertices);
    to_go_bound_s_ = nullptr;
    bound_blocks_ = nullptr;
    bound_speeds_ = nullptr;
    if (capacity.max_bound_blocks > 0) {
        to_go_bound_s_ = carve<float>(cursor, end, vertices);
        bound_blocks_ = carve<LatticeBoundBlock>(cursor, end, capacity.max_bound_blocks);
        if (capacity.max_bound_speeds > 0) {
            bound_speeds_ = carve<float>(cursor, end, capacity.max_bound_speeds);
            if (!bound_speeds_) return Status::invalid_parameters;
        }
        std::uint32_t* bucket_heads = carve<std::uint32_t>(cursor, end, kBoundBuckets);
        if (!to_go_bound_s_ || !bound_blocks_ || !bucket_heads || !heap_storage || !positions) return Status::invalid_parameters;
        buckets_.setup(heap_storage, positions, bucket_heads, vertices, kBoundBuckets);
    }
    if (!arrival_ || !key_ || !scratch_times_ || !scratch_ || !predecessor_ || !heap_storage || !positions ||
        !profile_ || !settled_) {
        return Status::invalid_parameters;
    }
    heap_.setup(heap_storage, positions, vertices);
    capacity_ = capacity;
    ready_ = true;
    return Status::ok;
}

namespace {

// What is wrong with the request or the space, before any search; none if
// the search can start.
PlanResult check_request(const PlanningSpace& space, const PlannerCapacity& capacity, bool ready,
                         const PlanWaypoint* waypoints, std::size_t waypoint_capacity) {
    PlanResult result;
    const auto invalid = [&result](PlanProblem problem) {
        result.status = PlanStatus::invalid_request;
        result.problem = problem;
        return result;
    };
    if (space.status() == SpaceStatus::capacity_exceeded) {
        result.status = PlanStatus::capacity_exceeded;
        return result;
    }
    if (!ready || !space.ready()) return invalid(PlanProblem::bad_parameters);
    const PlanRequest& request = space.request();
    if (request.profiles == nullptr || request.profiles->size() == 0 || request.stencil_radius < 1 ||
        request.stencil_radius > 5 || !(request.travel.speed_m_s > 0) || waypoints == nullptr || waypoint_capacity < 2) {
        return invalid(PlanProblem::bad_parameters);
    }
    if (static_cast<double>(space.lattice_nx()) * space.lattice_ny() > static_cast<double>(capacity.max_vertices)) {
        result.status = PlanStatus::capacity_exceeded;
        return result;
    }
    if (!space.inside_region(request.start)) return invalid(PlanProblem::start_outside_region);
    if (!space.inside_region(request.goal)) return invalid(PlanProblem::goal_outside_region);
    const CurrentField& field = space.field();
    if (request.depart_utc_s < field.first_time_utc_s() || request.depart_utc_s > field.last_time_utc_s()) {
        return invalid(PlanProblem::departure_outside_forecast);
    }
    if (space.block_at(request.start) != NavigabilityBlock::none) return invalid(PlanProblem::start_not_navigable);
    if (space.block_at(request.goal) != NavigabilityBlock::none) return invalid(PlanProblem::goal_not_navigable);
    result.status = PlanStatus::reached;  // "no problem found"
    return result;
}

// Vertex v's position: lattice vertices first, then the start and the goal.
PlanePoint vertex_position(const PlanningSpace& space, std::uint32_t v) {
    const std::uint32_t nx = space.lattice_nx(), lattice = nx * space.lattice_ny();
    if (v == lattice) return space.request().start;
    if (v == lattice + 1) return space.request().goal;
    return space.lattice_point(v % nx, v / nx);
}

}  // namespace

PlanResult Planner::write_path(const PlanningSpace& space, std::uint32_t last, PlanWaypoint* waypoints,
                               std::size_t waypoint_capacity, PlanResult result) const {
    // Walk back from the last vertex, then reverse into order.
    std::size_t count = 0;
    for (std::uint32_t v = last; v != kNoVertex; v = predecessor_[v]) {
        if (count == waypoint_capacity) {
            result.status = PlanStatus::capacity_exceeded;
            return result;
        }
        waypoints[count].position = vertex_position(space, v);
        waypoints[count].arrival_utc_s = arrival_[v];
        waypoints[count].profile_index = profile_[v];
        ++count;
    }
    for (std::size_t a = 0, b = count - 1; a < b; ++a, --b) {
        const PlanWaypoint t = waypoints[a];
        waypoints[a] = waypoints[b];
        waypoints[b] = t;
    }
    result.waypoint_count = count;
    result.arrival_utc_s = waypoints[count - 1].arrival_utc_s;
    for (std::size_t k = 1; k < count; ++k) result.path_length_m += distance(waypoints[k - 1].position, waypoints[k].position);
    return result;
}

namespace {

// A*'s bound on the time to go from p: the straight distance at the fastest
// ground speed any sample of this field can give (admissible by the field's
// own bound) and, in strong currents, the directional bounds: progress along
// e is at most V + max(e . c), so d_e / (V + max(e . c)) bounds the time.
struct TimeToGoBound {
    static constexpr int kDirections = 16;
    PlanePoint goal;
    double bound_speed = 0.0;
    bool directional = false;
    double ex[kDirections] = {}, ey[kDirections] = {}, speed[kDirections] = {};

    TimeToGoBound(const PlanningSpace& space, const PlanRequest& request, bool with_directions)
        : goal(request.goal), bound_speed(request.travel.speed_m_s + space.field().speed_bound_m_s()), directional(with_directions) {
        for (int k = 0; directional && k < kDirections; ++k) {
            const double angle = 2.0 * 3.14159265358979323846 * k / kDirections;
            ex[k] = std::cos(angle);
            ey[k] = std::sin(angle);
            // A larger divisor only weakens the bound: floor it above zero.
            speed[k] = std::fmax(request.travel.speed_m_s + space.field().directional_bound_m_s(ex[k], ey[k]),
                                 0.05 * request.travel.speed_m_s);
        }
    }
    double operator()(PlanePoint p) const {
        double best = distance(p, goal) / bound_speed;
        if (directional) {
            const double gx = goal.x_m - p.x_m, gy = goal.y_m - p.y_m;
            for (int k = 0; k < kDirections; ++k) {
                const double along = gx * ex[k] + gy * ey[k];
                if (along > 0.0) best = std::fmax(best, along / speed[k]);
            }
        }
        return best;
    }
};

// The depths a vertex's fan samples: the profiles' shallowest, middle and
// deepest; returns how many differ (a field the same at every depth gives
// the same sample at all three: one).
std::size_t fan_sample_depths(const PlanRequest& request, const CurrentField& field, double depths_m[3]) {
    depths_m[0] = 1e300;
    depths_m[1] = 0.0;
    depths_m[2] = -1e300;
    for (std::size_t k = 0; k < request.profiles->size(); ++k) {
        depths_m[0] = std::fmin(depths_m[0], (*request.profiles)[k].climb_to_m);
        depths_m[2] = std::fmax(depths_m[2], (*request.profiles)[k].dive_to_m);
    }
    depths_m[1] = 0.5 * (depths_m[0] + depths_m[2]);
    return field.varies_with_depth() ? 3 : 1;
}

}  // namespace

// One plan()'s forward search: its settings, fixed for the search, and the
// state its expansions share (deferral, failure), with the steps that
// relax edges.
struct Planner::ForwardSearch {
    // (Members ordered by size: the doubles, the indices, then the flags.)
    Planner& planner;
    const PlanningSpace& space;
    const PlanRequest& request;
    PlanResult& result;
    const double spacing;
    TimeToGoBound time_to_go;
    double fan_depths_m[3] = {};
    std::size_t fan_depth_count = 1;
    std::size_t coarse_base = 0;
    double weight = 1.0;  // A*'s weight on its bound (PlanRequest::search_weight)
    PlanePoint origin;
    double goal_i = 0.0, goal_j = 0.0;
    // Deferred costing: where the lattice bound is on, a lattice edge u -> v
    // is costed only once the queue reaches its optimistic key, u's arrival
    // plus the edge's time bound plus v's (weighted) lattice bound, a lower
    // bound on the key of any path through it. An expansion costs the edges
    // whose optimistic key is within kDeferralWindowS of its own key and
    // returns u to the queue at the least optimistic key of the rest. Many
    // are never costed: v is settled first, by a better edge.
    double expansion_key = 0.0;            // the key u was popped at
    double next_deferred_key = kInfinity;  // the least optimistic key left for u's next return
    const std::uint32_t nx, ny, lattice, start, goal;
    std::uint32_t coarse = 1;
    int reach = 1;  // start/goal connect this many lattice steps around them
    bool fan = false;
    bool lattice_bound = false;
    bool astar = false;
    bool defer = false;
    bool first_expansion = true;  // u's first time out of the queue
    bool heap_failed = false;
    // settled_[u] on a return: 1 plus the bits of the edge kinds it deferred.
    static constexpr std::uint8_t kDeferredCoarse = 2, kDeferredFixed = 4, kDeferredFan = 8;
    std::uint8_t deferring_kind = 0, deferred_kinds = 0;

    ForwardSearch(Planner& p, const PlanningSpace& s, PlanResult& r);
    PlanePoint position(std::uint32_t v) const { return vertex_position(space, v); }
    // The lattice bound of vertex v (0 for the goal and the start).
    float lattice_to_go(std::uint32_t v) const { return lattice_bound && v < lattice ? planner.to_go_bound_s_[v] : 0.0f; }
    // Relaxes u -> v; `offset` (lattice to lattice), the index of the
    // stencil offset taking u to v, or -1.
    void relax(std::uint32_t u, std::uint32_t v, long offset);
    // The start's edges: every lattice vertex within `reach` steps.
    void relax_around_start();
    // Lattice vertex u's edges: the coarse stencil from a coarse vertex, the
    // fixed stencil and the fan where the lattice is refined (or uniform),
    // the goal when near; `pending` the edge kinds still to cost on a return.
    void relax_edges_of(std::uint32_t u, std::uint8_t pending);
};

Planner::ForwardSearch::ForwardSearch(Planner& p, const PlanningSpace& s, PlanResult& r)
    : planner(p),
      space(s),
      request(s.request()),
      result(r),
      spacing(s.lattice_spacing_m()),
      time_to_go(s, s.request(),
                 s.request().algorithm == SearchAlgorithm::astar &&
                     s.field().speed_bound_m_s() >= FanSelector::threshold_m_s(s.request().travel.speed_m_s, s.request().stencil_radius)),
      nx(s.lattice_nx()),
      ny(s.lattice_ny()),
      lattice(nx * ny),
      start(lattice),
      goal(lattice + 1) {
    planner.stencil_.build(request.stencil_radius, request.fan_radius);
    // No fan (and no sampling for it) where the field never gets that strong.
    fan = planner.stencil_.fan_count() > 0 &&
          space.field().speed_bound_m_s() >= FanSelector::threshold_m_s(request.travel.speed_m_s, request.stencil_radius);
    fan_depth_count = fan_sample_depths(request, space.field(), fan_depths_m);
    reach = request.stencil_radius + 1;
    // (The directional bounds only where the field is as strong as where the
    // fan starts: elsewhere the isotropic bound is nearly as tight and the
    // tile scan not worth it.) And where the capacity has room, the
    // lattice's own bound: the time to the goal over the lattice at the
    // held-track speed bounds of regional current bounds, which sees a jet a
    // held track cannot cross.
    const std::uint32_t coarse_factor = request.coarse_factor > 1 ? request.coarse_factor : 1;
    lattice_bound = time_to_go.directional && planner.capacity_.max_bound_blocks > 0 &&
                    planner.bound_times_to_goal(space, fan, coarse_factor, result.bound_expansions);
    // The lattice refined where the current is strong needs the bound's
    // blocks (and leaves the vertices it does not use at +infinity there).
    coarse = lattice_bound ? coarse_factor : 1;
    weight = request.search_weight > 1.0 ? request.search_weight : 1.0;
    coarse_base = planner.stencil_.fixed_count() + (fan ? planner.stencil_.fan_count() : 0);
    astar = request.algorithm == SearchAlgorithm::astar;
    origin = space.lattice_point(0, 0);
    goal_i = (request.goal.x_m - origin.x_m) / spacing;
    goal_j = (request.goal.y_m - origin.y_m) / spacing;
    defer = lattice_bound && astar;
}

void Planner::ForwardSearch::relax(std::uint32_t u, std::uint32_t v, long offset) {
    double* const arrival_ = planner.arrival_;
    if (planner.settled_[v]) return;
    const double to_go_bound_s = lattice_to_go(v);
    if (to_go_bound_s == kInfinity) return;  // no lattice path from v reaches the goal
    if (lattice_bound && offset >= 0) {
        const std::uint32_t row = u / nx;  // (u is a lattice vertex: offset >= 0)
        const auto k = static_cast<std::size_t>(offset);
        const LatticeOffset& o = k < coarse_base ? planner.stencil_.offset(k) : planner.coarse_offsets_[k - coarse_base];
        const double earliest = arrival_[u] + planner.bound_grid_.lattice_edge_time_bound(u - row * nx, row, o.dx, o.dy,
                                                                                        planner.offset_directions_[k],
                                                                                        planner.offset_lengths_m_[k], k);
        if (earliest == kInfinity) return;  // no current the blocks allow lets it hold the track
        if (defer) {
            const double optimistic_key = earliest + weight * to_go_bound_s;
            if (!first_expansion && optimistic_key < expansion_key) return;  // costed on an earlier return
            if (optimistic_key > expansion_key + kDeferralWindowS) {
                next_deferred_key = std::fmin(next_deferred_key, optimistic_key);
                deferred_kinds |= deferring_kind;
                return;
            }
        }
        // Cost no leg that cannot arrive earlier than v's tentative arrival.
        if (earliest >= arrival_[v]) {
            ++result.edges_bounded_out;
            return;
        }
    }
    const PlanePoint from = position(u), to = position(v);
    if (space.segment_block(from, to) != NavigabilityBlock::none) return;
    ++result.edges_evaluated;
    // A leg arriving no earlier than v's tentative arrival is of no use:
    // its costing may stop there.
    const double limit_s = arrival_[v] < kInfinity ? arrival_[v] - arrival_[u] : kNoTimeLimit;
    const LegTime step = leg_travel_time(space.field(), from, to, *request.profiles, arrival_[u], request.travel, limit_s);
    if (!step.passable()) return;
    const double arrival = arrival_[u] + step.time_s;
    if (arrival < arrival_[v]) {
        arrival_[v] = arrival;
        planner.key_[v] = arrival + (astar ? weight * std::fmax(time_to_go(to), to_go_bound_s) : 0.0);
        planner.predecessor_[v] = u;
        planner.profile_[v] = static_cast<std::int16_t>(step.profile_index);
        if (!planner.heap_.push_or_decrease(v)) heap_failed = true;
    }
}

void Planner::ForwardSearch::relax_around_start() {
    const double si = (request.start.x_m - origin.x_m) / spacing, sj = (request.start.y_m - origin.y_m) / spacing;
    for (long j = static_cast<long>(std::ceil(sj - reach)); j <= static_cast<long>(std::floor(sj + reach)); ++j) {
        for (long i = static_cast<long>(std::ceil(si - reach)); i <= static_cast<long>(std::floor(si + reach)); ++i) {
            if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
            relax(start, static_cast<std::uint32_t>(j) * nx + static_cast<std::uint32_t>(i), -1);
        }
    }
    if (std::fabs(si - goal_i) <= reach && std::fabs(sj - goal_j) <= reach) relax(start, goal, -1);
}

void Planner::ForwardSearch::relax_edges_of(std::uint32_t u, std::uint8_t pending) {
    const LatticeStencil& stencil = planner.stencil_;
    const long ui = u % nx, uj = u / nx;
    const auto relax_offset = [&](const LatticeOffset& offset, long index) {
        const long i = ui + offset.dx, j = uj + offset.dy;
        if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) return;
        relax(u, static_cast<std::uint32_t>(j) * nx + static_cast<std::uint32_t>(i), index);
    };
    // Where the lattice is refined (or uniform), the fixed stencil and the
    // fan; from a coarse lattice vertex, the coarse stencil, to coarse
    // lattice vertices where either end lies outside refined blocks.
    const auto refined_at = [&](long i, long j) {
        return planner.bound_grid_.block_of_vertex(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)).refined;
    };
    const bool refined = coarse <= 1 || refined_at(ui, uj);
    if (coarse > 1 && ui % coarse == 0 && uj % coarse == 0) {
        deferring_kind = kDeferredCoarse;
        for (std::size_t k = 0; (pending & kDeferredCoarse) && k < planner.coarse_count_; ++k) {
            const LatticeOffset& o = planner.coarse_offsets_[k];
            const long i = ui + o.dx, j = uj + o.dy;
            if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
            if (refined && refined_at(i, j)) continue;
            relax(u, static_cast<std::uint32_t>(j) * nx + static_cast<std::uint32_t>(i), static_cast<long>(coarse_base + k));
        }
    }
    deferring_kind = kDeferredFixed;
    for (std::size_t k = 0; refined && (pending & kDeferredFixed) && k < stencil.fixed_count(); ++k) {
        relax_offset(stencil.fixed(k), static_cast<long>(k));
    }
    deferring_kind = kDeferredFan;
    if (fan && refined && (pending & kDeferredFan)) {
        const PlanePoint p = position(u);
        CurrentSample samples[3];
        for (std::size_t d = 0; d < fan_depth_count; ++d) samples[d] = space.field().sample(p.x_m, p.y_m, fan_depths_m[d], planner.arrival_[u]);
        const FanSelector selector(request.travel.speed_m_s, samples, fan_depth_count, request.stencil_radius);
        if (selector.active()) {
            if (first_expansion) ++result.fan_vertices;
            for (std::size_t k = 0; k < stencil.fan_count(); ++k) {
                if (selector.uses(stencil.fan(k))) relax_offset(stencil.fan(k), static_cast<long>(stencil.fixed_count() + k));
            }
        }
    }
    if (first_expansion && std::fabs(ui - goal_i) <= reach && std::fabs(uj - goal_j) <= reach) relax(u, goal, -1);
}

PlanResult Planner::plan(const PlanningSpace& space, PlanWaypoint* waypoints, std::size_t waypoint_capacity) {
    PlanResult result = check_request(space, capacity_, ready_, waypoints, waypoint_capacity);
    if (result.status != PlanStatus::reached) return result;
    result = PlanResult{};
    const PlanRequest& request = space.request();
    ForwardSearch search(*this, space, result);
    const std::uint32_t start = search.start, goal = search.goal;

    for (std::uint32_t v = 0; v < search.lattice + 2; ++v) {
        arrival_[v] = kInfinity;
        key_[v] = kInfinity;
        predecessor_[v] = kNoVertex;
        profile_[v] = -1;
        settled_[v] = 0;
    }
    arrival_[start] = request.depart_utc_s;
    key_[start] = request.depart_utc_s + (search.astar ? search.weight * search.time_to_go(request.start) : 0.0);
    if (!heap_.reset(key_, search.lattice + 2) || !heap_.push_or_decrease(start)) {
        result.status = PlanStatus::internal_error;
        return result;
    }

    const auto started = std::chrono::steady_clock::now();
    // The best partial path (for an exhausted budget) ends nearest the goal.
    std::uint32_t best_partial = start;
    double best_partial_to_go_m = distance(request.start, request.goal);
    bool out_of_budget = false;
    while (!heap_.empty() && !search.heap_failed) {
        const std::uint32_t u = heap_.pop();
        search.first_expansion = settled_[u] == 0;
        const std::uint8_t pending = search.first_expansion ? 0xFF : settled_[u];
        search.deferred_kinds = 0;
        search.expansion_key = key_[u];
        search.next_deferred_key = kInfinity;
        settled_[u] = 1;
        if (search.first_expansion) {
            ++result.expansions;
        } else {
            ++result.deferred_expansions;
        }
        if (u == goal) break;
        const double to_go_m = distance(search.position(u), request.goal);
        if (to_go_m < best_partial_to_go_m) {
            best_partial_to_go_m = to_go_m;
            best_partial = u;
        }
        if ((request.max_expansions > 0 && result.expansions >= request.max_expansions) ||
            (request.max_compute_s > 0 && (result.expansions & 63u) == 0 &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > request.max_compute_s)) {
            out_of_budget = true;
            break;
        }
        if (u == start) {
            search.relax_around_start();
            continue;
        }
        search.relax_edges_of(u, pending);
        if (search.next_deferred_key < kInfinity) {
            settled_[u] = static_cast<std::uint8_t>(1 | search.deferred_kinds);
            key_[u] = search.next_deferred_key;
            if (!heap_.push_or_decrease(u)) search.heap_failed = true;
        }
    }

    if (search.heap_failed) {
        result.status = PlanStatus::internal_error;
        return result;
    }
    if (settled_[goal]) {
        result.status = PlanStatus::reached;
        return write_path(space, goal, waypoints, waypoint_capacity, result);
    }
    if (out_of_budget) {
        result.status = PlanStatus::budget_exhausted;
        return write_path(space, best_partial, waypoints, waypoint_capacity, result);
    }
    result.status = PlanStatus::impassable;
    return result;
}

}  // namespace glidepath
