// A source variable's values at the tile's cells: where each cell falls in
// the source grid, and its value for one time step and level, interpolated
// (nearest, bilinear, bicubic) or, where the source is much finer than the
// tile, averaged over the cell's footprint; read in strips of rows that fit
// the memory budget. The tile builder's resampling step (tile_builder.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "common/geo_types.hpp"
#include "common/interpolation_methods.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/horizontal_locator.hpp"
#include "ingest/tile_builder.hpp"

namespace glidepath {

// Where a tile cell lies, with its east/north directions in the plane.
struct CellGeometry {
    double lat_deg, lon_deg;
    double east_x, east_y, north_x, north_y;  // unit vectors of east and north in the plane
};

// Where each cell falls in one source variable's grid, the window read,
// and, where the source is much finer than the tile, the footprint of a
// tile cell in source rows and columns (averaged over, not interpolated).
struct Located {
    GridWindow window;
    std::vector<std::optional<FractionalIndex>> where;
    bool averaging = false;
    double half_rows = 0.0, half_columns = 0.0;  // half a tile cell, in source nodes
};

// `slab` (the rows and columns of `window`) at fractional index `f` by
// `method`; a bicubic without all 16 wet nodes falls back to bilinear, a
// bilinear weighs the wet nodes of its four only (NaN where the nearest is dry).
double interpolate(const std::vector<double>& slab, const GridWindow& window, const FractionalIndex& f, ResampleMethod method);

// Every cell of `geometry` located in `var`'s grid, within the window over `region`.
Located locate_cells(const GriddedVariable& var, const GeoBox& region, const std::vector<CellGeometry>& geometry,
                     double lon0, double tolerance_deg);

// Marks `located` for averaging when the source is at least twice as fine
// as the tile along both axes (a stride would alias the flow).
void choose_averaging(const GriddedVariable& var, double tile_spacing_m, Located& located);

// The variable's value at every cell, for one time step and level; NaN
// where a cell is dry. Throws InputError for a value that is no plausible
// current and no declared fill.
std::vector<double> sample_cells(const GriddedVariable& var, const Located& at, std::size_t step, std::size_t level,
                                 const TileRequest& request);

}  // namespace glidepath
