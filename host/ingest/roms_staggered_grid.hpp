// Where the points of a ROMS (Arakawa C) staggered grid lie relative to its
// RHO points: u half a cell along xi, v half a cell along eta. Used to place
// u and v when their own lon/lat hold no positions (a subset that zeroed
// lon_u/lat_u) and to bring RHO-point h and zeta to the u and v points.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"

namespace glidepath {

enum class GridStagger { rho, u, v };

// How a variable's (y, x) grid of ny x nx points sits on the RHO grid:
// point (j, i) lies between RHO points (j, i) and (j, i + 1) (u) or
// (j + 1, i) (v), the second clamped to the grid where a subset keeps as
// many u or v points as RHO points.
struct StaggerOnRho {
    GridStagger stagger = GridStagger::rho;
    std::size_t rho_ny = 0, rho_nx = 0;
    // The RHO points (row-major indices) whose mean is the value at (j, i):
    // one or two.
    std::size_t neighbours(std::size_t j, std::size_t i, std::size_t out[2]) const;
};

// The stagger of a grid of `dims` (y, x last) relative to the RHO grid of
// `rho_dims`: by equal dimension names (rho), by lengths one shorter along
// xi (u) or eta (v), or, where the lengths are equal, by ROMS names
// (xi_u, eta_v); nullopt when none of these says.
std::optional<StaggerOnRho> stagger_on_rho(const std::vector<NetcdfDimension>& dims,
                                           const std::vector<NetcdfDimension>& rho_dims);

// True if a 2-D grid holds no positions: every longitude and latitude the
// same (a subset that wrote zeros).
bool holds_no_positions(const HorizontalGrid& grid);

// The positions of a staggered grid from its RHO grid: midpoints of the two
// neighbours, extrapolated by half a cell past the RHO grid's last point.
HorizontalGrid staggered_positions(const HorizontalGrid& rho, const StaggerOnRho& stagger, std::size_t ny, std::size_t nx);

// For a ROMS file whose variable `var` (on `dims`) has lon/lat that hold no
// positions: its grid from lon_rho/lat_rho, after checking that its mask
// (mask_u/mask_v) agrees with the RHO mask under that stagger. Throws
// InputError naming the variable when the positions cannot be established.
HorizontalGrid roms_grid_from_rho(const NetcdfFile& file, const std::string& var, const std::vector<NetcdfDimension>& dims,
                                  const HorizontalGrid& degenerate, std::string& note);

}  // namespace glidepath
