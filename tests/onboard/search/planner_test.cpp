#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "onboard/analytic_plane_fields.hpp"
#include "search/planner.hpp"
#include "onboard/synthetic_tile.hpp"
#include "ocean/tile_current_model.hpp"
#include "flight/glider_flight.hpp"
#include "onboard/zermelo.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kSpeed = 0.3;

// A planner and its planning space with their memory, for tests. plan()
// builds the space for the request, then searches it; smooth() and reduce()
// work in the space the last plan() built, as the planner's callers do.
struct TestPlanner {
    explicit TestPlanner(PlannerCapacity capacity = PlannerCapacity{}, std::uint32_t mask_cells = 4 * 40000)
        : memory(Planner::required_bytes(capacity)), space_memory(PlanningSpace::required_bytes(mask_cells)) {
        REQUIRE(planner.setup(memory.data(), memory.size(), capacity) == Status::ok);
        REQUIRE(space.setup(space_memory.data(), space_memory.size(), mask_cells) == Status::ok);
    }
    PlanResult plan(const CurrentField& field, const PlanRequest& request, PlanWaypoint* path, std::size_t capacity) {
        (void)space.build(field, request);  // a failed build is reported by plan()
        return planner.plan(space, path, capacity);
    }
    std::size_t smooth(PlanWaypoint* path, std::size_t count) { return planner.smooth(space, path, count); }
    std::size_t smooth_and_refine(PlanWaypoint* path, std::size_t count) {
        const std::size_t smoothed = planner.smooth(space, path, count);
        planner.refine(space, path, smoothed);
        return smoothed;
    }
    std::size_t reduce(PlanWaypoint* path, std::size_t count, std::size_t max_waypoints, double extra_time_s) {
        return planner.reduce(space, path, count, max_waypoints, extra_time_s);
    }
    std::vector<std::uint8_t> memory, space_memory;
    Planner planner;
    PlanningSpace space;
};

DiveProfileSet single_profile() {
    DiveProfileSet profiles;
    profiles.set_single(DiveProfile{0, 100});
    return profiles;
}

PlanRequest request_for(const DiveProfileSet& profiles, PlanePoint start, PlanePoint goal, double half_width,
                        double half_height, double spacing, int radius) {
    PlanRequest r;
    r.start = start;
    r.goal = goal;
    r.region_min = PlanePoint{-half_width, -half_height};
    r.region_max = PlanePoint{half_width, half_height};
    r.lattice_spacing_m = spacing;
    r.stencil_radius = static_cast<std::uint8_t>(radius);
    r.min_dive_depth_m = 10.0;
    r.profiles = &profiles;
    r.travel.speed_m_s = kSpeed;
    return r;
}

// True if the segment a-b enters the polygon (sampled finely).
bool segment_enters(PlanePoint a, PlanePoint b, const std::vector<PlanePoint>& polygon) {
    for (int s = 0; s <= 400; ++s) {
        const double f = s / 400.0;
        const PlanePoint p{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
        bool inside = false;
        for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
            if ((polygon[i].y_m > p.y_m) != (polygon[j].y_m > p.y_m) &&
                p.x_m < (polygon[j].x_m - polygon[i].x_m) * (p.y_m - polygon[i].y_m) / (polygon[j].y_m - polygon[i].y_m) +
                            polygon[i].x_m) {
                inside = !inside;
            }
        }
        if (inside) return true;
    }
    return false;
}

// The naive oracle: Dijkstra by linear scan for the minimum, O(V^2), on the
// same graph (stencil, start/goal connections) with the planner's leg cost.
double naive_arrival(const PlanningSpace& space, const PlanRequest& r) {
    const double s = r.lattice_spacing_m;
    const int nx = static_cast<int>(std::floor((r.region_max.x_m - r.region_min.x_m) / s)) + 1;
    const int ny = static_cast<int>(std::floor((r.region_max.y_m - r.region_min.y_m) / s)) + 1;
    const int lattice = nx * ny, start = lattice, goal = lattice + 1, reach = r.stencil_radius + 1;
    const auto position = [&](int v) {
        if (v == start) return r.start;
        if (v == goal) return r.goal;
        return PlanePoint{r.region_min.x_m + (v % nx) * s, r.region_min.y_m + (v / nx) * s};
    };
    const auto lattice_coords = [&](PlanePoint p, double& i, double& j) {
        i = (p.x_m - r.region_min.x_m) / s;
        j = (p.y_m - r.region_min.y_m) / s;
    };
    std::vector<double> arrival(lattice + 2, INFINITY);
    std::vector<bool> done(lattice + 2, false);
    arrival[start] = r.depart_utc_s;
    double gi, gj;
    lattice_coords(r.goal, gi, gj);
    for (;;) {
        int u = -1;
        for (int v = 0; v < lattice + 2; ++v) {
            if (!done[v] && arrival[v] < INFINITY && (u < 0 || arrival[v] < arrival[u])) u = v;
        }
        if (u < 0 || u == goal) break;
        done[u] = true;
        std::vector<int> next;
        double ui, uj;
        lattice_coords(position(u), ui, uj);
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                const int dx = static_cast<int>(std::lround(i - ui)), dy = static_cast<int>(std::lround(j - uj));
                if (u == start) {
                    if (std::fabs(i - ui) <= reach && std::fabs(j - uj) <= reach) next.push_back(j * nx + i);
                    continue;
                }
                const int ring = std::max(std::abs(dx), std::abs(dy));
                if (ring == 0 || ring > kMaxFanRadius) continue;
                int a = std::abs(dx), b = std::abs(dy);
                while (b) { const int t = a % b; a = b; b = t; }
                if (a != 1) continue;
                if (ring <= r.stencil_radius) {
                    next.push_back(j * nx + i);
                    continue;
                }
                // The strong-current fan, as lattice_stencil.hpp defines it.
                if (ring > r.fan_radius) continue;
                const PlanePoint p = position(u);
                CurrentSample samples[3];
                for (int d = 0; d < 3; ++d) {
                    const double depth = d == 0 ? (*r.profiles)[0].climb_to_m : d == 2 ? (*r.profiles)[0].dive_to_m
                                         : 0.5 * ((*r.profiles)[0].climb_to_m + (*r.profiles)[0].dive_to_m);
                    samples[d] = space.field().sample(p.x_m, p.y_m, depth, arrival[u]);
                }
                LatticeOffset offset;
                offset.ring = static_cast<std::uint8_t>(ring);
                offset.ux = static_cast<float>(dx / std::hypot(dx, dy));
                offset.uy = static_cast<float>(dy / std::hypot(dx, dy));
                if (FanSelector(r.travel.speed_m_s, samples, 3, r.stencil_radius).uses(offset)) next.push_back(j * nx + i);
            }
        }
        if (std::fabs(ui - gi) <= reach && std::fabs(uj - gj) <= reach) next.push_back(goal);
        for (int v : next) {
            if (done[v]) continue;
            const LegTime leg = space.leg(position(u), position(v), arrival[u]);
            if (leg.passable() && arrival[u] + leg.time_s < arrival[v]) arrival[v] = arrival[u] + leg.time_s;
        }
    }
    return arrival[goal];
}

}  // namespace

