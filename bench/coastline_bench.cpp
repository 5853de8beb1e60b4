// GSHHG coastline decoding (issue 40): the time to decode and close the
// coast of a 300 km box (Newfoundland's Avalon and Bonavista coasts, 46.5-
// 49.2 N, 55.5-51.5 W) at each installed resolution (median of REPEATS after
// a warm-up read), its pieces, points and rings; then the mission's
// coastline over that box (clipped to it, simplified for a 1 km clearance)
// and the mask cells its clearance blocks on a 1 km grid. Prints
// "bench coastline ..." lines. Target: intermediate resolution < 50 ms.
// Usage: coastline_bench [REPEATS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ingest/gshhg_coastline.hpp"
#include "plan/mission_coastline.hpp"
#include "search/coastline_clearance.hpp"

using namespace glidepath;

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 9;
    const GeoBox box{46.5, -55.5, 49.2, -51.5};
    for (char r : {'c', 'l', 'i', 'h', 'f'}) {
        const auto path = find_gshhg_file(r);
        if (!path) {
            std::printf("bench coastline resolution=%c not_installed\n", r);
            continue;
        }
        (void)read_gshhg_coastline(*path, box);
        std::vector<double> ms;
        GshhgCoastline coast;
        for (int k = 0; k < repeats; ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            coast = read_gshhg_coastline(*path, box);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(ms.begin(), ms.end());
        std::size_t points = 0, ring_points = 0;
        for (const CoastlinePiece& p : coast.pieces) points += p.points.size();
        for (const auto& ring : coast.land_rings) ring_points += ring.size();
        std::printf("bench coastline resolution=%c box_km=300x300 bins=%zu pieces=%zu points=%zu rings=%zu ring_points=%zu "
                    "corner_mismatches=%zu decode_ms_median=%.2f decode_ms_min=%.2f\n",
                    r, coast.bins_read, coast.pieces.size(), points, coast.land_rings.size(), ring_points,
                    coast.corner_mismatches, ms[ms.size() / 2], ms.front());
    }
    // The mission's coastline over the same box, as plan_mission makes it.
    const TransverseMercator frame(47.85, -53.5, 6378137.0, 298.257223563, 1.0);
    const PlanePoint min = frame.forward(GeoPoint{46.5, -55.5}), max = frame.forward(GeoPoint{49.2, -51.5});
    const PlanePoint lo{std::min(min.x_m, max.x_m), std::min(min.y_m, max.y_m)}, hi{std::max(min.x_m, max.x_m), std::max(min.y_m, max.y_m)};
    for (const char* source : {"i", "h", "f"}) {
        if (!find_gshhg_file(source[0])) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const MissionCoastline coast = mission_coastline(source, kDefaultCoastlineClearanceM, frame, lo, hi);
        const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const Coastline view = coast.view();
        const CellGrid grid{lo.x_m, lo.y_m, 1000.0, static_cast<std::uint32_t>((hi.x_m - lo.x_m) / 1000.0),
                            static_cast<std::uint32_t>((hi.y_m - lo.y_m) / 1000.0)};
        std::vector<std::uint8_t> blocked(static_cast<std::size_t>(grid.nx) * grid.ny, 0);
        const auto t1 = std::chrono::steady_clock::now();
        for_each_cell_near_coastline(view, grid, [&](std::uint32_t i, std::uint32_t j) { blocked[std::size_t{j} * grid.nx + i] = 1; });
        const double mask_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
        std::size_t cells = 0;
        for (std::uint8_t b : blocked) cells += b;
        std::printf("bench coastline mission source=%s points_read=%zu points_kept=%zu lines=%zu simplified_to_m=%.0f "
                    "build_ms=%.1f mask_cells=%ux%u blocked=%zu mask_ms=%.2f\n",
                    source, coast.points_read, coast.plane_points.size(), coast.line_count(), coast.tolerance_m, build_ms,
                    grid.nx, grid.ny, cells, mask_ms);
    }
    return 0;
}
