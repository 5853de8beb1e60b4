#include "ingest/forecast_source.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "ingest/cf_time.hpp"
#include "common/input_error.hpp"
#include "ingest/unstructured_mesh.hpp"
#include "common/text_helpers.hpp"
#include "common/utc_time.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_grid_mapping.hpp"
#include "ingest/forecast_aggregation.hpp"
#include "ingest/fvcom_mesh.hpp"
#include "ingest/roms_staggered_grid.hpp"
#include "ingest/terrain_following_levels.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

namespace {



// What role a candidate velocity variable plays, best first.
enum class Component { u, v };

struct Candidate {
    const NetcdfFile* file = nullptr;
    std::string name;
    int rank = 99;               // lower is better
    bool says_east_north = false;  // standard_name/name/long_name say eastward/northward
};

// Classifies a variable as a u or v candidate, returning its rank (99 = no).
int candidate_rank(const NetcdfFile& file, const std::string& var, Component component, bool& east_north) {
    const std::string standard = to_lower(attribute_or_empty(file, var, "standard_name"));
    const std::string long_name = to_lower(attribute_or_empty(file, var, "long_name"));
    const std::string name = to_lower(var);
    const char* geo = component == Component::u ? "eastward" : "northward";
    const char* axis = component == Component::u ? "x" : "y";
    east_north = false;
    if (contains(standard, geo) && contains(standard, "sea_water_velocity")) {
        east_north = true;
        return contains(standard, "barotropic") || contains(standard, "tide") ? 2 : 1;
    }
    if (contains(standard, std::string("sea_water_") + axis + "_velocity") ||
        contains(standard, std::string(axis) + "_sea_water_velocity") ||
        contains(standard, std::string("sea_water_surface_") + axis + "_velocity")) {
        return 3;
    }
    if (!standard.empty()) return 99;  // some other quantity
    struct Common { const char* u; const char* v; bool east_north; };
    static const Common kCommon[] = {{"uo", "vo", true}, {"water_u", "water_v", true},
                                     {"u_eastward", "v_northward", true}, {"u", "v", false}};
    for (std::size_t i = 0; i < sizeof kCommon / sizeof kCommon[0]; ++i) {
        if (name == (component == Component::u ? kCommon[i].u : kCommon[i].v)) {
            east_north = kCommon[i].east_north || contains(long_name, geo);
            return 4 + static_cast<int>(i);
        }
    }
    return 99;
}

// An ensemble's member dimension: its coordinate has CF standard_name
// "realization", or it is named as ensembles name it.
bool is_realization_dimension(const NetcdfFile& file, const std::string& dim_name) {
    if (file.has_variable(dim_name) && file.text_attribute(dim_name, "standard_name").value_or("") == "realization") return true;
    const std::string name = to_lower(dim_name);
    return name == "realization" || name == "member" || name == "members" || name == "ensemble" || name == "ens" ||
           name == "ensemble_member";
}

// Chooses the member `realization` of `var` (as asked, or the only one).
void choose_realization(GriddedVariable& var, const std::optional<std::size_t>& realization) {
    if (var.realization_dim < 0) {
        if (realization) {
            throw InputError(var.where() + ": has no realization (ensemble member) dimension, so --realization " +
                             std::to_string(*realization) + " cannot be chosen");
        }
        return;
    }
    const NetcdfDimension& dim = var.dims[static_cast<std::size_t>(var.realization_dim)];
    if (!realization && dim.length > 1) {
        throw InputError(var.where() + ": has a realization dimension '" + dim.name + "' of " + std::to_string(dim.length) +
                         " ensemble members: choose one with --realization K (0 to " + std::to_string(dim.length - 1) + ")");
    }
    const std::size_t index = realization.value_or(0);
    if (index >= dim.length) {
        throw InputError("--realization " + std::to_string(index) + ": " + var.where() + " has " +
                         std::to_string(dim.length) + " members (0 to " + std::to_string(dim.length - 1) + ")");
    }
    var.realization_index = index;
}

// Fills the dimension roles, grid, packing and validity of a gridded variable.
GriddedVariable describe_variable(const NetcdfFile& file, const std::string& var, bool is_velocity) {
    GriddedVariable gridded;
    gridded.file = &file;
    gridded.name = var;
    gridded.dims = file.dimensions(var);
    if (gridded.dims.size() < 2) throw InputError(gridded.where() + ": needs at least two horizontal dimensions");
    if (gridded.dims.size() > 5) throw InputError(gridded.where() + ": more than five dimensions is not supported");
    for (std::size_t d = 0; d + 2 < gridded.dims.size(); ++d) {
        const std::string& dim_name = gridded.dims[d].name;
        const bool has_coordinate = file.has_variable(dim_name) && file.dimensions(dim_name).size() == 1;
        if (is_realization_dimension(file, dim_name)) {
            if (gridded.realization_dim >= 0) throw InputError(gridded.where() + ": two realization dimensions");
            gridded.realization_dim = static_cast<int>(d);
        } else if (has_coordinate && is_time_coordinate(file, dim_name)) {
            gridded.time_dim = static_cast<int>(d);
        } else if (has_coordinate && is_vertical_coordinate(file, dim_name)) {
            gridded.depth_dim = static_cast<int>(d);
        } else if (gridded.dims[d].length == 1 && !has_coordinate) {
            continue;  // a degenerate dimension without meaning
        } else if (!has_coordinate && (to_lower(dim_name) == "time" || to_lower(dim_name) == "ocean_time")) {
            throw InputError(gridded.where() + ": time dimension '" + dim_name + "' has no coordinate variable");
        } else {
            throw InputError(gridded.where() + ": dimension '" + dim_name +
                             "' is neither a time nor a vertical coordinate (no coordinate variable says which)");
        }
    }
    const std::size_t y_index = gridded.dims.size() - 2;
    for (std::size_t d : {y_index, y_index + 1}) {
        const std::string& dim_name = gridded.dims[d].name;
        if (file.has_variable(dim_name) && file.dimensions(dim_name).size() == 1 &&
            (is_time_coordinate(file, dim_name) || is_vertical_coordinate(file, dim_name)) &&
            !is_longitude(file, dim_name) && !is_latitude(file, dim_name)) {
            throw InputError(gridded.where() + ": its last two dimensions must be horizontal (y, x), but '" + dim_name +
                             "' is a time or vertical coordinate");
        }
        if (gridded.dims[d].length == 0) throw InputError(gridded.where() + ": dimension '" + dim_name + "' has zero length");
    }
    gridded.grid = find_horizontal_grid(file, var, gridded.dims);
    if (gridded.grid.curvilinear && holds_no_positions(gridded.grid)) {
        // A ROMS subset that zeroed lon_u/lat_u: placed from the RHO grid.
        std::string note;
        gridded.grid = roms_grid_from_rho(file, var, gridded.dims, gridded.grid, note);
        gridded.notes.push_back(note);
    }
    for (double value : gridded.grid.lat_deg) {
        if (!std::isfinite(value) || std::fabs(value) > 90.0) {
            throw InputError(file.path() + ": " + gridded.grid.lat_variable + ": latitude missing, NaN or beyond 90 degrees");
        }
    }
    for (double value : gridded.grid.lon_deg) {
        if (!std::isfinite(value)) throw InputError(file.path() + ": " + gridded.grid.lon_variable + ": longitude missing or NaN");
    }

    gridded.scale_factor = file.numeric_attribute(var, "scale_factor").value_or(std::vector<double>{1.0})[0];
    gridded.add_offset = file.numeric_attribute(var, "add_offset").value_or(std::vector<double>{0.0})[0];
    if (auto fill = file.numeric_attribute(var, "_FillValue")) {
        gridded.fill_raw.insert(gridded.fill_raw.end(), fill->begin(), fill->end());
    } else {
        // netCDF's default fills apply when a variable declares none.
        gridded.fill_raw.push_back(NC_FILL_FLOAT);
        gridded.fill_raw.push_back(NC_FILL_DOUBLE);
        gridded.fill_raw.push_back(NC_FILL_SHORT);
    }
    if (auto missing = file.numeric_attribute(var, "missing_value")) {
        gridded.fill_raw.insert(gridded.fill_raw.end(), missing->begin(), missing->end());
    }
    if (auto range = file.numeric_attribute(var, "valid_range"); range && range->size() == 2) {
        gridded.valid_min_raw = (*range)[0];
        gridded.valid_max_raw = (*range)[1];
    }
    if (auto vmin = file.numeric_attribute(var, "valid_min")) gridded.valid_min_raw = (*vmin)[0];
    if (auto vmax = file.numeric_attribute(var, "valid_max")) gridded.valid_max_raw = (*vmax)[0];
    // valid_min/max are in packed units for packed data; CMEMS writes them in
    // physical units for unpacked floats, where both readings coincide.
    if (is_velocity) gridded.to_si = velocity_units_to_m_s(file, var);

    const std::vector<NetcdfDimension> horizontal = {gridded.dims[y_index], gridded.dims[y_index + 1]};
    for (const std::string& name : file.variable_names()) {
        if (to_lower(name).rfind("mask", 0) == 0 && same_dims(file.dimensions(name), horizontal)) {
            gridded.mask_variable = name;
            gridded.mask_scale = file.numeric_attribute(name, "scale_factor").value_or(std::vector<double>{1.0})[0];
            gridded.mask_offset = file.numeric_attribute(name, "add_offset").value_or(std::vector<double>{0.0})[0];
            break;
        }
    }
    return gridded;
}

std::vector<double> time_axis_utc(const GriddedVariable& var) {
    if (var.time_dim < 0) {
        throw InputError(var.where() + ": has no time dimension; a forecast needs a time coordinate");
    }
    const std::string& name = var.dims[static_cast<std::size_t>(var.time_dim)].name;
    const std::string where = var.file->path() + ": time coordinate '" + name + "'";
    const auto units = var.file->text_attribute(name, "units");
    if (!units) throw InputError(where + " has no units; its epoch is unknown, refusing to guess");
    const CfTimeAxis axis(*units, var.file->text_attribute(name, "calendar").value_or(""), where);
    std::vector<double> times;
    for (double value : var.file->read_all(name)) {
        if (!std::isfinite(value)) throw InputError(where + " has a missing or NaN value");
        times.push_back(axis.to_utc_seconds(value));
    }
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (!(times[i] > times[i - 1])) {
            throw InputError(where + ": times are not strictly increasing (step " + std::to_string(i) +
                             (times[i] == times[i - 1] ? " duplicates the previous time)" : " goes backwards)"));
        }
    }
    if (times.empty()) throw InputError(where + " is empty");
    return times;
}