TEST_CASE("the heap search and a naive O(V^2) search return the same arrival on random graphs and flows") {
    std::mt19937 random(99);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int trial = 0; trial < 12; ++trial) {
        const double amplitude = 0.1 + 0.3 * unit(random), epsilon = 0.3 * unit(random);
        const PlaneFunctionField field(double_gyre_flow(amplitude, -12000, -6000, 12000, epsilon, 3600 * (6 + 12 * unit(random))));
        const DiveProfileSet profiles = single_profile();
        PlanRequest r = request_for(profiles, PlanePoint{-10000 + 3000 * unit(random), -4000 + 8000 * unit(random)},
                                    PlanePoint{8000 + 3000 * unit(random), -4000 + 8000 * unit(random)}, 12000, 6000,
                                    1500 + 1000 * unit(random), 1 + trial % 3);
        r.algorithm = SearchAlgorithm::dijkstra;
        TestPlanner t;
        std::vector<PlanWaypoint> path(4096);
        const PlanResult result = t.plan(field, r, path.data(), path.size());
        const double expected = naive_arrival(t.space, r);
        CAPTURE(trial);
        if (std::isinf(expected)) {
            CHECK(result.status == PlanStatus::impassable);
            continue;
        }
        REQUIRE(result.status == PlanStatus::reached);
        CHECK(result.arrival_utc_s == doctest::Approx(expected).epsilon(1e-12));
    }
}

namespace {

// A steady, meandering eastward jet of 1.2 m/s (4 V) in a 140 x 180 km
// tile, its northward currents weak.
SyntheticTile meandering_jet_tile() {
    return make_synthetic_tile(70, 90, 2000.0, {0}, 0, 3600, 1, [](double x, double y, double, double) {
        const double core = 6000.0 * std::sin(x / 20000.0), ch = std::cosh((y - core) / 12000.0);
        PlaneCurrent c;
        c.u_m_s = 1.2 / (ch * ch);
        c.v_m_s = 0.1 * std::cos(x / 20000.0) / (ch * ch);
        return c;
    });
}

// The meandering jet, a planner with the lattice bound (room for every
// block's speed table) and one without, and a path buffer.
struct JetPlanners {
    static PlannerCapacity with_bound() {
        PlannerCapacity capacity;
        capacity.max_bound_blocks = 2000;
        capacity.max_bound_speeds = 2000 * 400;
        return capacity;
    }
    TestPlanner bounded{with_bound()}, plain;
    SyntheticTile tile = meandering_jet_tile();
    TileCurrentModel model{tile.tile, InterpolationMethods{}};
    DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path = std::vector<PlanWaypoint>(4096);
};

}  // namespace

TEST_CASE("in a tile with a jet faster than the glider, A*'s directional bounds keep Dijkstra's arrival") {
    // A meandering eastward jet of 1.2 m/s (4 V) in a tile, its northward
    // currents weak: progress north is bounded by V + max(v), far below
    // V + max |c|, so A* may skip much of the region and must still find
    // Dijkstra's arrival exactly.
    const SyntheticTile s = meandering_jet_tile();
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    CHECK(model.directional_bound_m_s(0, 1) < 0.2);
    CHECK(model.directional_bound_m_s(1, 0) == doctest::Approx(model.speed_bound_m_s()).epsilon(0.01));
    CHECK(model.directional_bound_m_s(0, -1) < 0.2);
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-60000, -70000}, PlanePoint{40000, 70000}, 68000, 88000, 2000, 3);
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    r.algorithm = SearchAlgorithm::dijkstra;
    const PlanResult dijkstra = t.plan(model, r, path.data(), path.size());
    r.algorithm = SearchAlgorithm::astar;
    const PlanResult astar = t.plan(model, r, path.data(), path.size());
    REQUIRE(dijkstra.status == PlanStatus::reached);
    REQUIRE(astar.status == PlanStatus::reached);
    MESSAGE("Dijkstra " << dijkstra.expansions << " expansions, A* " << astar.expansions);
    CHECK(astar.arrival_utc_s == doctest::Approx(dijkstra.arrival_utc_s).epsilon(1e-9));
    CHECK(astar.expansions < dijkstra.expansions);
}

