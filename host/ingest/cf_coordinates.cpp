#include "ingest/cf_coordinates.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/geo_types.hpp"
#include "common/input_error.hpp"
#include "glidepath/units.hpp"
#include "common/text_helpers.hpp"
#include "ingest/cf_grid_mapping.hpp"
#include "ingest/cf_time.hpp"
#include "ingest/cf_units.hpp"

namespace glidepath {

bool is_longitude(const NetcdfFile& file, const std::string& var) {
    const std::string units = to_lower(attribute_or_empty(file, var, "units"));
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string name = to_lower(var);
    if (standard == "longitude" || contains(standard, "grid_longitude")) return true;
    if (units == "degrees_east" || units == "degree_east" || units == "degrees_e" || units == "degree_e" ||
        units == "degreee" || units == "degreese") {
        return true;
    }
    if (!units.empty() && units != "degrees" && units != "degree") return false;
    return name == "lon" || name == "longitude" || name == "nav_lon" || name.rfind("lon_", 0) == 0 ||
           name == "glamt" || name == "x_lon";
}

bool is_latitude(const NetcdfFile& file, const std::string& var) {
    const std::string units = to_lower(attribute_or_empty(file, var, "units"));
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string name = to_lower(var);
    if (standard == "latitude" || contains(standard, "grid_latitude")) return true;
    if (units == "degrees_north" || units == "degree_north" || units == "degrees_n" || units == "degree_n" ||
        units == "degreen" || units == "degreesn") {
        return true;
    }
    if (!units.empty() && units != "degrees" && units != "degree") return false;
    return name == "lat" || name == "latitude" || name == "nav_lat" || name.rfind("lat_", 0) == 0 ||
           name == "gphit";
}

bool same_dims(const std::vector<NetcdfDimension>& a, const std::vector<NetcdfDimension>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].name != b[i].name) return false;
    }
    return true;
}

namespace {

// Raw values of `var` scaled, its fill and missing values NaN.
std::vector<double> unpacked(const NetcdfFile& file, const std::string& var, std::vector<double> values) {
    const double scale = file.numeric_attribute(var, "scale_factor").value_or(std::vector<double>{1.0})[0];
    const double offset = file.numeric_attribute(var, "add_offset").value_or(std::vector<double>{0.0})[0];
    const auto fill = file.numeric_attribute(var, "_FillValue");
    const auto missing = file.numeric_attribute(var, "missing_value");
    for (double& value : values) {
        const bool is_fill = (fill && value == (*fill)[0]) || (missing && value == (*missing)[0]);
        value = is_fill ? std::nan("") : value * scale + offset;
    }
    return values;
}

}  // namespace

std::vector<double> read_scaled(const NetcdfFile& file, const std::string& var) { return unpacked(file, var, file.read_all(var)); }

std::vector<double> read_scaled_slab(const NetcdfFile& file, const std::string& var, const std::vector<std::size_t>& start,
                                     const std::vector<std::size_t>& count) {
    return unpacked(file, var, file.read(var, start, count));
}

bool is_time_coordinate(const NetcdfFile& file, const std::string& var) {
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string axis = to_lower(attribute_or_empty(file, var, "axis"));
    const std::string units = to_lower(attribute_or_empty(file, var, "units"));
    const std::string name = to_lower(var);
    return standard == "time" || axis == "t" || contains(units, " since ") || name == "time" || name == "ocean_time" ||
           name == "time_counter" || name == "t";
}

bool is_vertical_coordinate(const NetcdfFile& file, const std::string& var) {
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string axis = to_lower(attribute_or_empty(file, var, "axis"));
    const std::string cartesian = to_lower(attribute_or_empty(file, var, "cartesian_axis"));
    const std::string name = to_lower(var);
    return axis == "z" || cartesian == "z" || file.text_attribute(var, "positive").has_value() || standard == "depth" ||
           contains(standard, "ocean_s_coordinate") || contains(standard, "ocean_sigma") ||
           file.text_attribute(var, "formula_terms").has_value() || name == "depth" || name == "z" || name == "lev" ||
           name == "level" || name == "st_ocean" || name == "sw_ocean" || name == "depthu" || name == "depthv" ||
           name == "deptht" || name == "s_rho" || name == "s_w";
}