std::vector<double> depth_axis_m(GriddedVariable& var, const std::vector<double>& fixed_depths_m, std::vector<std::string>& notes) {
    const std::string depth_name = var.depth_dim >= 0 ? var.dims[static_cast<std::size_t>(var.depth_dim)].name : "";
    const bool parametric = !depth_name.empty() && is_parametric_vertical(*var.file, depth_name);
    if (!fixed_depths_m.empty() && !parametric) {
        throw InputError("--levels: " + var.where() + " is not on terrain-following (s-coordinate) levels" +
                         (depth_name.empty() ? std::string() : " ('" + depth_name + "' gives its depths)") +
                         "; --levels applies to those only (use --depth to select among z levels)");
    }
    if (parametric) {
        var.terrain_following = establish_terrain_following(*var.file, depth_name, var, fixed_depths_m);
        notes.push_back(var.where() + ": " + var.terrain_following->description());
        return var.terrain_following->depths_m;
    }
    if (var.depth_dim >= 0) {
        const std::string& name = depth_name;
        std::vector<double> depths = vertical_depths_m(*var.file, name);
        for (std::size_t i = 1; i < depths.size(); ++i) {
            if (!(depths[i] > depths[i - 1])) {
                throw InputError(var.file->path() + ": vertical coordinate '" + name +
                                 "' is not strictly monotonic downwards");
            }
        }
        return depths;
    }
    // A scalar vertical coordinate named by `coordinates`.
    for (const std::string& name : split_words(attribute_or_empty(*var.file, var.name, "coordinates"))) {
        if (var.file->has_variable(name) && var.file->dimensions(name).empty() &&
            is_vertical_coordinate(*var.file, name)) {
            return vertical_depths_m(*var.file, name);
        }
    }
    notes.push_back(var.where() + ": no vertical coordinate; taken as a single surface layer (0 m)");
    return {0.0};
}

