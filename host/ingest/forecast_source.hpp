// An ocean forecast opened from one or more CF netCDF files: the velocity
// pair, its horizontal grids (1-D or 2-D lon/lat, each component on its own
// grid for staggered models), depth and time axes, packing and fill, and how
// to turn grid-relative components into east/north. Everything that cannot be
// established is refused with an InputError naming the file and variable.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ingest/netcdf_file.hpp"

namespace glidepath {

struct TerrainFollowingLevels;  // ingest/terrain_following_levels.hpp
struct FvcomMesh;               // ingest/fvcom_mesh.hpp

// Longitudes and latitudes of a horizontal grid, in degrees; longitudes are
// raw from the file (any multiple of 360 offset).
struct HorizontalGrid {
    bool curvilinear = false;    // 2-D lon/lat arrays instead of 1-D axes
    std::string lon_variable, lat_variable;
    std::size_t ny = 0, nx = 0;  // lengths of the (y, x) dimensions
    std::vector<double> lon_deg;  // nx (1-D) or ny*nx (2-D, row-major)
    std::vector<double> lat_deg;  // ny (1-D) or ny*nx
    double lon_at(std::size_t j, std::size_t i) const { return curvilinear ? lon_deg[j * nx + i] : lon_deg[i]; }
    double lat_at(std::size_t j, std::size_t i) const { return curvilinear ? lat_deg[j * nx + i] : lat_deg[j]; }
};

// Rows j0..j1-1 and columns i0..i1-1 of a grid; or, where a region
// straddles the seam of a global longitude axis (wraps), columns i0..grid_nx-1
// then 0..i1-1, read as one window.
struct GridWindow {
    std::size_t j0 = 0, j1 = 0, i0 = 0, i1 = 0;
    bool wraps = false;
    std::size_t grid_nx = 0;  // the grid's columns (when wraps)
    std::size_t ny() const { return j1 - j0; }
    std::size_t nx() const { return wraps ? grid_nx - i0 + i1 : i1 - i0; }
    // The grid column of the window's column k.
    std::size_t column(std::size_t k) const { return wraps && k >= grid_nx - i0 ? k - (grid_nx - i0) : i0 + k; }
};

// One gridded 2-D-per-level field variable (a velocity component or the grid
// angle) with everything needed to read it as physical values.
struct GriddedVariable {
    const NetcdfFile* file = nullptr;
    std::string name;
    std::vector<NetcdfDimension> dims;
    int time_dim = -1;   // index into dims, or -1
    int depth_dim = -1;  // index into dims, or -1
    int realization_dim = -1;           // an ensemble's member dimension (CF standard_name realization), or -1
    std::size_t realization_index = 0;  // the member read
    HorizontalGrid grid;
    double scale_factor = 1.0, add_offset = 0.0;
    double to_si = 1.0;  // multiplies scaled values into m/s (or radians)
    std::vector<double> fill_raw;     // _FillValue / missing_value / default fill
    std::optional<double> valid_min_raw, valid_max_raw;
    std::string mask_variable;  // 2-D land/sea mask on the same grid, 0 = land
    double mask_scale = 1.0, mask_offset = 0.0;
    // A forecast in several files along time: the variable in each file, and
    // for each time index of the whole its file (part) and index there.
    std::vector<GriddedVariable> time_parts;
    std::vector<std::pair<std::size_t, std::size_t>> time_steps;
    // A variable computed in memory over the whole grid (the grid angle
    // derived from 2-D lon/lat), row-major; read_slab returns its window.
    std::shared_ptr<const std::vector<double>> computed;
    // Levels that follow the terrain (ROMS s-coordinates): the variable is
    // read at fixed depths below the moving surface, interpolated per column.
    std::shared_ptr<const TerrainFollowingLevels> terrain_following;
    // An FVCOM velocity: read on a lattice over its unstructured mesh.
    std::shared_ptr<const FvcomMesh> fvcom;
    std::vector<std::string> notes;  // decisions taken while describing it, for the user

    std::string where() const { return file->path() + ": " + name; }
    // Reads depth level `depth_index` (of ForecastSource::depths_m) at
    // `time_index` over `window` as physical values (scaled, in SI units),
    // NaN where fill, out of range, masked or below the seabed.
    std::vector<double> read_slab(std::size_t time_index, std::size_t depth_index, const GridWindow& window) const;
    // Reads level `level` of the file's own vertical dimension (an s-level
    // where the levels follow the terrain), as read_slab does.
    std::vector<double> read_source_level(std::size_t time_index, std::size_t level, const GridWindow& window) const;
    // Bytes held per window point while reading one depth level.
    double bytes_per_point() const;
};

struct ForecastSource {
    std::vector<std::unique_ptr<NetcdfFile>> files;
    GriddedVariable u, v;            // east/north, or grid x/y when grid_relative
    bool grid_relative = false;      // u, v along the grid's own axes
    std::optional<GriddedVariable> angle;  // radians from east to grid x, when grid_relative
    std::vector<double> depths_m;    // per level of the depth dimension, positive down
    std::vector<double> times_utc_s; // per step of the time dimension, ascending
    std::vector<std::string> notes;  // decisions taken while reading, for the user
};

struct ForecastOpenOptions {
    std::string u_name, v_name;  // explicit variable names (both or neither)
    // The member of an ensemble file (its realization dimension, counted
    // from 0); required when that dimension has more than one member.
    std::optional<std::size_t> realization;
    // The depths (m, increasing from 0 or more) terrain-following levels are
    // read at (default: standard_depth_levels_m); refused for z levels.
    std::vector<double> fixed_depths_m;
};

// Opens the files and establishes the velocity pair and its axes. Several
// files each holding both components are one forecast split in time,
// aggregated in time order whatever order they are given in (overlaps: the
// later forecast_reference_time wins, else the later first time, ties the
// file given later); grids, levels and variables must agree. Otherwise the
// files are searched together (u and v in files of their own).
ForecastSource open_forecast(const std::vector<std::string>& paths, const ForecastOpenOptions& options);

}  // namespace glidepath