TEST_CASE("in jets faster than the glider, the lattice bound keeps Dijkstra's arrival and expands fewer vertices") {
    // The meandering 1.2 m/s jet, steady and pulsing (its core speed and
    // meander changing over 12 h), on both interpolations; starts and goals
    // across it, along it and against it.
    PlannerCapacity with_bound;
    with_bound.max_bound_blocks = 2000;
    TestPlanner bounded(with_bound), plain;
    const DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path(4096);
    std::uint64_t plain_expansions = 0, bounded_expansions = 0;
    int reached = 0;
    for (const std::size_t steps : {std::size_t{1}, std::size_t{4}}) {
        const SyntheticTile s = make_synthetic_tile(
            70, 90, 2000.0, {0}, 0, 4 * 3600, steps, [](double x, double y, double, double t) {
                const double pulse = 1.0 + 0.3 * std::sin(t / 20000.0);
                const double core = 6000.0 * pulse * std::sin(x / 20000.0), ch = std::cosh((y - core) / 12000.0);
                PlaneCurrent c;
                c.u_m_s = 1.2 * pulse / (ch * ch);
                c.v_m_s = 0.1 * std::cos(x / 20000.0) / (ch * ch);
                return c;
            });
        for (const HorizontalInterpolation horizontal : {HorizontalInterpolation::bilinear, HorizontalInterpolation::nearest}) {
            InterpolationMethods methods;
            methods.horizontal = horizontal;
            const TileCurrentModel model(s.tile, methods);
            const PlanePoint ends[][2] = {{{-60000, -70000}, {40000, 70000}},
                                          {{20000, 60000}, {-30000, -65000}},
                                          {{-55000, 0}, {55000, 5000}},
                                          {{50000, -10000}, {-50000, 10000}}};
            for (const auto& end : ends) {
                PlanRequest r = request_for(profiles, end[0], end[1], 68000, 88000, 2000, 2);
                CAPTURE(steps);
                CAPTURE(end[0].x_m);
                r.algorithm = SearchAlgorithm::dijkstra;
                const PlanResult dijkstra = plain.plan(model, r, path.data(), path.size());
                r.algorithm = SearchAlgorithm::astar;
                const PlanResult astar = plain.plan(model, r, path.data(), path.size());
                const PlanResult bound = bounded.plan(model, r, path.data(), path.size());
                CHECK(bound.status == dijkstra.status);
                CHECK(bound.bound_expansions > 0);
                if (dijkstra.status != PlanStatus::reached) continue;
                ++reached;
                CHECK(bound.arrival_utc_s == doctest::Approx(dijkstra.arrival_utc_s).epsilon(1e-9));
                CHECK(bound.expansions <= astar.expansions);
                CHECK(bound.edges_evaluated < astar.edges_evaluated);
                plain_expansions += astar.expansions;
                bounded_expansions += bound.expansions;
            }
        }
    }
    MESSAGE("A* expansions: " << plain_expansions << " with the field's bounds, " << bounded_expansions
                              << " with the lattice bound, over " << reached << " plans");
    CHECK(reached >= 12);
    CHECK(bounded_expansions < 0.9 * plain_expansions);
}

TEST_CASE("deferred costing and a backward pass stopped at the start keep Dijkstra's arrival and cost fewer edges") {
    // The meandering jet; a goal across it, and goals near their starts in
    // the slow water beside it (the region much larger than they need).
    JetPlanners jet;
    const PlanePoint ends[][2] = {{{-20000, -70000}, {-5000, -76000}},  // south of the jet, 16 km apart
                                  {{45000, 75000}, {30000, 68000}},     // north of it
                                  {{-60000, -70000}, {40000, 70000}}};  // across it, corner to corner
    std::uint64_t deferred = 0;
    for (const auto& end : ends) {
        CAPTURE(end[0].x_m);
        PlanRequest r = request_for(jet.profiles, end[0], end[1], 68000, 88000, 2000, 2);
        r.algorithm = SearchAlgorithm::dijkstra;
        const PlanResult dijkstra = jet.plain.plan(jet.model, r, jet.path.data(), jet.path.size());
        r.algorithm = SearchAlgorithm::astar;
        const PlanResult astar = jet.plain.plan(jet.model, r, jet.path.data(), jet.path.size());
        const PlanResult bound = jet.bounded.plan(jet.model, r, jet.path.data(), jet.path.size());
        REQUIRE(dijkstra.status == PlanStatus::reached);
        REQUIRE(bound.status == PlanStatus::reached);
        CHECK(bound.arrival_utc_s == doctest::Approx(dijkstra.arrival_utc_s).epsilon(1e-9));
        CHECK(bound.edges_evaluated < astar.edges_evaluated);
        const auto vertices = static_cast<std::uint64_t>(jet.bounded.space.lattice_nx()) * jet.bounded.space.lattice_ny();
        MESSAGE("bound pass settled " << bound.bound_expansions << " of " << vertices << " vertices; "
                                      << bound.deferred_expansions << " returns for deferred edges; "
                                      << bound.edges_evaluated << " edges costed against " << astar.edges_evaluated);
        // Beside the jet, the pass stops long before it has swept the region.
        if (end[0].x_m > -60000) CHECK(bound.bound_expansions < vertices / 4);
        deferred += bound.deferred_expansions;
    }
    CHECK(deferred > 0);  // some edges were deferred to a later return
}

TEST_CASE("a weighted A* arrives within its weight of the best arrival, expanding fewer vertices") {
    // The meandering jet, with and without the lattice bound; time to go
    // is what the weight bounds.
    JetPlanners jet;
    const PlanePoint ends[][2] = {{{-60000, -70000}, {40000, 70000}},
                                  {{20000, 60000}, {-30000, -65000}},
                                  {{-55000, 0}, {55000, 5000}}};
    for (TestPlanner* planner : {&jet.bounded, &jet.plain}) {
        for (const double weight : {1.1, 1.5}) {
            std::uint64_t exact_expansions = 0, weighted_expansions = 0;
            for (const auto& end : ends) {
                CAPTURE(weight);
                CAPTURE(end[0].x_m);
                PlanRequest r = request_for(jet.profiles, end[0], end[1], 68000, 88000, 2000, 2);
                const PlanResult exact = planner->plan(jet.model, r, jet.path.data(), jet.path.size());
                r.search_weight = weight;
                const PlanResult weighted = planner->plan(jet.model, r, jet.path.data(), jet.path.size());
                REQUIRE(exact.status == PlanStatus::reached);
                REQUIRE(weighted.status == PlanStatus::reached);
                const double best_s = exact.arrival_utc_s - r.depart_utc_s, found_s = weighted.arrival_utc_s - r.depart_utc_s;
                CHECK(found_s >= best_s * (1.0 - 1e-12));
                CHECK(found_s <= weight * best_s);
                exact_expansions += exact.expansions;
                weighted_expansions += weighted.expansions;
            }
            const std::string bounds = planner == &jet.bounded ? "lattice bound" : "field bounds";
            MESSAGE(bounds << ", weight " << weight << ": " << weighted_expansions << " expansions against " << exact_expansions);
            CHECK(weighted_expansions < exact_expansions);
        }
    }
}