std::vector<Candidate> find_candidates(const std::vector<const NetcdfFile*>& files, Component component,
                                       const std::string& explicit_name) {
    std::vector<Candidate> found;
    for (const NetcdfFile* file : files) {
        for (const std::string& name : file->variable_names()) {
            Candidate candidate;
            candidate.file = file;
            candidate.name = name;
            if (!explicit_name.empty()) {
                if (name != explicit_name) continue;
                int unused_rank = candidate_rank(*file, name, component, candidate.says_east_north);
                (void)unused_rank;
                candidate.rank = 0;
            } else {
                candidate.rank = candidate_rank(*file, name, component, candidate.says_east_north);
                if (candidate.rank >= 99 || file->dimensions(name).size() < 2) continue;
            }
            found.push_back(candidate);
        }
    }
    std::stable_sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
        if (a.rank != b.rank) return a.rank < b.rank;
        return a.file->dimensions(a.name).size() > b.file->dimensions(b.name).size();
    });
    return found;
}

}  // namespace

std::vector<double> GriddedVariable::read_slab(std::size_t time_index, std::size_t depth_index,
                                               const GridWindow& window) const {
    if (computed) {  // derived in memory: its window
        std::vector<double> values;
        values.reserve(window.ny() * window.nx());
        for (std::size_t j = window.j0; j < window.j1; ++j) {
            for (std::size_t k = 0; k < window.nx(); ++k) values.push_back((*computed)[j * grid.nx + window.column(k)]);
        }
        return values;
    }
    if (!time_parts.empty()) {  // one of several files along time
        const auto& [part, local_index] = time_steps.at(time_index);
        return time_parts[part].read_slab(local_index, depth_index, window);
    }
    if (terrain_following) return read_at_fixed_depth(*this, *terrain_following, time_index, depth_index, window);
    if (fvcom) return read_fvcom_at_fixed_depth(*this, *fvcom, time_index, depth_index, window);
    return read_source_level(time_index, depth_index, window);
}

