// A coastline in the plane (polylines, as GSHHG gives the shore) and the
// cells it keeps a glider out of: every cell of a grid with any point
// within `clearance_m` of a line. The planning space blocks those cells of
// its mask (NavigabilityBlock::coastline), so the leg test, the search and
// the replanner all stay that far off the shore. No heap; the caller owns
// the points.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/transverse_mercator.hpp"

namespace glidepath {

struct Coastline {
    const PlanePoint* points = nullptr;
    // Line k is points[line_starts[k] .. line_starts[k + 1]): line_count + 1 entries.
    const std::uint32_t* line_starts = nullptr;
    std::size_t line_count = 0;
    // Cells with a point nearer than this to a line are blocked: the
    // clearance asked for plus how far the lines may be from the true shore
    // (their simplification).
    double blocked_within_m = 0.0;
};

// A grid of square cells: cell (i, j) spans x0 + [i, i + 1] * spacing by
// y0 + [j, j + 1] * spacing.
struct CellGrid {
    double x0_m = 0.0, y0_m = 0.0, spacing_m = 1.0;
    std::uint32_t nx = 0, ny = 0;
};

// The distance from segment a-b to the axis-aligned box [x0, x1] x [y0, y1]
// (0 if they meet).
double segment_box_distance(PlanePoint a, PlanePoint b, double x0, double y0, double x1, double y1);

// Calls visit(i, j) for every cell of `grid` within coast.blocked_within_m
// of one of its lines (a cell near several edges is visited for each).
template <typename Visit>
void for_each_cell_near_coastline(const Coastline& coast, const CellGrid& grid, Visit&& visit) {
    const double reach = coast.blocked_within_m;
    for (std::size_t line = 0; line < coast.line_count; ++line) {
        for (std::uint32_t k = coast.line_starts[line]; k + 1 < coast.line_starts[line + 1]; ++k) {
            const PlanePoint a = coast.points[k], b = coast.points[k + 1];
            const double lo_x = (a.x_m < b.x_m ? a.x_m : b.x_m) - reach, hi_x = (a.x_m < b.x_m ? b.x_m : a.x_m) + reach;
            const double lo_y = (a.y_m < b.y_m ? a.y_m : b.y_m) - reach, hi_y = (a.y_m < b.y_m ? b.y_m : a.y_m) + reach;
            const double i0 = (lo_x - grid.x0_m) / grid.spacing_m, i1 = (hi_x - grid.x0_m) / grid.spacing_m;
            const double j0 = (lo_y - grid.y0_m) / grid.spacing_m, j1 = (hi_y - grid.y0_m) / grid.spacing_m;
            if (i1 < 0 || j1 < 0 || i0 >= grid.nx || j0 >= grid.ny) continue;
            const auto first_i = static_cast<std::uint32_t>(i0 > 0 ? i0 : 0), first_j = static_cast<std::uint32_t>(j0 > 0 ? j0 : 0);
            const auto last_i = static_cast<std::uint32_t>(i1 < grid.nx - 1 ? i1 : grid.nx - 1);
            const auto last_j = static_cast<std::uint32_t>(j1 < grid.ny - 1 ? j1 : grid.ny - 1);
            for (std::uint32_t j = first_j; j <= last_j; ++j) {
                const double y0 = grid.y0_m + j * grid.spacing_m;
                for (std::uint32_t i = first_i; i <= last_i; ++i) {
                    const double x0 = grid.x0_m + i * grid.spacing_m;
                    if (segment_box_distance(a, b, x0, y0, x0 + grid.spacing_m, y0 + grid.spacing_m) <= reach) visit(i, j);
                }
            }
        }
    }
}

}  // namespace glidepath