TEST_CASE("the blocks' tables of held-track speed bounds keep the arrival and the search of computing them") {
    // The meandering jet; a capacity with room for every block's table,
    // one with room for some, and one with none.
    const SyntheticTile s = meandering_jet_tile();
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    PlannerCapacity none, some, all;
    none.max_bound_blocks = some.max_bound_blocks = all.max_bound_blocks = 2000;
    some.max_bound_speeds = 3000;
    all.max_bound_speeds = 2000 * 400;
    TestPlanner computed(none), partly(some), tabled(all);
    const DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path(4096);
    PlanRequest r = request_for(profiles, PlanePoint{-60000, -70000}, PlanePoint{40000, 70000}, 68000, 88000, 2000, 2);
    const PlanResult a = computed.plan(model, r, path.data(), path.size());
    const PlanResult b = partly.plan(model, r, path.data(), path.size());
    const PlanResult c = tabled.plan(model, r, path.data(), path.size());
    REQUIRE(a.status == PlanStatus::reached);
    REQUIRE(b.status == PlanStatus::reached);
    REQUIRE(c.status == PlanStatus::reached);
    CHECK(b.arrival_utc_s == doctest::Approx(a.arrival_utc_s).epsilon(1e-12));
    CHECK(c.arrival_utc_s == doctest::Approx(a.arrival_utc_s).epsilon(1e-12));
    // (Float tables round the speeds up: a bound is at most a hair lower.)
    CHECK(std::llabs(static_cast<long long>(c.expansions) - static_cast<long long>(a.expansions)) <= 2);
    CHECK(c.bound_expansions == a.bound_expansions);
}

TEST_CASE("a lattice refined only where the current is strong plans near the fine lattice's arrival, with fewer expansions") {
    // A 1.2 m/s jet 12 km wide across a gentle sea: the coarse lattice's
    // long legs cross it poorly, the fine lattice everywhere costs most.
    const SyntheticTile s = make_synthetic_tile(70, 90, 2000.0, {0}, 0, 3600, 1, [](double x, double y, double, double) {
        const double core = 6000.0 * std::sin(x / 20000.0), ch = std::cosh((y - core) / 6000.0);
        PlaneCurrent c;
        c.u_m_s = 1.2 / (ch * ch) + 0.05;
        c.v_m_s = 0.03;
        return c;
    });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    PlannerCapacity capacity;
    capacity.max_bound_blocks = 2000;
    capacity.max_bound_speeds = 2000 * 60;
    TestPlanner planner(capacity);
    const DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path(8192);
    const PlanePoint ends[][2] = {{{-50000, -70000}, {30000, 70000}},
                                  {{20000, 65000}, {-30000, -65000}},
                                  {{-55000, -40000}, {55000, 45000}}};
    std::uint64_t fine_expansions = 0, refined_expansions = 0;
    for (const auto& end : ends) {
        CAPTURE(end[0].x_m);
        PlanRequest fine = request_for(profiles, end[0], end[1], 68000, 88000, 1000, 2);
        PlanRequest refined = fine, coarse = fine;
        refined.coarse_factor = 4;
        coarse.lattice_spacing_m = 4000;
        // Each lattice path as the host flies it: smoothed and refined.
        bool on_used_vertices = true;
        const auto planned = [&](const PlanRequest& r, PlanResult& result) {
            result = planner.plan(model, r, path.data(), path.size());
            if (result.status != PlanStatus::reached) return 0.0;
            // Every vertex of a refined lattice's path is one it uses: on the
            // coarse lattice (every 4th vertex along each axis), or in a
            // block of 4 x 4 steps whose current may exceed the glider's.
            for (std::size_t k = 1; r.coarse_factor > 1 && k + 1 < result.waypoint_count; ++k) {
                const double i = (path[k].position.x_m + 68000) / 1000, j = (path[k].position.y_m + 88000) / 1000;
                if (std::fmod(i, 4.0) == 0.0 && std::fmod(j, 4.0) == 0.0) continue;
                const double x0 = std::floor(i / 4) * 4000 - 68000, y0 = std::floor(j / 4) * 4000 - 88000;
                double fastest = 0.0;
                for (int a = 0; a <= 8; ++a) {
                    for (int b = 0; b <= 8; ++b) {
                        const CurrentSample at = model.sample(x0 + 500.0 * a, y0 + 500.0 * b, 0.0, 0.0);
                        fastest = std::fmax(fastest, std::hypot(at.u_m_s, at.v_m_s));
                    }
                }
                if (fastest < kSpeed * 0.98) on_used_vertices = false;
            }
            const std::size_t n = planner.smooth_and_refine(path.data(), result.waypoint_count);
            return path[n - 1].arrival_utc_s;
        };
        PlanResult f, m, c;
        const double fine_s = planned(fine, f);
        const double coarse_s = planned(coarse, c);
        const double refined_s = planned(refined, m);
        CHECK(on_used_vertices);
        REQUIRE(f.status == PlanStatus::reached);
        REQUIRE(m.status == PlanStatus::reached);
        MESSAGE("smoothed arrival, h: fine " << fine_s / 3600 << ", refined " << refined_s / 3600 << ", coarse "
                                             << (c.status == PlanStatus::reached ? coarse_s / 3600 : -1.0));
        // Within 1% of the fine lattice, and no later than the coarse one
        // (0.3% and 1.6-3.5% here).
        CHECK(refined_s <= fine_s * 1.01);
        CHECK(refined_s >= fine_s * 0.99);
        if (c.status == PlanStatus::reached) CHECK(refined_s <= coarse_s * 1.001);
        fine_expansions += f.expansions;
        refined_expansions += m.expansions;
    }
    MESSAGE("expansions: " << fine_expansions << " fine, " << refined_expansions << " refined");
    CHECK(refined_expansions < fine_expansions);
}

TEST_CASE("where the current is strong everywhere, the refined lattice is the uniform one") {
    const SyntheticTile s = make_synthetic_tile(40, 40, 2000.0, {0}, 0, 3600, 1, [](double x, double, double, double) {
        PlaneCurrent c;
        c.u_m_s = 0.7 + 0.2 * std::sin(x / 9000.0);
        c.v_m_s = 0.1;
        return c;
    });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    PlannerCapacity capacity;
    capacity.max_bound_blocks = 2000;
    TestPlanner planner(capacity);
    const DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path(4096);
    PlanRequest uniform = request_for(profiles, PlanePoint{-30000, -5000}, PlanePoint{30000, 8000}, 38000, 38000, 1000, 2);
    PlanRequest refined = uniform;
    refined.coarse_factor = 4;
    const PlanResult a = planner.plan(model, uniform, path.data(), path.size());
    const PlanResult b = planner.plan(model, refined, path.data(), path.size());
    REQUIRE(a.status == PlanStatus::reached);
    REQUIRE(b.status == PlanStatus::reached);
    CHECK(b.arrival_utc_s == a.arrival_utc_s);
    CHECK(b.expansions == a.expansions);
    CHECK(b.bound_expansions == a.bound_expansions);
}

