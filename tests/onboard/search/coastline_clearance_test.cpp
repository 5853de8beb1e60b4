// The cells a coastline keeps a glider out of, against brute force: the
// distance from a segment to a cell by dense sampling, and every cell of a
// grid against every edge.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "search/coastline_clearance.hpp"

using namespace glidepath;

namespace {

// The distance from a point to segment a-b.
double point_segment(PlanePoint p, PlanePoint a, PlanePoint b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, len2 = dx * dx + dy * dy;
    double f = len2 > 0 ? ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2 : 0.0;
    f = std::fmin(1.0, std::fmax(0.0, f));
    return std::hypot(a.x_m + f * dx - p.x_m, a.y_m + f * dy - p.y_m);
}

// The segment-box distance by sampling the box densely (its inside and sides).
double sampled_distance(PlanePoint a, PlanePoint b, double x0, double y0, double x1, double y1) {
    double best = 1e300;
    const int n = 120;
    for (int i = 0; i <= n; ++i) {
        for (int j = 0; j <= n; ++j) {
            const PlanePoint p{x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * j / n};
            best = std::fmin(best, point_segment(p, a, b));
        }
    }
    return best;
}

}  // namespace

TEST_CASE("segment_box_distance agrees with a dense sampling of the box, meeting or apart") {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-3000.0, 3000.0);
    int meeting = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const PlanePoint a{coordinate(random), coordinate(random)}, b{coordinate(random), coordinate(random)};
        const double exact = segment_box_distance(a, b, -500.0, -250.0, 500.0, 250.0);
        const double sampled = sampled_distance(a, b, -500.0, -250.0, 500.0, 250.0);
        INFO("trial " << trial);
        // Sampling finds no nearer point than the truth, and misses it by at most half a sample's diagonal.
        CHECK(exact <= sampled + 1e-9);
        CHECK(sampled - exact <= 0.5 * std::hypot(1000.0 / 120, 500.0 / 120) + 1e-9);
        meeting += exact == 0.0;
    }
    CHECK(meeting > 30);  // both cases exercised
    CHECK(meeting < 270);
}

TEST_CASE("for_each_cell_near_coastline visits exactly the cells within the distance of some edge") {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> coordinate(-2000.0, 12000.0);
    std::vector<PlanePoint> points;
    std::vector<std::uint32_t> starts{0};
    for (int line = 0; line < 4; ++line) {
        for (int k = 0; k < 6; ++k) points.push_back(PlanePoint{coordinate(random), coordinate(random)});
        starts.push_back(static_cast<std::uint32_t>(points.size()));
    }
    const Coastline coast{points.data(), starts.data(), 4, 350.0};
    const CellGrid grid{0.0, 0.0, 250.0, 40, 36};
    std::set<std::pair<std::uint32_t, std::uint32_t>> visited;
    for_each_cell_near_coastline(coast, grid, [&](std::uint32_t i, std::uint32_t j) {
        CHECK(i < grid.nx);
        CHECK(j < grid.ny);
        visited.insert({i, j});
    });
    std::size_t expected = 0;
    for (std::uint32_t j = 0; j < grid.ny; ++j) {
        for (std::uint32_t i = 0; i < grid.nx; ++i) {
            double nearest = 1e300;
            for (std::size_t line = 0; line < 4; ++line) {
                for (std::uint32_t k = starts[line]; k + 1 < starts[line + 1]; ++k) {
                    nearest = std::fmin(nearest, segment_box_distance(points[k], points[k + 1], i * 250.0, j * 250.0,
                                                                      (i + 1) * 250.0, (j + 1) * 250.0));
                }
            }
            const bool near = nearest <= 350.0;
            expected += near;
            INFO("cell " << i << "," << j << " nearest " << nearest);
            CHECK(visited.count({i, j}) == (near ? 1u : 0u));
        }
    }
    CHECK(expected > 100);  // the lines cross the grid
    CHECK(expected < 1440);
}
