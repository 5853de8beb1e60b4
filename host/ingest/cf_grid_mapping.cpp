#include "ingest/cf_grid_mapping.hpp"

#include <proj.h>

#include <cmath>
#include <cstdio>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "glidepath/units.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_units.hpp"

namespace glidepath {

namespace {

std::string number(double value) { return number_text(value, 12); }

std::string text_of_error(pj_ctx* context) { return proj_context_errno_string(context, proj_context_errno(context)); }

}  // namespace

std::string proj_string_from_cf(const NetcdfFile& file, const std::string& mapping) {
    const std::string where = file.path() + ": grid mapping '" + mapping + "'";
    const std::string name = to_lower(attribute_or_empty(file, mapping, "grid_mapping_name"));
    if (name.empty()) throw InputError(where + " has no grid_mapping_name (nor crs_wkt or a proj4 string)");
    const auto required = [&](const char* attribute) {
        const auto values = file.numeric_attribute(mapping, attribute);
        if (!values || values->empty()) throw InputError(where + " (" + name + ") has no '" + attribute + "' attribute");
        return (*values)[0];
    };
    const auto optional = [&](const char* attribute, double fallback) {
        const auto values = file.numeric_attribute(mapping, attribute);
        return values && !values->empty() ? (*values)[0] : fallback;
    };
    const auto parallels = [&](std::string& text) {
        const auto values = file.numeric_attribute(mapping, "standard_parallel");
        if (!values || values->empty()) throw InputError(where + " (" + name + ") has no 'standard_parallel' attribute");
        text += " +lat_1=" + number((*values)[0]) + " +lat_2=" + number(values->size() > 1 ? (*values)[1] : (*values)[0]);
    };
    std::string text;
    if (name == "polar_stereographic") {
        const double origin = required("latitude_of_projection_origin");
        if (std::fabs(std::fabs(origin) - 90.0) > 1e-9) {
            throw InputError(where + ": a polar_stereographic latitude_of_projection_origin must be +90 or -90, not " + number(origin));
        }
        double lon0 = optional("straight_vertical_longitude_from_pole", optional("longitude_of_projection_origin", std::nan("")));
        if (std::isnan(lon0)) {
            throw InputError(where + " (" + name + ") has neither 'straight_vertical_longitude_from_pole' nor "
                             "'longitude_of_projection_origin'");
        }
        text = "+proj=stere +lat_0=" + number(origin) + " +lon_0=" + number(lon0);
        const auto standard = file.numeric_attribute(mapping, "standard_parallel");
        if (standard && !standard->empty()) {
            text += " +lat_ts=" + number((*standard)[0]);
        } else {
            text += " +k_0=" + number(required("scale_factor_at_projection_origin"));
        }
    } else if (name == "stereographic") {
        text = "+proj=stere +lat_0=" + number(required("latitude_of_projection_origin")) +
               " +lon_0=" + number(required("longitude_of_projection_origin")) +
               " +k_0=" + number(optional("scale_factor_at_projection_origin", 1.0));
    } else if (name == "lambert_conformal_conic") {
        text = "+proj=lcc";
        parallels(text);
        text += " +lat_0=" + number(required("latitude_of_projection_origin")) +
                " +lon_0=" + number(required("longitude_of_central_meridian"));
    } else if (name == "albers_conical_equal_area") {
        text = "+proj=aea";
        parallels(text);
        text += " +lat_0=" + number(required("latitude_of_projection_origin")) +
                " +lon_0=" + number(required("longitude_of_central_meridian"));
    } else if (name == "transverse_mercator") {
        text = "+proj=tmerc +lat_0=" + number(required("latitude_of_projection_origin")) +
               " +lon_0=" + number(required("longitude_of_central_meridian")) +
               " +k_0=" + number(required("scale_factor_at_central_meridian"));
    } else if (name == "mercator") {
        text = "+proj=merc +lon_0=" + number(required("longitude_of_projection_origin"));
        const auto standard = file.numeric_attribute(mapping, "standard_parallel");
        if (standard && !standard->empty()) {
            text += " +lat_ts=" + number((*standard)[0]);
        } else {
            text += " +k_0=" + number(optional("scale_factor_at_projection_origin", 1.0));
        }
    } else if (name == "lambert_azimuthal_equal_area" || name == "azimuthal_equidistant") {
        text = std::string(name == "azimuthal_equidistant" ? "+proj=aeqd" : "+proj=laea") +
               " +lat_0=" + number(required("latitude_of_projection_origin")) +
               " +lon_0=" + number(required("longitude_of_projection_origin"));
    } else {
        throw InputError(where + ": grid_mapping_name '" + name +
                         "' is not supported (supported: polar_stereographic, stereographic, lambert_conformal_conic, "
                         "albers_conical_equal_area, transverse_mercator, mercator, lambert_azimuthal_equal_area, "
                         "azimuthal_equidistant; or give crs_wkt)");
    }
    text += " +x_0=" + number(optional("false_easting", 0.0)) + " +y_0=" + number(optional("false_northing", 0.0));
    const double radius = optional("earth_radius", std::nan(""));
    const double a = optional("semi_major_axis", std::nan(""));
    if (!std::isnan(radius)) {
        text += " +R=" + number(radius);
    } else if (!std::isnan(a)) {
        const double rf = optional("inverse_flattening", std::nan("")), b = optional("semi_minor_axis", std::nan(""));
        text += " +a=" + number(a);
        if (!std::isnan(rf)) {
            text += " +rf=" + number(rf);
        } else if (!std::isnan(b)) {
            text += " +b=" + number(b);
        } else {
            text += " +b=" + number(a);  // a sphere of that radius
        }
    } else {
        text += " +ellps=WGS84";
    }
    return text + " +units=m +no_defs";
}

GridMapping::GridMapping(const NetcdfFile& file, const std::string& mapping) {
    const std::string where = file.path() + ": grid mapping '" + mapping + "'";
    std::string crs_text;
    for (const char* attribute : {"crs_wkt", "spatial_ref"}) {
        if (auto wkt = file.text_attribute(mapping, attribute); wkt && !trim_blanks(*wkt).empty()) {
            crs_text = *wkt;
            definition_ = std::string(attribute) + " of " + mapping;
            break;
        }
    }
    for (const char* attribute : {"proj4", "proj4text", "proj4_params", "proj_params", "proj4_string"}) {
        if (!crs_text.empty()) break;
        if (auto text = file.text_attribute(mapping, attribute); text && !trim_blanks(*text).empty()) {
            crs_text = definition_ = trim_blanks(*text);
        }
    }
    if (crs_text.empty()) crs_text = definition_ = proj_string_from_cf(file, mapping);
    if (crs_text[0] == '+' && crs_text.find("+type=crs") == std::string::npos) crs_text += " +type=crs";

    context_ = proj_context_create();
    PJ* crs = proj_create(context_, crs_text.c_str());
    const auto fail = [&](const std::string& why) {
        if (crs) proj_destroy(crs);
        proj_context_destroy(context_);
        context_ = nullptr;
        throw InputError(where + ": PROJ cannot use '" + definition_ + "': " + why);
    };
    if (!crs) fail(text_of_error(context_));
    if (proj_get_type(crs) != PJ_TYPE_PROJECTED_CRS) fail("it is not a projected coordinate reference system");
    if (PJ* axes = proj_crs_get_coordinate_system(context_, crs)) {
        double factor = 1.0;
        if (proj_cs_get_axis_info(context_, axes, 0, nullptr, nullptr, nullptr, &factor, nullptr, nullptr, nullptr) && factor > 0.0) {
            unit_m_ = factor;
        }
        proj_destroy(axes);
    }
    PJ* geographic = proj_crs_get_geodetic_crs(context_, crs);
    PJ* raw = geographic ? proj_create_crs_to_crs_from_pj(context_, geographic, crs, nullptr, nullptr) : nullptr;
    if (geographic) proj_destroy(geographic);
    if (!raw) fail(text_of_error(context_));
    transform_ = proj_normalize_for_visualization(context_, raw);  // (lon, lat) in, (easting, northing) out
    proj_destroy(raw);
    proj_destroy(crs);
    if (!transform_) fail(text_of_error(context_));
}

GridMapping::~GridMapping() {
    if (transform_) proj_destroy(transform_);
    if (context_) proj_context_destroy(context_);
}

void GridMapping::to_geographic(double x_m, double y_m, double& lat_deg, double& lon_deg) const {
    const PJ_COORD out = proj_trans(transform_, PJ_INV, proj_coord(x_m / unit_m_, y_m / unit_m_, 0.0, 0.0));
    const bool ok = std::isfinite(out.xy.x) && std::isfinite(out.xy.y) && out.xy.x != HUGE_VAL;
    lon_deg = ok ? out.xy.x : std::nan("");
    lat_deg = ok ? out.xy.y : std::nan("");
}

void GridMapping::to_plane(double lat_deg, double lon_deg, double& x_m, double& y_m) const {
    const PJ_COORD out = proj_trans(transform_, PJ_FWD, proj_coord(lon_deg, lat_deg, 0.0, 0.0));
    x_m = out.xy.x * unit_m_;
    y_m = out.xy.y * unit_m_;
}

double GridMapping::grid_x_angle_rad(double lat_deg, double lon_deg) const {
    constexpr double kStepDeg = 1e-5;
    double x0, y0, xe, ye, xn, yn;
    // Steps toward the equator near a pole, so that north stays defined.
    const double north_step = lat_deg > 89.0 ? -kStepDeg : kStepDeg;
    to_plane(lat_deg, lon_deg, x0, y0);
    to_plane(lat_deg, lon_deg + kStepDeg, xe, ye);
    to_plane(lat_deg + north_step, lon_deg, xn, yn);
    const double east_length = std::hypot(xe - x0, ye - y0), north_length = std::hypot(xn - x0, yn - y0);
    // Grid x's components along the plane images of east and north.
    const double along_east = (xe - x0) / east_length;
    const double along_north = (north_step > 0 ? 1.0 : -1.0) * (xn - x0) / north_length;
    return std::atan2(along_north, along_east);
}

std::optional<std::string> grid_mapping_of(const NetcdfFile& file, const std::string& var) {
    const std::vector<std::string> words = split_words(attribute_or_empty(file, var, "grid_mapping"));
    if (words.empty()) return std::nullopt;
    std::string name = words[0];
    if (!name.empty() && name.back() == ':') name.pop_back();
    if (!file.has_variable(name)) {
        throw InputError(file.path() + ": " + var + ": its grid_mapping '" + name + "' is not a variable of the file");
    }
    if (to_lower(attribute_or_empty(file, name, "grid_mapping_name")) == "latitude_longitude") return std::nullopt;
    return name;
}

std::optional<std::vector<double>> projection_coordinate_m(const NetcdfFile& file, const std::string& var, char axis) {
    if (!file.has_variable(var) || file.dimensions(var).size() != 1) return std::nullopt;
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string axis_attribute = to_lower(attribute_or_empty(file, var, "axis"));
    const std::string wanted = std::string("projection_") + axis + "_coordinate";
    const std::string units = trim_blanks(attribute_or_empty(file, var, "units"));
    if (standard != wanted && axis_attribute != std::string(1, axis)) return std::nullopt;
    std::string problem;
    const std::optional<UnitConversion> c = unit_conversion(units.empty() ? "m" : units, "m", problem);
    if (!c || c->offset != 0.0) {
        throw InputError(file.path() + ": " + var + ": projection coordinate units '" + units + "' are not a length: " + problem);
    }
    std::vector<double> values = read_scaled(file, var);
    for (double& value : values) {
        if (!std::isfinite(value)) throw InputError(file.path() + ": " + var + ": a projection coordinate is missing or NaN");
        value *= c->factor;
    }
    return values;
}

HorizontalGrid projected_grid(const GridMapping& mapping, const std::vector<double>& x_m, const std::vector<double>& y_m,
                              const std::string& where) {
    HorizontalGrid grid;
    grid.curvilinear = true;
    grid.ny = y_m.size();
    grid.nx = x_m.size();
    grid.lon_deg.resize(grid.ny * grid.nx);
    grid.lat_deg.resize(grid.ny * grid.nx);
    for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) {
            double lat, lon;
            mapping.to_geographic(x_m[i], y_m[j], lat, lon);
            if (!std::isfinite(lat) || !std::isfinite(lon)) {
                throw InputError(where + ": node (" + number(x_m[i]) + ", " + number(y_m[j]) + ") m has no longitude and latitude by '" +
                                 mapping.definition() + "'");
            }
            grid.lon_deg[j * grid.nx + i] = lon;
            grid.lat_deg[j * grid.nx + i] = lat;
        }
    }
    return grid;
}

std::vector<double> mapping_x_angle_rad(const GridMapping& mapping, const HorizontalGrid& grid) {
    std::vector<double> angle(grid.ny * grid.nx);
    for (std::size_t j = 0; j < grid.ny; ++j) {
        for (std::size_t i = 0; i < grid.nx; ++i) angle[j * grid.nx + i] = mapping.grid_x_angle_rad(grid.lat_at(j, i), grid.lon_at(j, i));
    }
    return angle;
}

}  // namespace glidepath