TEST_CASE("the lattice bound finds a walled-off goal unreachable before searching") {
    // The wall of current stronger than the glider, with no gap, in a tile.
    const SyntheticTile s = make_synthetic_tile(40, 20, 2000.0, {0}, 0, 3600, 1, [](double x, double, double, double) {
        PlaneCurrent c;
        c.u_m_s = std::fabs(x) < 12000 ? -1.0 : 0.0;
        return c;
    });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    PlannerCapacity with_bound;
    with_bound.max_bound_blocks = 500;
    TestPlanner bounded(with_bound), plain;
    const DiveProfileSet profiles = single_profile();
    std::vector<PlanWaypoint> path(4096);
    PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 38000, 18000, 2000, 2);
    // (The fan's edges are up to 12 lattice steps long: each is bounded by
    // every block it crosses, not only by the best of them.)
    const PlanResult searched = plain.plan(model, r, path.data(), path.size());
    const PlanResult bound = bounded.plan(model, r, path.data(), path.size());
    CHECK(searched.status == PlanStatus::impassable);
    CHECK(bound.status == PlanStatus::impassable);
    MESSAGE("expansions: " << searched.expansions << " searching, " << bound.expansions << " with the lattice bound");
    CHECK(bound.expansions <= 1);  // the start alone: none of its neighbours reaches the goal
    CHECK(searched.expansions > 100);
}

TEST_CASE("A* gives the same arrival as Dijkstra with fewer expansions") {
    const PlaneFunctionField field(jet_flow(0.25, 8000, 6000), nullptr, 0.25);
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-40000, -5000}, PlanePoint{40000, 0}, 50000, 30000, 2000, 2);
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    r.algorithm = SearchAlgorithm::dijkstra;
    const PlanResult dijkstra = t.plan(field, r, path.data(), path.size());
    r.algorithm = SearchAlgorithm::astar;
    const PlanResult astar = t.plan(field, r, path.data(), path.size());
    REQUIRE(dijkstra.status == PlanStatus::reached);
    REQUIRE(astar.status == PlanStatus::reached);
    CHECK(astar.arrival_utc_s == doctest::Approx(dijkstra.arrival_utc_s).epsilon(1e-12));
    MESSAGE("expansions: Dijkstra " << dijkstra.expansions << ", A* " << astar.expansions);
    CHECK(astar.expansions < dijkstra.expansions);
}

// Heavy (seconds natively): runs in the native and sanitizer builds, not under qemu.
TEST_CASE("smoothed paths come within 2% of Zermelo's continuous optimum, never below it" *
          doctest::test_suite("heavy")) {
    struct Case {
        const char* name;
        PlaneFunctionField::Function flow;
        PlanePoint start, goal;
        double max_current;
    };
    const Case cases[] = {
        {"uniform", uniform_flow(0.1, -0.08), {-40000, -10000}, {40000, 10000}, 0.13},
        {"shear", shear_flow(0.2 / 30000.0), {-40000, 0}, {40000, 0}, 0.2},
        {"jet", jet_flow(0.25, 12000, 8000), {-40000, 0}, {40000, 0}, 0.25},
        {"double gyre", double_gyre_flow(0.2, -50000, -30000, 50000, 0.2, 24 * 3600.0), {-40000, -10000}, {40000, 5000}, 0.3},
    };
    for (const Case& c : cases) {
        const PlaneFunctionField field(c.flow, nullptr, c.max_current);
        const ZermeloResult optimum = zermelo_optimum(field, kSpeed, c.start.x_m, c.start.y_m, 0.0, c.goal.x_m, c.goal.y_m,
                                                      5 * 86400.0);
        const std::string name = c.name;
        CAPTURE(name);
        REQUIRE(optimum.reached);
        const DiveProfileSet profiles = single_profile();
        PlanRequest r = request_for(profiles, c.start, c.goal, 50000, 30000, 2000, 3);
        r.travel.step_m = 100.0;  // fine integration: compare the paths, not the quadrature
        TestPlanner t;
        std::vector<PlanWaypoint> path(4096);
        const PlanResult result = t.plan(field, r, path.data(), path.size());
        REQUIRE(result.status == PlanStatus::reached);
        const std::size_t smoothed = t.smooth(path.data(), result.waypoint_count);
        const double unsmoothed_s = result.arrival_utc_s, smoothed_s = path[smoothed - 1].arrival_utc_s;
        t.planner.refine(t.space, path.data(), smoothed);
        const double refined_s = path[smoothed - 1].arrival_utc_s;
        // The refined path as the glider flies it by its own rule (the
        // vehicle model: dead reckoning, last dive's estimate, surfacings).
        std::vector<PlanePoint> points;
        for (std::size_t k = 1; k < smoothed; ++k) points.push_back(path[k].position);
        const FlightList list{points.data(), points.size(), 0.0, 100.0};
        const FlightPrediction flown = predict_flight(field, VehicleModel{}, c.start, 0.0, c.goal, &list, 1, 10 * 86400.0);
        REQUIRE(flown.arrived());
        MESSAGE(name << ": Zermelo " << optimum.time_s << " s, lattice path " << unsmoothed_s << " s ("
                       << result.waypoint_count << " waypoints), smoothed " << smoothed_s << " s (" << smoothed
                       << " waypoints), ratio " << smoothed_s / optimum.time_s << ", refined " << refined_s / optimum.time_s
                       << "; flown by the glider's rule " << flown.arrival_utc_s << " s, "
                       << flown.arrival_utc_s / optimum.time_s << " of the optimum");
        CHECK(smoothed_s <= 1.02 * optimum.time_s);
        CHECK(refined_s <= 1.005 * optimum.time_s);
        CHECK(refined_s >= 0.998 * optimum.time_s);  // integration error of both sides
        CHECK(refined_s <= smoothed_s);
        CHECK(smoothed_s <= unsmoothed_s + 1e-6);
    }
}

