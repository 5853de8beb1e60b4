// Benchmark: the paper-sized problem (a 330 km, 7-day crossing over 2.5 km
// data, a 16-direction stencil, 10 dive profiles) planned by our search
// (Dijkstra and A*), and, in the same run on the same graph and cost, by the
// Boost Graph Library's dijkstra_shortest_paths with a time-dependent
// combine, as the paper built it. Also the working memory of a 200 x 200
// vertex graph. Prints "bench search key=value ...".
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "glidepath/units.hpp"
#include "onboard/synthetic_tile.hpp"
#include "search/planner.hpp"
#include "ocean/tile_current_model.hpp"

#ifdef GLIDEPATH_HAVE_BOOST_GRAPH
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#endif

using namespace glidepath;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A meandering jet, a reversing tide that weakens with depth, and a weak
// cross-shelf drift: currents up to about 0.4 m/s against a 0.3 m/s glider.
test::PlaneCurrent paper_like_flow(double x, double y, double depth, double t) {
    const double axis = 25000.0 * std::sin(2 * kPi * x / 200000.0);
    const double c = std::cosh((y - axis) / 18000.0);
    const double jet = 0.28 / (c * c);
    const double tide = 0.12 * std::cos(2 * kPi * t / (12.42 * 3600)) * (1.0 - depth / 300.0);
    const double slope = 2 * kPi / 200000.0 * 25000.0 * std::cos(2 * kPi * x / 200000.0);
    return test::PlaneCurrent{jet + tide, jet * slope * 0.5 + 0.03, true};
}

#ifdef GLIDEPATH_HAVE_BOOST_GRAPH
struct GoalReached {};
struct StopAtGoal : boost::default_dijkstra_visitor {
    explicit StopAtGoal(std::size_t goal) : goal(goal) {}
    template <class Vertex, class Graph>
    void examine_vertex(Vertex v, const Graph&) const {
        if (v == goal) throw GoalReached{};
    }
    std::size_t goal;
};
#endif

}  // namespace

