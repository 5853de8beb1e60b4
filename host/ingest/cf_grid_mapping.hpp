// A CF grid_mapping: the projection of a grid whose axes are projection
// x/y coordinates (polar stereographic, Lambert conformal, ...), read with
// PROJ from the mapping variable's crs_wkt, a PROJ string attribute, or its
// CF grid-mapping attributes. Gives every node's longitude and latitude and
// the rotation of grid-relative currents to east/north.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"

struct PJconsts;
struct pj_ctx;

namespace glidepath {

class GridMapping {
public:
    // The mapping variable `mapping` of `file`; throws InputError naming the
    // variable and attribute when the projection cannot be established.
    GridMapping(const NetcdfFile& file, const std::string& mapping);
    ~GridMapping();
    GridMapping(const GridMapping&) = delete;
    GridMapping& operator=(const GridMapping&) = delete;

    // What PROJ was given (a PROJ string, or "crs_wkt of VAR").
    const std::string& definition() const { return definition_; }
    // Projection metres to geographic degrees; NaN where the point has none.
    void to_geographic(double x_m, double y_m, double& lat_deg, double& lon_deg) const;
    // Geographic degrees to projection metres.
    void to_plane(double lat_deg, double lon_deg, double& x_m, double& y_m) const;
    // The angle (radians, counter-clockwise) from east to the grid's x
    // direction at a point: from the images of east and north in the plane.
    double grid_x_angle_rad(double lat_deg, double lon_deg) const;

private:
    std::string definition_;
    double unit_m_ = 1.0;  // metres per unit of the projection's own coordinates
    pj_ctx* context_ = nullptr;
    PJconsts* transform_ = nullptr;  // geographic (lon, lat degrees) to the plane (x, y metres)
};

// The PROJ string for CF grid-mapping attributes (grid_mapping_name
// polar_stereographic, stereographic, lambert_conformal_conic,
// transverse_mercator, mercator, lambert_azimuthal_equal_area,
// albers_conical_equal_area, azimuthal_equidistant) and the ellipsoid they
// give (WGS84 when none is given).
std::string proj_string_from_cf(const NetcdfFile& file, const std::string& mapping);

// The grid_mapping variable a variable names (the first of an extended
// "crs: x y" form), if it names one that exists and is not latitude_longitude.
std::optional<std::string> grid_mapping_of(const NetcdfFile& file, const std::string& var);

// A 1-D projection coordinate (standard_name projection_x/y_coordinate, or
// axis X/Y with length units) read in metres; nullopt if `var` is none.
std::optional<std::vector<double>> projection_coordinate_m(const NetcdfFile& file, const std::string& var, char axis);

// The grid of nodes (x_m[i], y_m[j]) with their longitudes and latitudes by
// the mapping (curvilinear, row-major); throws InputError naming the
// mapping if a node has no geographic position.
HorizontalGrid projected_grid(const GridMapping& mapping, const std::vector<double>& x_m, const std::vector<double>& y_m,
                              const std::string& where);

// The angle from east to grid x at every node of `grid`, by the mapping.
std::vector<double> mapping_x_angle_rad(const GridMapping& mapping, const HorizontalGrid& grid);

}  // namespace glidepath