double GriddedVariable::bytes_per_point() const {
    const double per_level = mask_variable.empty() ? 8.0 : 16.0;
    if (!terrain_following) return per_level;
    // Every s-level of the window and its depths are held at once.
    return per_level + 16.0 * static_cast<double>(dims[static_cast<std::size_t>(depth_dim)].length) + 8.0;
}

std::vector<double> GriddedVariable::read_source_level(std::size_t time_index, std::size_t depth_index,
                                                       const GridWindow& window) const {
    std::vector<std::size_t> start(dims.size(), 0), count(dims.size(), 1);
    if (time_dim >= 0) start[static_cast<std::size_t>(time_dim)] = time_index;
    if (depth_dim >= 0) start[static_cast<std::size_t>(depth_dim)] = depth_index;
    if (realization_dim >= 0) start[static_cast<std::size_t>(realization_dim)] = realization_index;
    start[dims.size() - 2] = window.j0;
    count[dims.size() - 2] = window.ny();
    // A window across the axis' seam is read as its two parts, side by side.
    const auto read_columns = [&](const std::string& variable, std::vector<std::size_t> first, std::vector<std::size_t> size) {
        const std::size_t x = first.size() - 1;
        if (!window.wraps) {
            first[x] = window.i0;
            size[x] = window.nx();
            return file->read(variable, first, size);
        }
        first[x] = window.i0;
        size[x] = window.grid_nx - window.i0;
        const std::vector<double> east_part = file->read(variable, first, size);
        first[x] = 0;
        size[x] = window.i1;
        const std::vector<double> west_part = file->read(variable, first, size);
        const std::size_t a = window.grid_nx - window.i0, b = window.i1, rows = window.ny();
        std::vector<double> joined(rows * (a + b));
        for (std::size_t j = 0; j < rows; ++j) {
            std::copy(east_part.begin() + static_cast<std::ptrdiff_t>(j * a), east_part.begin() + static_cast<std::ptrdiff_t>((j + 1) * a),
                      joined.begin() + static_cast<std::ptrdiff_t>(j * (a + b)));
            std::copy(west_part.begin() + static_cast<std::ptrdiff_t>(j * b), west_part.begin() + static_cast<std::ptrdiff_t>((j + 1) * b),
                      joined.begin() + static_cast<std::ptrdiff_t>(j * (a + b) + a));
        }
        return joined;
    };
    std::vector<double> values = read_columns(name, start, count);
    std::vector<double> mask;
    if (!mask_variable.empty()) mask = read_columns(mask_variable, {window.j0, 0}, {window.ny(), 0});
    for (std::size_t k = 0; k < values.size(); ++k) {
        double& value = values[k];
        bool invalid = !std::isfinite(value);
        for (double fill : fill_raw) invalid = invalid || value == fill || (std::isnan(fill) && std::isnan(value));
        if (valid_min_raw && value < *valid_min_raw) invalid = true;
        if (valid_max_raw && value > *valid_max_raw) invalid = true;
        if (!mask.empty() && !(mask[k] * mask_scale + mask_offset > 0.5)) invalid = true;  // mask 0 = land
        value = invalid ? std::nan("") : (value * scale_factor + add_offset) * to_si;
    }
    return values;
}