TEST_CASE("smoothing removes most waypoints, never slows the path and never crosses land") {
    // An island in a jet: the path must go around it.
    const auto island = [](double x, double y) { return std::hypot(x - 0.0, y - 2000.0) > 9000.0; };
    const PlaneFunctionField field(jet_flow(0.2, 0, 10000), island, 0.2);
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-40000, 0}, PlanePoint{40000, 0}, 50000, 30000, 1000, 2);
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    const PlanResult result = t.plan(field, r, path.data(), path.size());
    REQUIRE(result.status == PlanStatus::reached);
    const std::size_t smoothed = t.smooth(path.data(), result.waypoint_count);
    MESSAGE("waypoints " << result.waypoint_count << " -> " << smoothed << ", time " << result.arrival_utc_s << " -> "
                         << path[smoothed - 1].arrival_utc_s);
    CHECK(smoothed * 2 < result.waypoint_count);
    CHECK(path[smoothed - 1].arrival_utc_s <= result.arrival_utc_s + 1e-6);
    for (std::size_t k = 1; k < smoothed; ++k) {
        for (int s = 0; s <= 200; ++s) {
            const double f = s / 200.0;
            const double x = path[k - 1].position.x_m + f * (path[k].position.x_m - path[k - 1].position.x_m);
            const double y = path[k - 1].position.y_m + f * (path[k].position.y_m - path[k - 1].position.y_m);
            REQUIRE(island(x, y));
        }
    }
    SUBCASE("refinement moves waypoints off the lattice without slowing the path or touching the island") {
        const double before = path[smoothed - 1].arrival_utc_s;
        t.planner.refine(t.space, path.data(), smoothed);
        CHECK(path[smoothed - 1].arrival_utc_s <= before);
        for (std::size_t k = 1; k < smoothed; ++k) {
            for (int s = 0; s <= 200; ++s) {
                const double f = s / 200.0;
                REQUIRE(island(path[k - 1].position.x_m + f * (path[k].position.x_m - path[k - 1].position.x_m),
                               path[k - 1].position.y_m + f * (path[k].position.y_m - path[k - 1].position.y_m)));
            }
        }
    }
    SUBCASE("the second pass trades a stated extra time for at most 3 waypoints") {
        REQUIRE(smoothed > 3);  // something to remove
        const double before = path[smoothed - 1].arrival_utc_s;
        const std::size_t reduced = t.reduce(path.data(), smoothed, 3, 3600.0);
        CHECK(reduced < smoothed);  // it did remove waypoints
        CHECK(reduced >= 2);
        CHECK(path[reduced - 1].arrival_utc_s <= before + 3600.0);
        // It stopped at 3 waypoints, or because the next removal would cost
        // more than the budget left: a second pass then removes nothing more.
        if (reduced > 3) CHECK(t.reduce(path.data(), reduced, 3, 3600.0 - (path[reduced - 1].arrival_utc_s - before)) == reduced);
    }
}

TEST_CASE("a wall of current stronger than the glider is gone around, or reported impassable") {
    // A westward current of 0.5 m/s, against a glider bound east at 0.3 m/s,
    // across the whole region between x = -5 and 5 km...
    const auto wall = [](double gap_y) {
        return [gap_y](double x, double y, double, double& u, double& v) {
            u = (std::fabs(x) < 5000 && std::fabs(y - gap_y) > 6000) ? -0.5 : 0.0;
            v = 0;
        };
    };
    const DiveProfileSet profiles = single_profile();
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    {
        const PlaneFunctionField closed(wall(1e9), nullptr, 0.5);  // no gap anywhere
        PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 40000, 20000, 2000, 2);
        CHECK(t.plan(closed, r, path.data(), path.size()).status == PlanStatus::impassable);
    }
    {
        const PlaneFunctionField gap(wall(12000), nullptr, 0.5);  // ...except a gap around y = 12 km
        PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 40000, 20000, 2000, 2);
        const PlanResult result = t.plan(gap, r, path.data(), path.size());
        REQUIRE(result.status == PlanStatus::reached);
        const std::size_t smoothed = t.smooth(path.data(), result.waypoint_count);
        // Every leg crosses the wall only inside the gap.
        for (std::size_t k = 1; k < smoothed; ++k) {
            for (int s = 0; s <= 200; ++s) {
                const double f = s / 200.0;
                const double x = path[k - 1].position.x_m + f * (path[k].position.x_m - path[k - 1].position.x_m);
                const double y = path[k - 1].position.y_m + f * (path[k].position.y_m - path[k - 1].position.y_m);
                if (std::fabs(x) < 5000) REQUIRE(std::fabs(y - 12000) <= 6000);
            }
        }
    }
}

