#include "planner.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "memory_carving.hpp"

namespace glidepath {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
constexpr std::size_t kMaxStencil = 80;

struct Offset {
    int dx, dy;
};

int gcd(int a, int b) {
    while (b != 0) {
        const int t = a % b;
        a = b;
        b = t;
    }
    return a;
}

// Primitive offsets with max(|dx|, |dy|) <= radius; returns their count.
std::size_t make_stencil(int radius, Offset* offsets) {
    std::size_t count = 0;
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            if ((dx == 0 && dy == 0) || gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy) != 1) continue;
            if (count < kMaxStencil) offsets[count++] = Offset{dx, dy};
        }
    }
    return count;
}


bool point_in_polygon(PlanePoint p, const RestrictedArea& area) {
    bool inside = false;
    for (std::size_t i = 0, j = area.vertex_count - 1; i < area.vertex_count; j = i++) {
        const PlanePoint a = area.vertices[i], b = area.vertices[j];
        if ((a.y_m > p.y_m) != (b.y_m > p.y_m) &&
            p.x_m < (b.x_m - a.x_m) * (p.y_m - a.y_m) / (b.y_m - a.y_m) + a.x_m) {
            inside = !inside;
        }
    }
    return inside;
}

double distance(PlanePoint a, PlanePoint b) { return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m); }

}  // namespace

const char* plan_status_name(PlanStatus status) {
    switch (status) {
        case PlanStatus::reached: return "reached";
        case PlanStatus::impassable: return "impassable";
        case PlanStatus::budget_exhausted: return "budget_exhausted";
        case PlanStatus::capacity_exceeded: return "capacity_exceeded";
        case PlanStatus::invalid_request: return "invalid_request";
    }
    return "unknown";
}

const char* plan_problem_name(PlanProblem problem) {
    switch (problem) {
        case PlanProblem::none: return "none";
        case PlanProblem::start_outside_region: return "start_outside_region";
        case PlanProblem::goal_outside_region: return "goal_outside_region";
        case PlanProblem::start_not_navigable: return "start_not_navigable";
        case PlanProblem::goal_not_navigable: return "goal_not_navigable";
        case PlanProblem::departure_outside_forecast: return "departure_outside_forecast";
        case PlanProblem::bad_parameters: return "bad_parameters";
    }
    return "unknown";
}

std::size_t Planner::required_bytes(const PlannerCapacity& c) {
    const std::size_t vertices = static_cast<std::size_t>(c.max_vertices) + 2;
    return vertices * (2 * sizeof(double) + 3 * sizeof(std::uint32_t) + sizeof(std::int16_t) + 1) + c.max_mask_cells +
           c.max_waypoints * (sizeof(PlanWaypoint) + 2 * sizeof(double)) + 64;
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
    mask_ = carve<std::uint8_t>(cursor, end, capacity.max_mask_cells);
    if (!arrival_ || !key_ || !scratch_times_ || !scratch_ || !predecessor_ || !heap_storage || !positions ||
        !profile_ || !settled_ || !mask_) {
        return Status::invalid_parameters;
    }
    heap_.setup(heap_storage, positions, vertices);
    capacity_ = capacity;
    ready_ = true;
    return Status::ok;
}