// The velocity pair in `files`, its axes and orientation, into `source`.
void establish_pair(ForecastSource& source, const std::vector<const NetcdfFile*>& files, const ForecastOpenOptions& options) {
    const std::vector<Candidate> us = find_candidates(files, Component::u, options.u_name);
    const std::vector<Candidate> vs = find_candidates(files, Component::v, options.v_name);
    std::string files_list;
    for (const NetcdfFile* file : files) files_list += (files_list.empty() ? "" : ", ") + file->path();
    if (us.empty() || vs.empty()) {
        const std::string which = us.empty() ? (options.u_name.empty() ? "eastward (u)" : "'" + options.u_name + "'")
                                             : (options.v_name.empty() ? "northward (v)" : "'" + options.v_name + "'");
        throw InputError(files_list + ": no " + which +
                         " velocity variable found (looked for CF standard_name eastward/northward_sea_water_velocity, "
                         "sea_water_x/y_velocity, then uo/vo, water_u/water_v, u_eastward/v_northward, u/v; name them "
                         "with --u and --v)");
    }
    // Pair the best u with the best v of the same rank family.
    const Candidate& u = us.front();
    const Candidate* v_match = &vs.front();
    for (const Candidate& candidate : vs) {
        if (candidate.rank == u.rank) {
            v_match = &candidate;
            break;
        }
    }
    source.u = describe_variable(*u.file, u.name, true);
    source.v = describe_variable(*v_match->file, v_match->name, true);
    choose_realization(source.u, options.realization);
    choose_realization(source.v, options.realization);

    // Axes: taken from u, and v must agree.
    source.times_utc_s = time_axis_utc(source.u);
    const std::vector<double> v_times = time_axis_utc(source.v);
    if (v_times != source.times_utc_s) {
        throw InputError(source.v.where() + ": time axis differs from that of " + source.u.where());
    }
    source.notes.insert(source.notes.end(), source.u.notes.begin(), source.u.notes.end());
    source.notes.insert(source.notes.end(), source.v.notes.begin(), source.v.notes.end());
    source.depths_m = depth_axis_m(source.u, options.fixed_depths_m, source.notes);
    std::vector<std::string> v_notes;
    if (depth_axis_m(source.v, options.fixed_depths_m, v_notes) != source.depths_m) {
        throw InputError(source.v.where() + ": depth levels differ from those of " + source.u.where());
    }

    // Orientation.
    const bool u_east = u.says_east_north;
    const bool v_north = v_match->says_east_north;
    if (u_east && v_north) {
        source.grid_relative = false;
    } else if (!source.u.grid.curvilinear && !source.v.grid.curvilinear) {
        source.grid_relative = false;
        source.notes.push_back(source.u.where() + " and " + source.v.name +
                               " are grid-relative on a rectilinear lon/lat grid (1-D '" + source.u.grid.lon_variable +
                               "', '" + source.u.grid.lat_variable + "'), so grid x is east and grid y is north");
    } else {
        source.grid_relative = true;
        for (const NetcdfFile* file : files) {
            for (const std::string& name : file->variable_names()) {
                const std::string standard = to_lower(attribute_or_empty(*file, name, "standard_name"));
                if ((to_lower(name) == "angle" || contains(standard, "angle_of_rotation")) && file->dimensions(name).size() == 2) {
                    GriddedVariable angle = describe_variable(*file, name, false);
                    const std::string units = to_lower(attribute_or_empty(*file, name, "units"));
                    if (units == "degrees" || units == "degree") {
                        angle.to_si = kDegToRad;
                    } else if (units != "radians" && units != "radian" && !units.empty()) {
                        throw InputError(angle.where() + ": grid angle units '" + units + "' are neither radians nor degrees");
                    }
                    angle.mask_variable.clear();
                    source.angle = std::move(angle);
                    break;
                }
            }
            if (source.angle) break;
        }
        const std::optional<std::string> mapping = grid_mapping_of(*source.u.file, source.u.name);
        if (!source.angle && mapping) {
            // No 'angle' variable: the rotation of the grid's projection.
            const GridMapping projection(*source.u.file, *mapping);
            GriddedVariable derived;
            derived.file = source.u.file;
            derived.name = "grid angle of grid mapping '" + *mapping + "' (" + projection.definition() + ")";
            derived.grid = source.u.grid;
            derived.computed = std::make_shared<const std::vector<double>>(mapping_x_angle_rad(projection, source.u.grid));
            source.angle = std::move(derived);
        }
        if (!source.angle) {
            // Neither: the rotation from the grid lines of the 2-D lon/lat
            // themselves (the grid is curvilinear here).
            GriddedVariable derived;
            derived.file = source.u.file;
            derived.name = "grid angle derived from " + source.u.grid.lon_variable + "/" + source.u.grid.lat_variable;
            derived.grid = source.u.grid;
            derived.computed = std::make_shared<const std::vector<double>>(grid_x_angle_rad(source.u.grid));
            source.angle = std::move(derived);
        }
        source.notes.push_back(source.u.where() + ", " + source.v.name + ": grid-relative, rotated to east/north by '" +
                               source.angle->name + "'");
    }
}

