// FVCOM unstructured triangular meshes, converted for the structured tile
// builder: u and v (at the element centroids, on sigma layers) are read at
// every node of a regular longitude/latitude lattice from the element that
// contains it (FVCOM's own piecewise-constant velocity over an element), at
// fixed depths below the moving surface from the element's nodes' h, zeta
// and siglay. Lattice nodes outside the mesh are land.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"

namespace glidepath {

struct FvcomMesh {
    std::size_t nodes = 0, elements = 0, layers = 0;
    std::vector<double> node_lon_deg, node_lat_deg;
    std::vector<std::int32_t> triangles;  // 3 node indices (from 0) per element
    std::vector<double> seabed_m;         // h per node
    std::vector<double> sigma;            // siglay, [layer][node] (or [layer] when the same at every node)
    bool sigma_per_node = false;
    std::string surface_variable;         // zeta (time, node), "" if absent (taken as 0)
    std::vector<double> depths_m;         // the fixed depths read
    double lattice_spacing_m = 0.0;
    std::vector<std::int32_t> element_at;  // per lattice node (row-major), -1 outside the mesh
    double element_size_m = 0.0;           // the median element's size (square root of its area)

    std::string u_variable;                // which of the two column caches a variable uses

    // The last time step read of one variable: every element's column.
    struct Columns {
        bool filled = false;
        std::size_t time_index = 0;
        std::vector<double> depths_m, values_m_s;  // [element][layer], shallowest first
        std::vector<double> bottom_m;              // per element, below the moving surface
    };
    mutable std::mutex columns_mutex;
    mutable Columns columns[2];  // u, v
};

// Opens an FVCOM file (spherical: lon/lat at the nodes) as a forecast whose
// u and v are read on a lattice about half the median element's size (at
// most 4 million nodes). `fixed_depths_m` as ForecastOpenOptions. Throws
// InputError naming what is missing (nv, h, siglay, lon/lat) or unsupported
// (a Cartesian mesh, velocities without sigma layers).
void open_fvcom_forecast(ForecastSource& source, const NetcdfFile& file, const std::vector<double>& fixed_depths_m);

// FVCOM's exact times from its integer `Itime` (days, with units) and
// `Itime2` (milliseconds of the day), UTC seconds; empty when the file lacks
// them (its float `time` is then used, good to a few minutes only).
std::vector<double> fvcom_integer_times_utc_s(const NetcdfFile& file);

// `var` (an FVCOM velocity) at its fixed depth `level` at `time_index` over
// `window` of its lattice, m/s, NaN outside the mesh or below the seabed.
std::vector<double> read_fvcom_at_fixed_depth(const GriddedVariable& var, const FvcomMesh& mesh, std::size_t time_index,
                                              std::size_t level, const GridWindow& window);

}  // namespace glidepath