bool Planner::build_mask(const CurrentField& field, const PlanRequest& request) {
    mask_spacing_ = 0.5 * request.lattice_spacing_m;
    mask_x0_ = request.region_min.x_m - 0.5 * request.lattice_spacing_m;
    mask_y0_ = request.region_min.y_m - 0.5 * request.lattice_spacing_m;
    const double nx = std::ceil((request.region_max.x_m + 0.5 * request.lattice_spacing_m - mask_x0_) / mask_spacing_);
    const double ny = std::ceil((request.region_max.y_m + 0.5 * request.lattice_spacing_m - mask_y0_) / mask_spacing_);
    if (nx * ny > static_cast<double>(capacity_.max_mask_cells)) return false;
    mask_nx_ = static_cast<std::uint32_t>(nx);
    mask_ny_ = static_cast<std::uint32_t>(ny);
    for (std::uint32_t j = 0; j < mask_ny_; ++j) {
        for (std::uint32_t i = 0; i < mask_nx_; ++i) {
            const PlanePoint centre{mask_x0_ + (i + 0.5) * mask_spacing_, mask_y0_ + (j + 0.5) * mask_spacing_};
            bool navigable = field.seabed_depth_m(centre.x_m, centre.y_m) >= request.min_dive_depth_m;
            for (std::size_t a = 0; navigable && a < request.area_count; ++a) {
                if (request.areas[a].vertex_count >= 3 && point_in_polygon(centre, request.areas[a])) navigable = false;
            }
            mask_[j * mask_nx_ + i] = navigable ? 1 : 0;
        }
    }
    // Cells an area's boundary passes through are restricted too, so that no
    // edge slips through a corner between two sample points.
    for (std::size_t a = 0; a < request.area_count; ++a) {
        const RestrictedArea& area = request.areas[a];
        for (std::size_t k = 0; k < area.vertex_count; ++k) {
            const PlanePoint p = area.vertices[k], q = area.vertices[(k + 1) % area.vertex_count];
            const int samples = static_cast<int>(std::ceil(distance(p, q) / (0.25 * mask_spacing_))) + 1;
            for (int s = 0; s <= samples; ++s) {
                const double f = static_cast<double>(s) / samples;
                const double x = (p.x_m + f * (q.x_m - p.x_m) - mask_x0_) / mask_spacing_;
                const double y = (p.y_m + f * (q.y_m - p.y_m) - mask_y0_) / mask_spacing_;
                if (x < 0 || y < 0 || x >= mask_nx_ || y >= mask_ny_) continue;
                mask_[static_cast<std::size_t>(y) * mask_nx_ + static_cast<std::size_t>(x)] = 0;
            }
        }
    }
    return true;
}

bool Planner::mask_navigable(PlanePoint p) const {
    const double x = (p.x_m - mask_x0_) / mask_spacing_, y = (p.y_m - mask_y0_) / mask_spacing_;
    if (!(x >= 0 && y >= 0 && x < mask_nx_ && y < mask_ny_)) return false;
    return mask_[static_cast<std::size_t>(y) * mask_nx_ + static_cast<std::size_t>(x)] != 0;
}

bool Planner::segment_navigable(PlanePoint a, PlanePoint b) const {
    const int samples = static_cast<int>(std::ceil(distance(a, b) / (0.5 * mask_spacing_))) + 1;
    for (int s = 0; s <= samples; ++s) {
        const double f = static_cast<double>(s) / samples;
        if (!mask_navigable(PlanePoint{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)})) return false;
    }
    return true;
}

LegTime Planner::leg(const CurrentField& field, const PlanRequest& request, PlanePoint from, PlanePoint to,
                     double t_start_utc_s) const {
    if (!segment_navigable(from, to)) {
        LegTime blocked;
        blocked.outcome = LegOutcome::not_navigable;
        blocked.blocking_status = SampleStatus::land;
        return blocked;
    }
    return leg_travel_time(field, from, to, *request.profiles, t_start_utc_s, request.travel);
}

bool Planner::simulate(const CurrentField& field, const PlanRequest& request, PlanWaypoint* waypoints,
                       std::size_t count) const {
    for (std::size_t k = 1; k < count; ++k) {
        const LegTime step = leg(field, request, waypoints[k - 1].position, waypoints[k].position,
                                 waypoints[k - 1].arrival_utc_s);
        if (!step.passable()) return false;
        waypoints[k].arrival_utc_s = waypoints[k - 1].arrival_utc_s + step.time_s;
        waypoints[k].profile_index = static_cast<std::int16_t>(step.profile_index);
    }
    return true;
}