TEST_CASE("a jet four times the glider's speed is crossed within 2.5% of the closed-form optimum, at any angle") {
    // u = U sech^2(y / w) with U = 1.2 m/s = 4 V. Heading straight across
    // makes dy/dt = V, the most any heading can, so the goal where that
    // heading drifts to, x = (U w / V) (tanh(Y / w) + tanh(Y / w)), is reached
    // in exactly 2 Y / V (Zermelo's free-endpoint optimum): a closed form.
    const double jet_speed = 1.2, width = 15000, half_crossing = 60000;
    const double drift = jet_speed * width / kSpeed * 2 * std::tanh(half_crossing / width);
    const double optimum_s = 2 * half_crossing / kSpeed;
    const DiveProfileSet profiles = single_profile();
    for (const double angle_deg : {0.0, 30.0, 45.0, 80.0}) {
        CAPTURE(angle_deg);
        // The jet's own frame rotated by angle_deg in the plane.
        const double c = std::cos(angle_deg * kPi / 180), s = std::sin(angle_deg * kPi / 180);
        const auto rotate = [c, s](double x, double y) { return PlanePoint{c * x - s * y, s * x + c * y}; };
        const PlaneFunctionField field(
            [=](double x, double y, double, double& u, double& v) {
                const double along = c * x + s * y, across = -s * x + c * y;
                (void)along;
                const double ch = std::cosh(across / width), speed = jet_speed / (ch * ch);
                u = c * speed;
                v = s * speed;
            },
            nullptr, jet_speed);
        const PlanePoint start = rotate(-drift / 2, -half_crossing), goal = rotate(drift / 2, half_crossing);
        PlanRequest r = request_for(profiles, start, goal, 0, 0, 2000, 3);
        r.region_min = PlanePoint{std::min(start.x_m, goal.x_m) - 30000, std::min(start.y_m, goal.y_m) - 30000};
        r.region_max = PlanePoint{std::max(start.x_m, goal.x_m) + 30000, std::max(start.y_m, goal.y_m) + 30000};
        TestPlanner t;
        std::vector<PlanWaypoint> path(4096);
        const PlanResult found = t.plan(field, r, path.data(), path.size());
        REQUIRE(found.status == PlanStatus::reached);
        CHECK(found.fan_vertices > 0);
        const std::size_t smoothed = t.smooth_and_refine(path.data(), found.waypoint_count);
        const double smoothed_s = path[smoothed - 1].arrival_utc_s;
        MESSAGE("jet at " << angle_deg << " deg: optimum " << optimum_s << " s, lattice " << found.arrival_utc_s
                          << " s, smoothed and refined " << smoothed_s << " s, ratio " << smoothed_s / optimum_s << ", "
                          << found.fan_vertices << " fan vertices of " << found.expansions);
        CHECK(smoothed_s <= 1.025 * optimum_s);
        CHECK(smoothed_s >= 0.995 * optimum_s);
        // Without the fan, the 32 fixed directions cannot hold any track
        // across the core where the jet is near an axis.
        if (angle_deg == 0.0) {
            r.fan_radius = r.stencil_radius;
            CHECK(t.plan(field, r, path.data(), path.size()).status == PlanStatus::impassable);
        }
    }
}

TEST_CASE("a restricted area on the straight line is avoided") {
    const PlaneFunctionField field(uniform_flow(0.05, 0));
    const std::vector<PlanePoint> polygon = {{-5000, -8000}, {5000, -8000}, {5000, 8000}, {-5000, 8000}};
    const RestrictedArea area{polygon.data(), polygon.size()};
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 40000, 20000, 2000, 2);
    r.areas = &area;
    r.area_count = 1;
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    const PlanResult result = t.plan(field, r, path.data(), path.size());
    REQUIRE(result.status == PlanStatus::reached);
    const std::size_t smoothed = t.smooth_and_refine(path.data(), result.waypoint_count);
    for (std::size_t k = 1; k < smoothed; ++k) CHECK_FALSE(segment_enters(path[k - 1].position, path[k].position, polygon));
    CHECK(result.path_length_m > 60000.0);
}

// The second pass as its contract states it, naively: every removal tried
// in turn on a copy flown from the start, the earliest arrival kept (the
// lowest k among equals). The oracle for reduce()'s ordered, cut-off trials.
std::size_t reduce_by_trying_each(const PlanningSpace& space, std::vector<PlanWaypoint>& path, std::size_t n,
                                  std::size_t max_waypoints, double extra_time_s) {
    const double original = path[n - 1].arrival_utc_s;
    while (n > max_waypoints && n > 2) {
        double best_arrival = std::numeric_limits<double>::infinity();
        std::size_t best = 0;
        for (std::size_t k = 1; k + 1 < n; ++k) {
            std::vector<PlanWaypoint> trial;
            for (std::size_t i = 0; i < n; ++i) {
                if (i != k) trial.push_back(path[i]);
            }
            if (space.simulate(trial.data(), trial.size()) && trial.back().arrival_utc_s < best_arrival) {
                best_arrival = trial.back().arrival_utc_s;
                best = k;
            }
        }
        if (best == 0 || best_arrival - original > extra_time_s) break;
        path.erase(path.begin() + static_cast<long>(best));
        --n;
        REQUIRE(space.simulate(path.data(), n));
    }
    return n;
}

TEST_CASE("the second pass removes what trying every removal in turn would, to the second") {
    // Time-varying double gyres (strong enough that removals cost unequal
    // time), ten dive profiles over four levels; long smoothed paths cut to
    // few waypoints, so that many rounds and trials run.
    std::size_t removed = 0;
    for (const double strength : {0.15, 0.25}) {
        const fixtures::FlowParameters p{fixtures::FlowKind::double_gyre, strength};
        const SyntheticTile s = make_synthetic_tile(60, 40, 2000.0, {0, 50, 100, 200}, 0, 3600, 72,
                                                    plane_field_of(fixtures::AnalyticFlow(p, fixtures::FixtureBox{})));
        const TileCurrentModel model(s.tile, InterpolationMethods{});
        DiveProfileSet profiles;
        REQUIRE(profiles.build(DiveProfileParameters{}) == Status::ok);
        for (const PlanePoint goal : {PlanePoint{50000, 10000}, PlanePoint{40000, -30000}}) {
            PlanRequest r = request_for(profiles, PlanePoint{-50000, -10000}, goal, 58000, 38000, 2000, 2);
            TestPlanner t;
            std::vector<PlanWaypoint> found(4096);
            const PlanResult result = t.plan(model, r, found.data(), found.size());
            REQUIRE(result.status == PlanStatus::reached);
            const std::size_t smoothed = t.smooth(found.data(), result.waypoint_count);
            for (const std::size_t max_waypoints : {std::size_t{2}, std::size_t{3}, std::size_t{5}}) {
                for (const double extra_s : {1800.0, 1e9}) {
                    CAPTURE(strength);
                    CAPTURE(goal.x_m);
                    CAPTURE(max_waypoints);
                    CAPTURE(extra_s);
                    std::vector<PlanWaypoint> fast(found.begin(), found.begin() + static_cast<long>(smoothed));
                    std::vector<PlanWaypoint> naive = fast;
                    const std::size_t fast_count = t.reduce(fast.data(), smoothed, max_waypoints, extra_s);
                    const std::size_t naive_count = reduce_by_trying_each(t.space, naive, smoothed, max_waypoints, extra_s);
                    REQUIRE(fast_count == naive_count);
                    for (std::size_t i = 0; i < fast_count; ++i) {
                        CHECK(fast[i].position.x_m == naive[i].position.x_m);
                        CHECK(fast[i].position.y_m == naive[i].position.y_m);
                        CHECK(fast[i].arrival_utc_s == naive[i].arrival_utc_s);
                        CHECK(fast[i].profile_index == naive[i].profile_index);
                    }
                    removed += smoothed - fast_count;
                }
            }
        }
    }
    CHECK(removed >= 200);  // many rounds were compared, not a path left as it was
}