// Depths (positive down, metres) of a vertical coordinate variable; refuses
// parametric coordinates whose formula terms are missing.
std::vector<double> vertical_depths_m(const NetcdfFile& file, const std::string& var) {
    const std::string where = file.path() + ": vertical coordinate '" + var + "'";
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const auto formula_terms = file.text_attribute(var, "formula_terms");
    if (formula_terms || contains(standard, "ocean_s_coordinate") || contains(standard, "ocean_sigma")) {
        std::vector<std::string> missing;
        if (formula_terms) {
            const std::vector<std::string> words = split_words(*formula_terms);
            for (std::size_t i = 1; i < words.size(); i += 2) {
                if (!file.has_variable(words[i])) missing.push_back(words[i]);
            }
        }
        std::string message = where + " is a parametric (" + (standard.empty() ? "sigma" : standard) +
                              ") coordinate: layer depths cannot be established";
        if (!formula_terms) {
            message += " (no formula_terms attribute)";
        } else if (!missing.empty()) {
            message += ": formula_terms '" + *formula_terms + "' name variables missing from the file:";
            for (const std::string& name : missing) message += " " + name;
        } else {
            message += ": converting parametric levels to depths is not supported yet; subset the model to z levels";
        }
        throw InputError(message);
    }
    std::vector<double> values = read_scaled(file, var);
    for (double value : values) {
        if (!std::isfinite(value)) throw InputError(where + " has a missing or non-finite value");
    }
    const bool all_zero = std::all_of(values.begin(), values.end(), [](double d) { return d == 0.0; });
    const std::string units = trim_blanks(attribute_or_empty(file, var, "units"));
    double to_m = 1.0;
    if (units.empty() && all_zero) {
        to_m = 1.0;
    } else if (units.empty()) {
        throw InputError(where + " has no units; refusing to guess the depths");
    } else {
        std::string problem;
        const std::optional<UnitConversion> c = unit_conversion(units, "m", problem);
        if (!c || c->offset != 0.0) throw InputError(where + " has units '" + units + "', which are not a length (m expected): " + problem);
        to_m = c->factor;
    }
    const std::string positive = to_lower(attribute_or_empty(file, var, "positive"));
    bool positive_down;
    if (positive == "down") {
        positive_down = true;
    } else if (positive == "up") {
        positive_down = false;
    } else if (positive.empty() && (standard == "depth" || contains(to_lower(var), "depth") || to_lower(var) == "st_ocean") &&
               std::all_of(values.begin(), values.end(), [](double d) { return d >= 0.0; })) {
        positive_down = true;  // CF: standard_name depth is positive down
    } else {
        throw InputError(where + " has no 'positive' attribute; cannot tell whether depths increase up or down");
    }
    for (double& value : values) value = (positive_down ? value : -value) * to_m;
    return values;
}

double velocity_units_to_m_s(const NetcdfFile& file, const std::string& var) {
    const std::string units = trim_blanks(attribute_or_empty(file, var, "units"));
    if (units.empty()) {
        const std::string long_name = to_lower(attribute_or_empty(file, var, "long_name"));
        if (contains(long_name, "(m/s)") || contains(long_name, "m s-1") || contains(long_name, "[m/s]")) return 1.0;
        throw InputError(file.path() + ": " + var + " has no 'units' attribute (nor units in its long_name); refusing to guess");
    }
    std::string problem;
    const std::optional<UnitConversion> c = unit_conversion(units, "m/s", problem);
    if (!c || c->offset != 0.0) {
        throw InputError(file.path() + ": " + var + " has units '" + units + "', which are not a velocity (m s-1 expected): " + problem);
    }
    return c->factor;
}

