// Recognising a netCDF variable's CF coordinates and units: longitude and
// latitude, time and vertical coordinates (parametric ones refused unless
// every formula term is present), depths in metres, velocity units, and the
// horizontal grid of a gridded variable. Used by forecast discovery
// (forecast_source.hpp).
#pragma once

#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "ingest/netcdf_file.hpp"

namespace glidepath {

// A variable's text attribute, or "" when absent.
inline std::string attribute_or_empty(const NetcdfFile& file, const std::string& var, const std::string& name) {
    return file.text_attribute(var, name).value_or("");
}

// True if the variable is a longitude (standard_name, units or name).
bool is_longitude(const NetcdfFile& file, const std::string& var);

// True if the variable is a latitude (standard_name, units or name).
bool is_latitude(const NetcdfFile& file, const std::string& var);

// True if both lists name the same dimensions, in order, of the same lengths.
bool same_dims(const std::vector<NetcdfDimension>& a, const std::vector<NetcdfDimension>& b);

// Reads a coordinate-like variable with scale_factor/add_offset applied,
// _FillValue and missing_value NaN.
std::vector<double> read_scaled(const NetcdfFile& file, const std::string& var);
// The same for a hyperslab.
std::vector<double> read_scaled_slab(const NetcdfFile& file, const std::string& var, const std::vector<std::size_t>& start,
                                     const std::vector<std::size_t>& count);

// True if the variable is a CF time coordinate ("UNITS since DATE", or axis T).
bool is_time_coordinate(const NetcdfFile& file, const std::string& var);

// True if the variable is a vertical coordinate (positive, axis Z, depth units or names).
bool is_vertical_coordinate(const NetcdfFile& file, const std::string& var);

// Depths (positive down, metres) of a vertical coordinate variable; refuses
// parametric coordinates whose formula terms are missing.
std::vector<double> vertical_depths_m(const NetcdfFile& file, const std::string& var);

// The factor that turns the variable's velocity units into m/s; throws
// InputError naming the variable for units it does not know.
double velocity_units_to_m_s(const NetcdfFile& file, const std::string& var);

// Finds the horizontal lon/lat for a variable whose last two dims are (y, x).
// The angle (radians, counter-clockwise) from east to the grid's x
// direction at every node of a 2-D lon/lat grid, from the local orientation
// of its grid lines (centred differences along x, one-sided at the edges),
// row-major: ROMS's `angle` where a file lacks it.
std::vector<double> grid_x_angle_rad(const HorizontalGrid& grid);

HorizontalGrid find_horizontal_grid(const NetcdfFile& file, const std::string& var,
                                    const std::vector<NetcdfDimension>& dims);

}  // namespace glidepath