int main() {
    // 360 x 160 km of 2.5 km forecast cells, 6 levels, hourly for 7 days.
    const auto build_start = std::chrono::steady_clock::now();
    const test::SyntheticTile s = test::make_synthetic_tile(145, 65, 2500.0, {0, 20, 50, 100, 150, 200}, 0, 3600, 169,
                                                            paper_like_flow);
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const double max_current = model.max_speed_m_s();
    std::printf("bench search forecast_cells=145x65 levels=6 steps=169 build_s=%.2f max_current_m_s=%.3f\n",
                seconds_since(build_start), max_current);

    DiveProfileParameters parameters;
    parameters.climb_to_levels = 4;
    parameters.dive_to_levels = 4;
    parameters.max_climb_to_m = 150;
    DiveProfileSet profiles;
    if (profiles.build(parameters) != Status::ok || profiles.size() != 10) return 3;

    PlanRequest request;
    request.start = PlanePoint{-165000, 0};
    request.goal = PlanePoint{165000, 10000};
    request.region_min = PlanePoint{-178000, -78000};
    request.region_max = PlanePoint{178000, 78000};
    request.lattice_spacing_m = 2500.0;
    request.stencil_radius = 2;
    request.profiles = &profiles;
    PlannerCapacity capacity;
    capacity.max_vertices = 200 * 200;
    const std::uint32_t mask_cells = 4 * 200 * 200;
    std::vector<std::uint8_t> memory(Planner::required_bytes(capacity));
    std::vector<std::uint8_t> space_memory(PlanningSpace::required_bytes(mask_cells));
    Planner planner;
    PlanningSpace space;
    if (planner.setup(memory.data(), memory.size(), capacity) != Status::ok ||
        space.setup(space_memory.data(), space_memory.size(), mask_cells) != Status::ok) {
        return 3;
    }
    std::vector<PlanWaypoint> path(capacity.max_waypoints);

    double dijkstra_s = 0.0;
    PlanResult dijkstra;
    for (SearchAlgorithm algorithm : {SearchAlgorithm::dijkstra, SearchAlgorithm::astar}) {
        request.algorithm = algorithm;
        const auto start = std::chrono::steady_clock::now();
        if (space.build(model, request) != SpaceStatus::ready) return 3;
        const PlanResult result = planner.plan(space, path.data(), path.size());
        const double plan_s = seconds_since(start);
        const auto smooth_start = std::chrono::steady_clock::now();
        const std::size_t smoothed =
            result.status == PlanStatus::reached ? planner.smooth(space, path.data(), result.waypoint_count) : 0;
        const double smooth_s = seconds_since(smooth_start);
        const char* name = algorithm == SearchAlgorithm::astar ? "astar" : "dijkstra";
        std::printf("bench search algorithm=%s status=%s plan_s=%.3f smooth_s=%.3f expansions=%llu edges=%llu "
                    "edges_per_s=%.0f travel_time_h=%.2f smoothed_h=%.2f waypoints=%zu->%zu length_km=%.1f\n",
                    name, plan_status_name(result.status), plan_s, smooth_s,
                    static_cast<unsigned long long>(result.expansions), static_cast<unsigned long long>(result.edges_evaluated),
                    result.edges_evaluated / plan_s, (result.arrival_utc_s - request.depart_utc_s) / 3600.0,
                    smoothed ? (path[smoothed - 1].arrival_utc_s - request.depart_utc_s) / 3600.0 : 0.0,
                    result.waypoint_count, smoothed, result.path_length_m / 1000.0);
        if (algorithm == SearchAlgorithm::dijkstra) {
            dijkstra_s = plan_s;
            dijkstra = result;
        }
    }
    const std::size_t memory_bytes = Planner::required_bytes(capacity) + PlanningSpace::required_bytes(mask_cells);
    std::printf("bench search memory_200x200_bytes=%zu memory_200x200_mib=%.3f\n", memory_bytes, memory_bytes / 1048576.0);

#ifdef GLIDEPATH_HAVE_BOOST_GRAPH
    // The same lattice as an explicit BGL graph; the weight of an edge is its
    // index, and the distance combine evaluates the time-dependent cost at
    // the arrival time so far (elapsed seconds since departure).
    request.algorithm = SearchAlgorithm::dijkstra;
    const double spacing = request.lattice_spacing_m;
    const int nx = static_cast<int>(std::floor((request.region_max.x_m - request.region_min.x_m) / spacing)) + 1;
    const int ny = static_cast<int>(std::floor((request.region_max.y_m - request.region_min.y_m) / spacing)) + 1;
    const std::size_t lattice = static_cast<std::size_t>(nx) * ny, start_v = lattice, goal_v = lattice + 1;
    using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property,
                                        boost::property<boost::edge_weight_t, int>>;
    const auto graph_start = std::chrono::steady_clock::now();
    Graph graph(lattice + 2);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ends;
    const auto position = [&](std::size_t v) {
        if (v == start_v) return request.start;
        if (v == goal_v) return request.goal;
        return PlanePoint{request.region_min.x_m + static_cast<double>(v % nx) * spacing,
                          request.region_min.y_m + static_cast<double>(v / nx) * spacing};
    };
    const auto add = [&](std::size_t u, std::size_t v) {
        boost::add_edge(u, v, static_cast<int>(ends.size()), graph);
        ends.emplace_back(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v));
    };
    const int reach = request.stencil_radius + 1;
    const double gi = (request.goal.x_m - request.region_min.x_m) / spacing, gj = (request.goal.y_m - request.region_min.y_m) / spacing;
    const double si = (request.start.x_m - request.region_min.x_m) / spacing, sj = (request.start.y_m - request.region_min.y_m) / spacing;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const std::size_t u = static_cast<std::size_t>(j) * nx + i;
            for (int dy = -2; dy <= 2; ++dy) {
                for (int dx = -2; dx <= 2; ++dx) {
                    int a = std::abs(dx), b = std::abs(dy);
                    while (b) { const int t = a % b; a = b; b = t; }
                    if (a != 1 || i + dx < 0 || j + dy < 0 || i + dx >= nx || j + dy >= ny) continue;
                    add(u, static_cast<std::size_t>(j + dy) * nx + (i + dx));
                }
            }
            if (std::fabs(i - gi) <= reach && std::fabs(j - gj) <= reach) add(u, goal_v);
            if (std::fabs(i - si) <= reach && std::fabs(j - sj) <= reach) add(start_v, u);
        }
    }
    const double graph_s = seconds_since(graph_start);
    std::vector<double> distance(lattice + 2);
    std::vector<std::size_t> predecessor(lattice + 2);
    std::size_t bgl_edges = 0;
    const auto combine = [&](double elapsed_s, int edge) {
        if (elapsed_s == std::numeric_limits<double>::max()) return elapsed_s;
        ++bgl_edges;
        const LegTime leg = space.leg(position(ends[edge].first), position(ends[edge].second),
                                      request.depart_utc_s + elapsed_s);
        return leg.passable() ? elapsed_s + leg.time_s : std::numeric_limits<double>::max();
    };
    const auto bgl_start = std::chrono::steady_clock::now();
    try {
        boost::dijkstra_shortest_paths(
            graph, start_v,
            boost::predecessor_map(predecessor.data())
                .distance_map(distance.data())
                .distance_combine(combine)
                .distance_inf(std::numeric_limits<double>::max())
                .distance_zero(0.0)
                .visitor(StopAtGoal(goal_v)));
    } catch (const GoalReached&) {
    }
    const double bgl_s = seconds_since(bgl_start);
    std::printf("bench search algorithm=bgl_dijkstra graph_build_s=%.3f plan_s=%.3f edges=%zu travel_time_h=%.2f "
                "same_arrival=%s ratio_bgl_to_ours_dijkstra=%.2f\n",
                graph_s, bgl_s, bgl_edges, distance[goal_v] / 3600.0,
                std::fabs(distance[goal_v] + request.depart_utc_s - dijkstra.arrival_utc_s) < 1e-6 ? "yes" : "no",
                bgl_s / dijkstra_s);
#endif
    return 0;
}