std::vector<double> grid_x_angle_rad(const HorizontalGrid& grid) {
    std::vector<double> angle(grid.ny * grid.nx, 0.0);
    if (grid.nx < 2) return angle;
    for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
            // d(lon, lat)/di: centred inside; at the edges one-sided to second
            // order where three points allow ((-3 f0 + 4 f1 - f2) / 2).
            const double lon_i = grid.lon_at(j, i), lat_i = grid.lat_at(j, i);
            const auto lon = [&](std::size_t k) { return unwrap_longitude(grid.lon_at(j, k), lon_i); };
            double dlon, dlat;
            if (i > 0 && i + 1 < grid.nx) {
                dlon = lon(i + 1) - lon(i - 1), dlat = grid.lat_at(j, i + 1) - grid.lat_at(j, i - 1);
            } else if (grid.nx >= 3) {
                const std::size_t k1 = i == 0 ? 1 : i - 1, k2 = i == 0 ? 2 : i - 2;
                const double sign = i == 0 ? 1.0 : -1.0;
                dlon = sign * (-3.0 * lon_i + 4.0 * lon(k1) - lon(k2));
                dlat = sign * (-3.0 * lat_i + 4.0 * grid.lat_at(j, k1) - grid.lat_at(j, k2));
            } else {
                dlon = lon(1) - lon(0), dlat = grid.lat_at(j, 1) - grid.lat_at(j, 0);
            }
            angle[j * grid.nx + i] = std::atan2(dlat, dlon * std::cos(lat_i * kDegToRad));
        }
    }
    return angle;
}

// Finds the horizontal lon/lat for a variable whose last two dims are (y, x).
HorizontalGrid find_horizontal_grid(const NetcdfFile& file, const std::string& var,
                                    const std::vector<NetcdfDimension>& dims) {
    const NetcdfDimension& y_dim = dims[dims.size() - 2];
    const NetcdfDimension& x_dim = dims[dims.size() - 1];
    HorizontalGrid grid;
    grid.ny = y_dim.length;
    grid.nx = x_dim.length;
    // 1-D coordinate variables named like the dimensions.
    if (file.has_variable(x_dim.name) && file.has_variable(y_dim.name) && file.dimensions(x_dim.name).size() == 1 &&
        file.dimensions(y_dim.name).size() == 1 && is_longitude(file, x_dim.name) && is_latitude(file, y_dim.name)) {
        grid.curvilinear = false;
        grid.lon_variable = x_dim.name;
        grid.lat_variable = y_dim.name;
        grid.lon_deg = read_scaled(file, x_dim.name);
        grid.lat_deg = read_scaled(file, y_dim.name);
        return grid;
    }
    // 2-D auxiliary coordinates: first those the variable names, then any.
    std::vector<std::string> candidates = split_words(attribute_or_empty(file, var, "coordinates"));
    for (const std::string& name : file.variable_names()) candidates.push_back(name);
    const std::vector<NetcdfDimension> horizontal = {y_dim, x_dim};
    for (const std::string& name : candidates) {
        if (!file.has_variable(name) || !same_dims(file.dimensions(name), horizontal)) continue;
        if (grid.lon_variable.empty() && is_longitude(file, name)) grid.lon_variable = name;
        if (grid.lat_variable.empty() && is_latitude(file, name)) grid.lat_variable = name;
    }
    if (grid.lon_variable.empty() || grid.lat_variable.empty()) {
        // Projection x/y axes and a grid_mapping: every node placed by PROJ.
        const std::optional<std::string> mapping = grid_mapping_of(file, var);
        const std::optional<std::vector<double>> x_m = projection_coordinate_m(file, x_dim.name, 'x');
        const std::optional<std::vector<double>> y_m = projection_coordinate_m(file, y_dim.name, 'y');
        if (mapping && x_m && y_m) {
            const GridMapping projection(file, *mapping);
            HorizontalGrid projected = projected_grid(projection, *x_m, *y_m, file.path() + ": " + var);
            projected.lon_variable = "longitude by grid mapping '" + *mapping + "'";
            projected.lat_variable = "latitude by grid mapping '" + *mapping + "'";
            return projected;
        }
        const std::string missing = !mapping && x_m && y_m ? "its axes are projection coordinates but it names no grid_mapping"
                                                           : "a projected grid needs projection x/y axes and a grid_mapping";
        throw InputError(file.path() + ": " + var + ": cannot find its longitude and latitude (neither 1-D coordinate "
                         "variables '" + x_dim.name + "', '" + y_dim.name + "' nor 2-D coordinates on (" + y_dim.name +
                         ", " + x_dim.name + "); " + missing + ")");
    }
    grid.curvilinear = true;
    grid.lon_deg = read_scaled(file, grid.lon_variable);
    grid.lat_deg = read_scaled(file, grid.lat_variable);
    return grid;
}

}  // namespace glidepath