PlanResult Planner::plan(const CurrentField& field, const PlanRequest& request, PlanWaypoint* waypoints,
                         std::size_t waypoint_capacity) {
    PlanResult result;
    const auto invalid = [&result](PlanProblem problem) {
        result.status = PlanStatus::invalid_request;
        result.problem = problem;
        return result;
    };
    if (!ready_ || request.profiles == nullptr || request.profiles->size() == 0 || !(request.lattice_spacing_m > 0) ||
        request.stencil_radius < 1 || request.stencil_radius > 5 || !(request.travel.speed_m_s > 0) ||
        !(request.region_max.x_m > request.region_min.x_m) || !(request.region_max.y_m > request.region_min.y_m) ||
        waypoints == nullptr || waypoint_capacity < 2) {
        return invalid(PlanProblem::bad_parameters);
    }
    const double spacing = request.lattice_spacing_m;
    const double lattice_nx = std::floor((request.region_max.x_m - request.region_min.x_m) / spacing) + 1;
    const double lattice_ny = std::floor((request.region_max.y_m - request.region_min.y_m) / spacing) + 1;
    if (lattice_nx * lattice_ny > static_cast<double>(capacity_.max_vertices)) {
        result.status = PlanStatus::capacity_exceeded;
        return result;
    }
    const auto nx = static_cast<std::uint32_t>(lattice_nx), ny = static_cast<std::uint32_t>(lattice_ny);
    const std::uint32_t lattice = nx * ny, start = lattice, goal = lattice + 1;
    const auto inside = [&request](PlanePoint p) {
        return p.x_m >= request.region_min.x_m && p.x_m <= request.region_max.x_m && p.y_m >= request.region_min.y_m &&
               p.y_m <= request.region_max.y_m;
    };
    if (!inside(request.start)) return invalid(PlanProblem::start_outside_region);
    if (!inside(request.goal)) return invalid(PlanProblem::goal_outside_region);
    if (request.depart_utc_s < field.first_time_utc_s() || request.depart_utc_s > field.last_time_utc_s()) {
        return invalid(PlanProblem::departure_outside_forecast);
    }
    if (!build_mask(field, request)) {
        result.status = PlanStatus::capacity_exceeded;
        return result;
    }
    if (!mask_navigable(request.start)) return invalid(PlanProblem::start_not_navigable);
    if (!mask_navigable(request.goal)) return invalid(PlanProblem::goal_not_navigable);

    Offset stencil[kMaxStencil];
    const std::size_t stencil_size = make_stencil(request.stencil_radius, stencil);
    const int reach = request.stencil_radius + 1;  // start/goal connect this many lattice steps around them
    const auto position = [&](std::uint32_t v) {
        if (v == start) return request.start;
        if (v == goal) return request.goal;
        const std::uint32_t column = v % nx, row = v / nx;
        return PlanePoint{request.region_min.x_m + column * spacing, request.region_min.y_m + row * spacing};
    };
    const double bound_speed = request.travel.speed_m_s + (request.max_current_m_s > 0 ? request.max_current_m_s : 0.0);
    const auto time_to_go = [&](PlanePoint p) { return distance(p, request.goal) / bound_speed; };
    const bool astar = request.algorithm == SearchAlgorithm::astar;
    const double goal_i = (request.goal.x_m - request.region_min.x_m) / spacing;
    const double goal_j = (request.goal.y_m - request.region_min.y_m) / spacing;

    for (std::uint32_t v = 0; v < lattice + 2; ++v) {
        arrival_[v] = kInfinity;
        key_[v] = kInfinity;
        predecessor_[v] = kNoVertex;
        profile_[v] = -1;
        settled_[v] = 0;
    }
    heap_.reset(key_, lattice + 2);
    arrival_[start] = request.depart_utc_s;
    key_[start] = request.depart_utc_s + (astar ? time_to_go(request.start) : 0.0);
    heap_.push_or_decrease(start);

    const auto started = std::chrono::steady_clock::now();
    std::uint32_t best_partial = start;
    double best_partial_to_go = time_to_go(request.start);
    bool out_of_budget = false;

    const auto relax = [&](std::uint32_t u, std::uint32_t v) {
        if (settled_[v]) return;
        const PlanePoint from = position(u), to = position(v);
        if (!segment_navigable(from, to)) return;
        ++result.edges_evaluated;
        // A leg arriving no earlier than v's tentative arrival is of no use:
        // its costing may stop there.
        const double limit_s = arrival_[v] < kInfinity ? arrival_[v] - arrival_[u] : kNoTimeLimit;
        const LegTime step = leg_travel_time(field, from, to, *request.profiles, arrival_[u], request.travel, limit_s);
        if (!step.passable()) return;
        const double arrival = arrival_[u] + step.time_s;
        if (arrival < arrival_[v]) {
            arrival_[v] = arrival;
            key_[v] = arrival + (astar ? time_to_go(to) : 0.0);
            predecessor_[v] = u;
            profile_[v] = static_cast<std::int16_t>(step.profile_index);
            heap_.push_or_decrease(v);
        }
    };

    while (!heap_.empty()) {
        const std::uint32_t u = heap_.pop();
        settled_[u] = 1;
        ++result.expansions;
        if (u == goal) break;
        const PlanePoint pu = position(u);
        const double to_go = time_to_go(pu);
        if (to_go < best_partial_to_go) {
            best_partial_to_go = to_go;
            best_partial = u;
        }
        if ((request.max_expansions > 0 && result.expansions >= request.max_expansions) ||
            (request.max_compute_s > 0 && (result.expansions & 63u) == 0 &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > request.max_compute_s)) {
            out_of_budget = true;
            break;
        }
        if (u == start) {
            const double si = (request.start.x_m - request.region_min.x_m) / spacing;
            const double sj = (request.start.y_m - request.region_min.y_m) / spacing;
            for (long j = static_cast<long>(std::ceil(sj - reach)); j <= static_cast<long>(std::floor(sj + reach)); ++j) {
                for (long i = static_cast<long>(std::ceil(si - reach)); i <= static_cast<long>(std::floor(si + reach)); ++i) {
                    if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
                    relax(u, static_cast<std::uint32_t>(j) * nx + static_cast<std::uint32_t>(i));
                }
            }
            if (std::fabs(si - goal_i) <= reach && std::fabs(sj - goal_j) <= reach) relax(u, goal);
            continue;
        }
        const long ui = u % nx, uj = u / nx;
        for (std::size_t k = 0; k < stencil_size; ++k) {
            const long i = ui + stencil[k].dx, j = uj + stencil[k].dy;
            if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
            relax(u, static_cast<std::uint32_t>(j) * nx + static_cast<std::uint32_t>(i));
        }
        if (std::fabs(ui - goal_i) <= reach && std::fabs(uj - goal_j) <= reach) relax(u, goal);
    }

    std::uint32_t last = kNoVertex;
    if (settled_[goal]) {
        result.status = PlanStatus::reached;
        last = goal;
    } else if (out_of_budget) {
        result.status = PlanStatus::budget_exhausted;
        last = best_partial;
    } else {
        result.status = PlanStatus::impassable;
        return result;
    }
    // Walk back from the last vertex, then reverse into order.
    std::size_t count = 0;
    for (std::uint32_t v = last; v != kNoVertex; v = predecessor_[v]) {
        if (count == waypoint_capacity) {
            result.status = PlanStatus::capacity_exceeded;
            return result;
        }
        waypoints[count].position = position(v);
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

std::size_t Planner::smooth(const CurrentField& field, const PlanRequest& request, PlanWaypoint* wp, std::size_t n) {
    if (n <= 2 || n > capacity_.max_waypoints) return n;
    // Table II, with 0-based indices. TT: arrival times of wp; the smoothed
    // list is built in scratch_ / tt_smooth and copied back each pass.
    double* tt = scratch_times_;
    double* tt_smooth = scratch_times_ + capacity_.max_waypoints;
    const auto travel = [&](std::size_t a, std::size_t b, double t) {
        const LegTime step = leg(field, request, wp[a].position, wp[b].position, t);
        return step.passable() ? step.time_s : kInfinity;
    };
    tt[0] = wp[0].arrival_utc_s;
    for (std::size_t i = 1; i < n; ++i) tt[i] = tt[i - 1] + travel(i - 1, i, tt[i - 1]);
    std::size_t smooth_count = 0;
    while (n != smooth_count && n > 2) {  // I
        std::size_t i_start = 0, u = 0;
        tt_smooth[u] = tt[0];
        scratch_[u++] = wp[0];
        double t1 = tt[1] - tt[0];
        bool merge = true;
        for (std::size_t i_path = 2; i_path < n; ++i_path) {  // II
            merge = true;
            const double t2 = travel(i_path - 1, i_path, tt[i_path - 1]);
            const double t_sum = travel(i_start, i_path, tt[i_start]);  // III
            if (t_sum == kInfinity || t1 + t2 < t_sum) {  // impassable, or IV: slower merged
                merge = false;
            } else {
                // V: the rest of the path from the merged arrival must not
                // reach the goal later than it does now.
                double t_end = tt[i_start] + t_sum;
                for (std::size_t i_end = i_path + 1; i_end < n && t_end < kInfinity; ++i_end) {
                    t_end += travel(i_end - 1, i_end, t_end);
                }
                if (t_end > tt[n - 1]) {
                    merge = false;
                } else {
                    tt[n - 1] = t_end;
                }
            }
            if (merge) {
                t1 = t_sum;
                tt[i_path] = tt[i_start] + t_sum;
            } else {
                tt[i_path - 1] = tt[i_start] + t1;
                tt[i_path] = tt[i_start] + t1 + t2;
                i_start = i_path - 1;
                t1 = t2;
                tt_smooth[u] = tt[i_start];  // VI
                scratch_[u++] = wp[i_start];
            }
        }
        if (!merge) tt[n - 1] = tt[n - 2] + travel(n - 2, n - 1, tt[n - 2]);
        tt_smooth[u] = tt[n - 1];
        scratch_[u++] = wp[n - 1];
        smooth_count = n;
        n = u;
        for (std::size_t k = 0; k < n; ++k) {
            wp[k] = scratch_[k];
            tt[k] = tt_smooth[k];
        }
    }
    simulate(field, request, wp, n);
    return n;
}

std::size_t Planner::reduce(const CurrentField& field, const PlanRequest& request, PlanWaypoint* wp, std::size_t n,
                            std::size_t max_waypoints, double extra_time_s) {
    if (n > capacity_.max_waypoints || n < 3) return n;
    const double original_arrival = wp[n - 1].arrival_utc_s;
    while (n > max_waypoints && n > 2) {
        // Try removing each interior waypoint; keep the removal that costs least.
        double best_arrival = kInfinity;
        std::size_t best = 0;
        for (std::size_t k = 1; k + 1 < n; ++k) {
            std::size_t m = 0;
            for (std::size_t i = 0; i < n; ++i) {
                if (i != k) scratch_[m++] = wp[i];
            }
            if (simulate(field, request, scratch_, m) && scratch_[m - 1].arrival_utc_s < best_arrival) {
                best_arrival = scratch_[m - 1].arrival_utc_s;
                best = k;
            }
        }
        if (best == 0 || best_arrival - original_arrival > extra_time_s) break;
        for (std::size_t i = best; i + 1 < n; ++i) wp[i] = wp[i + 1];
        --n;
        simulate(field, request, wp, n);
    }
    return n;
}

}  // namespace glidepath