ForecastSource open_forecast(const std::vector<std::string>& paths, const ForecastOpenOptions& options) {
    if (paths.empty()) throw InputError("no forecast file given");
    if (options.u_name.empty() != options.v_name.empty()) {
        throw InputError("--u and --v must be given together (got only one of them)");
    }
    ForecastSource source;
    for (const std::string& path : paths) {
        source.files.push_back(std::make_unique<NetcdfFile>(path));
        const NetcdfFile& file = *source.files.back();
        if (is_fvcom_mesh(file) && paths.size() == 1) {
            if (!options.u_name.empty() && (options.u_name != "u" || options.v_name != "v")) {
                throw InputError(path + ": an FVCOM mesh's velocities are u and v; --u and --v cannot choose others");
            }
            if (options.realization) throw InputError(path + ": an FVCOM mesh has no realization dimension");
            open_fvcom_forecast(source, file, options.fixed_depths_m);
            source.times_utc_s = fvcom_integer_times_utc_s(file);
            if (source.times_utc_s.empty()) {
                source.times_utc_s = time_axis_utc(source.u);
            } else if (source.times_utc_s.size() != source.u.dims[0].length) {
                throw InputError(path + ": Itime has " + std::to_string(source.times_utc_s.size()) + " steps, u " +
                                 std::to_string(source.u.dims[0].length));
            } else {
                source.notes.push_back(path + ": times from the integer Itime/Itime2 (the float 'time' is good to minutes)");
            }
            return source;
        }
        if (const std::optional<std::string> mesh = unstructured_mesh(file)) {
            throw InputError(path + ": " + *mesh + (is_fvcom_mesh(file) ? ". An FVCOM forecast is converted from one file, "
                                                                         "not aggregated from several"
                                                                       : ". glidepath converts structured grids and FVCOM "
                                                                         "meshes; interpolate the forecast to a "
                                                                         "longitude/latitude grid first"));
        }
    }
    std::vector<const NetcdfFile*> all;
    for (const auto& file : source.files) all.push_back(file.get());
    // Several files each holding both components: one forecast split in time.
    bool each_holds_both = paths.size() > 1;
    for (const NetcdfFile* file : all) {
        each_holds_both = each_holds_both && !find_candidates({file}, Component::u, options.u_name).empty() &&
                          !find_candidates({file}, Component::v, options.v_name).empty();
    }
    if (each_holds_both) {
        aggregate_in_time(source, options);
    } else {
        establish_pair(source, all, options);  // one file, or u and v in files of their own
    }
    return source;
}

}  // namespace glidepath
