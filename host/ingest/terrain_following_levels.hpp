// Terrain-following vertical coordinates (CF ocean_s_coordinate_g1 and _g2,
// that is ROMS Vtransform 1 and 2, and ocean_sigma_coordinate): the height of
// every level of a column from the seabed depth h, the free surface zeta and
// the coordinate's stretching, and a velocity read at fixed depths below the
// moving surface by interpolating each column of its own grid.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"
#include "ingest/roms_staggered_grid.hpp"

namespace glidepath {

enum class TerrainTransform { g1, g2 };  // ROMS Vtransform 1 and 2

// The stretching of the levels, the same for every column.
struct TerrainStretching {
    TerrainTransform transform = TerrainTransform::g2;
    std::vector<double> s;          // per level, -1 at the seabed to 0 at the surface
    std::vector<double> c;          // the stretching curve C(s) per level
    double critical_depth_m = 0.0;  // hc (CF depth_c)
    // Height (m, up from the reference level) of level k where the seabed is
    // h_m deep and the free surface is at zeta_m.
    double level_height_m(std::size_t k, double h_m, double zeta_m) const;
};

// The value at `depth_m` below the moving surface in a column whose levels,
// shallowest first, lie depths_m[k] below it with values[k]: linear between
// the two levels around it, the nearest level's value between the top level
// and the surface or between the deepest level and the seabed (seabed_m
// below the surface); NaN below the seabed or where a value it needs is NaN.
double column_value_at_depth(const double* depths_m, const double* values, std::size_t levels, double seabed_m, double depth_m);

// The fixed depths (m) a terrain-following forecast is read at: every 5 m
// to 30 m, then 40, 50, 60, 75, 100, 125, 150, 200, 250, 300, then every
// 100 m to 1500 m, every 250 m to 2000 m and every 500 m below, down to the
// first at or below `deepest_m`.
std::vector<double> standard_depth_levels_m(double deepest_m);

// True if a vertical coordinate variable is parametric (formula_terms, or a
// standard_name ocean_s_coordinate* or ocean_sigma*).
bool is_parametric_vertical(const NetcdfFile& file, const std::string& coordinate);

// The terrain-following levels of one velocity variable: its stretching, the
// seabed and free surface on the RHO grid, where its own points lie on that
// grid, and the fixed depths it is read at.
struct TerrainFollowingLevels {
    std::string coordinate;     // the vertical coordinate variable (s_rho)
    std::string standard_name;  // e.g. ocean_s_coordinate_g2
    TerrainStretching stretching;
    std::string seabed_variable;   // h
    std::string surface_variable;  // zeta, "" when the file has none (taken as 0)
    std::vector<double> seabed_m;  // h at every RHO point, row-major (NaN where missing)
    StaggerOnRho stagger;          // the variable's points on the RHO grid
    bool surface_has_time = false;
    std::vector<double> depths_m;  // the fixed depths read, positive down
    std::vector<std::size_t> surface_first;  // source levels ordered shallowest first

    // A sentence for the user: what was converted, and how.
    std::string description() const;

    // The last window read, all its source levels and their depths, kept
    // while the tile builder reads the fixed depths one at a time.
    struct Columns {
        bool filled = false;
        std::size_t time_index = 0, j0 = 0, j1 = 0, i0 = 0, i1 = 0;
        std::vector<double> values_m_s;  // [level in surface_first order][point]
        std::vector<double> depths_m;    // the same, each level's depth below the moving surface
        std::vector<double> seabed_m;    // per point, below the moving surface
    };
    mutable std::mutex columns_mutex;
    mutable Columns columns;
};

// Establishes the terrain-following levels of `var`, whose vertical
// dimension has the parametric coordinate `coordinate`. Refuses, naming
// them, formula_terms that are missing from the file or absent, forms not
// supported (the older ocean_s_coordinate with a and b, sigma-z, double
// sigma), a Vtransform that contradicts the standard_name, and levels that
// do not match the vertical dimension. `fixed_depths_m` (increasing, from 0
// or more) replaces the standard depths when not empty.
std::shared_ptr<const TerrainFollowingLevels> establish_terrain_following(const NetcdfFile& file, const std::string& coordinate,
                                                                          const GriddedVariable& var,
                                                                          const std::vector<double>& fixed_depths_m = {});

// `var` at its fixed depth `level` at `time_index` over `window` of its own
// grid, in SI units, NaN where land, below the seabed or fill.
std::vector<double> read_at_fixed_depth(const GriddedVariable& var, const TerrainFollowingLevels& levels,
                                        std::size_t time_index, std::size_t level, const GridWindow& window);

}  // namespace glidepath