TEST_CASE("planning and smoothing make no heap allocation") {
    const fixtures::FlowParameters p{fixtures::FlowKind::double_gyre, 0.25};
    const SyntheticTile s = make_synthetic_tile(60, 40, 2000.0, {0, 50, 100, 200}, 0, 3600, 72,
                                                plane_field_of(fixtures::AnalyticFlow(p, fixtures::FixtureBox{})));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    DiveProfileSet profiles;
    REQUIRE(profiles.build(DiveProfileParameters{}) == Status::ok);
    PlanRequest r = request_for(profiles, PlanePoint{-50000, -10000}, PlanePoint{50000, 10000}, 58000, 38000, 2000, 2);
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    const AllocationScope scope;
    const PlanResult result = t.plan(model, r, path.data(), path.size());
    const std::size_t smoothed =
        result.status == PlanStatus::reached ? t.smooth_and_refine(path.data(), result.waypoint_count) : 0;
    const std::size_t reduced = smoothed ? t.reduce(path.data(), smoothed, 4, 7200.0) : 0;
    const long allocations = scope.allocations();
    CHECK(result.status == PlanStatus::reached);
    CHECK(reduced >= 2);
    CHECK(allocations == 0);
}

TEST_CASE("capacity exceeded, budget exhausted and bad requests give their statuses") {
    const PlaneFunctionField field(uniform_flow(0.05, 0), [](double x, double y) { return std::hypot(x - 20000, y) > 3000; });
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 40000, 20000, 1000, 2);
    std::vector<PlanWaypoint> path(4096);
    {
        PlannerCapacity small;
        small.max_vertices = 1000;  // the lattice is 81 x 41
        TestPlanner t(small);
        CHECK(t.plan(field, r, path.data(), path.size()).status == PlanStatus::capacity_exceeded);
    }
    TestPlanner t;
    {
        PlanRequest limited = r;
        limited.max_expansions = 50;
        const PlanResult result = t.plan(field, limited, path.data(), path.size());
        CHECK(result.status == PlanStatus::budget_exhausted);
        REQUIRE(result.waypoint_count >= 2);  // the best partial path, from the start
        CHECK(path[0].position.x_m == -30000.0);
        CHECK(path[result.waypoint_count - 1].position.x_m > -30000.0);
    }
    {
        PlanRequest bad = r;
        bad.start = PlanePoint{-50000, 0};
        const PlanResult result = t.plan(field, bad, path.data(), path.size());
        CHECK(result.status == PlanStatus::invalid_request);
        CHECK(result.problem == PlanProblem::start_outside_region);
        bad = r;
        bad.goal = PlanePoint{20000, 0};  // on the island
        CHECK(t.plan(field, bad, path.data(), path.size()).problem == PlanProblem::goal_not_navigable);
    }
    {
        const SyntheticTile s = make_synthetic_tile(90, 50, 1000.0, {0, 100}, 1000000, 3600, 3, [](double, double, double, double) {
            return PlaneCurrent{0.1, 0.0, true};
        });
        const TileCurrentModel model(s.tile, InterpolationMethods{});
        PlanRequest late = r;
        late.depart_utc_s = 1000000 + 3 * 3600;
        CHECK(t.plan(model, late, path.data(), path.size()).problem == PlanProblem::departure_outside_forecast);
        CHECK(t.plan(model, late, path.data(), 1).problem == PlanProblem::bad_parameters);
    }
}

TEST_CASE("an island thinner than a lattice cell on the straight line: crossed without its coastline, gone around with it") {
    // A sand bar 16 km long and 300 m wide across the track, the kind of
    // island a forecast's 8 km cells miss: the field has no land there.
    const PlaneFunctionField field(uniform_flow(0.05, 0));
    const std::vector<PlanePoint> bar = {{-150, -8000}, {150, -8000}, {150, 8000}, {-150, 8000}, {-150, -8000}};
    const std::uint32_t starts[] = {0, static_cast<std::uint32_t>(bar.size())};
    const double clearance_m = 1000.0;
    const Coastline coast{bar.data(), starts, 1, clearance_m};
    const DiveProfileSet profiles = single_profile();
    PlanRequest r = request_for(profiles, PlanePoint{-30000, 0}, PlanePoint{30000, 0}, 40000, 20000, 2000, 2);
    TestPlanner t;
    std::vector<PlanWaypoint> path(4096);
    const auto nearest_to_bar = [&](std::size_t count) {
        double nearest = 1e300;
        for (std::size_t k = 1; k < count; ++k) {
            for (std::size_t e = 0; e + 1 < bar.size(); ++e) {
                // The leg sampled every 10 m against each edge of the bar.
                const PlanePoint a = path[k - 1].position, b = path[k].position;
                const int n = static_cast<int>(distance(a, b) / 10.0) + 1;
                for (int s = 0; s <= n; ++s) {
                    const PlanePoint p{a.x_m + (b.x_m - a.x_m) * s / n, a.y_m + (b.y_m - a.y_m) * s / n};
                    nearest = std::fmin(nearest, segment_box_distance(bar[e], bar[e + 1], p.x_m, p.y_m, p.x_m, p.y_m));
                }
            }
        }
        return nearest;
    };
    const PlanResult without = t.plan(field, r, path.data(), path.size());
    REQUIRE(without.status == PlanStatus::reached);
    const std::size_t straight = t.smooth_and_refine(path.data(), without.waypoint_count);
    CHECK(nearest_to_bar(straight) < 10.0);  // straight through it (within a sample of its shore)
    r.coastline = &coast;
    const PlanResult with = t.plan(field, r, path.data(), path.size());
    REQUIRE(with.status == PlanStatus::reached);
    const std::size_t around = t.smooth_and_refine(path.data(), with.waypoint_count);
    CHECK(nearest_to_bar(around) >= clearance_m - 10.0);
    CHECK(with.path_length_m > 60000.0);
    CHECK(path[around - 1].arrival_utc_s > 60000.0 / 0.35);
}
