#include "ingest/terrain_following_levels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "ingest/cf_coordinates.hpp"

namespace glidepath {

namespace {

// The formula_terms attribute as term -> variable ("s: s_rho C: Cs_r").
std::map<std::string, std::string> formula_term_map(const std::string& text) {
    std::map<std::string, std::string> terms;
    const std::vector<std::string> words = split_words(text);
    for (std::size_t i = 0; i + 1 < words.size(); i += 2) {
        std::string term = words[i];
        if (!term.empty() && term.back() == ':') term.pop_back();
        terms[term] = words[i + 1];
    }
    return terms;
}

// A scalar or 1-D variable's first value (scaled), or NaN.
double scalar_value(const NetcdfFile& file, const std::string& var) {
    const std::vector<double> values = read_scaled(file, var);
    return values.empty() ? std::nan("") : values[0];
}

std::string number(double value) { return number_text(value); }

}  // namespace

double TerrainStretching::level_height_m(std::size_t k, double h_m, double zeta_m) const {
    if (transform == TerrainTransform::g1) {
        const double s0 = critical_depth_m * s[k] + (h_m - critical_depth_m) * c[k];
        return s0 + zeta_m * (1.0 + s0 / h_m);
    }
    const double s0 = (critical_depth_m * s[k] + h_m * c[k]) / (critical_depth_m + h_m);
    return zeta_m + (zeta_m + h_m) * s0;
}

double column_value_at_depth(const double* depths_m, const double* values, std::size_t levels, double seabed_m, double depth_m) {
    if (levels == 0 || !(depth_m <= seabed_m)) return std::nan("");
    if (depth_m <= depths_m[0]) return values[0];
    for (std::size_t k = 1; k < levels; ++k) {
        if (depth_m <= depths_m[k]) {
            const double span = depths_m[k] - depths_m[k - 1];
            const double t = span > 0.0 ? (depth_m - depths_m[k - 1]) / span : 0.0;
            return values[k - 1] + t * (values[k] - values[k - 1]);  // NaN in, NaN out
        }
    }
    return values[levels - 1];
}

std::vector<double> standard_depth_levels_m(double deepest_m) {
    std::vector<double> levels;
    double depth = 0.0;
    while (true) {
        levels.push_back(depth);
        if (depth >= deepest_m) break;
        if (depth < 30.0) {
            depth += 5.0;
        } else if (depth < 60.0) {
            depth += 10.0;
        } else if (depth < 100.0) {
            depth = depth < 75.0 ? 75.0 : 100.0;
        } else if (depth < 150.0) {
            depth += 25.0;
        } else if (depth < 300.0) {
            depth += 50.0;
        } else if (depth < 1500.0) {
            depth += 100.0;
        } else if (depth < 2000.0) {
            depth += 250.0;
        } else {
            depth += 500.0;
        }
    }
    return levels;
}

bool is_parametric_vertical(const NetcdfFile& file, const std::string& coordinate) {
    const std::string standard = to_lower(attribute_or_empty(file, coordinate, "standard_name"));
    return file.text_attribute(coordinate, "formula_terms").has_value() || contains(standard, "ocean_s_coordinate") ||
           contains(standard, "ocean_sigma") || contains(standard, "ocean_double_sigma");
}

std::string TerrainFollowingLevels::description() const {
    std::string text = "'" + coordinate + "': " + std::to_string(stretching.s.size()) + " terrain-following levels (" +
                       standard_name + ", hc " + number(stretching.critical_depth_m) + " m) from '" + seabed_variable + "' and '" +
                       (surface_variable.empty() ? std::string("no free surface (taken as 0)") : surface_variable) +
                       "', interpolated in each column to " + std::to_string(depths_m.size()) +
                       " depths below the moving surface:";
    for (double d : depths_m) text += " " + number(d);
    return text + " m";
}

namespace {

// The coordinate's formula_terms, each looked up by its key (a missing one refused, naming the coordinate's form).
struct FormulaTerms {
    const std::map<std::string, std::string>& terms;
    const std::string& formula;
    const std::string& label;
    const std::string& refused;
    const std::string& operator()(const char* key) const {
        const auto found = terms.find(key);
        if (found == terms.end()) {
            throw InputError(refused + ": formula_terms '" + formula + "' has no '" + key + "' term, which " + label + " needs");
        }
        return found->second;
    }
};

// The stretching (s, C(s), the transform, the critical depth) for `standard`,
// checked against `var`'s levels.
void read_stretching(const NetcdfFile& file, const std::string& coordinate, const std::string& standard, const std::string& where,
                     const FormulaTerms& term, const GriddedVariable& var, TerrainFollowingLevels& levels) {
    TerrainStretching& stretching = levels.stretching;
    const std::string& refused = term.refused;
    const std::string& label = term.label;
    const std::map<std::string, std::string>& terms = term.terms;
    if (standard == "ocean_sigma_coordinate") {
        stretching.transform = TerrainTransform::g2;  // z = eta + (eta + depth) sigma
        stretching.s = read_scaled(file, term("sigma"));
        stretching.c = stretching.s;
        stretching.critical_depth_m = 0.0;
        levels.standard_name = standard;
    } else if (standard == "ocean_s_coordinate_g1" || standard == "ocean_s_coordinate_g2" ||
               (standard.empty() && terms.count("C") && terms.count("depth_c"))) {
        TerrainTransform transform = standard == "ocean_s_coordinate_g1" ? TerrainTransform::g1 : TerrainTransform::g2;
        if (file.has_variable("Vtransform")) {
            const double vtransform = scalar_value(file, "Vtransform");
            if (vtransform != 1.0 && vtransform != 2.0) {
                throw InputError(file.path() + ": Vtransform is " + number(vtransform) + "; ROMS defines only 1 and 2");
            }
            const TerrainTransform said = vtransform == 1.0 ? TerrainTransform::g1 : TerrainTransform::g2;
            if (!standard.empty() && said != transform) {
                throw InputError(where + ": standard_name " + standard + " contradicts Vtransform = " + number(vtransform) +
                                 " (ocean_s_coordinate_g1 is Vtransform 1, _g2 is 2)");
            }
            transform = said;
        } else if (standard.empty()) {
            throw InputError(refused + ": neither a standard_name nor a Vtransform variable says which transform (1 or 2)");
        }
        stretching.transform = transform;
        stretching.s = read_scaled(file, term("s"));
        stretching.c = read_scaled(file, term("C"));
        stretching.critical_depth_m = scalar_value(file, term("depth_c"));
        levels.standard_name = transform == TerrainTransform::g1 ? "ocean_s_coordinate_g1, Vtransform 1"
                                                                   : "ocean_s_coordinate_g2, Vtransform 2";
    } else {
        throw InputError(refused + ": the " + label +
                         " form is not supported (supported: ocean_s_coordinate_g1 and _g2, as ROMS writes them, and "
                         "ocean_sigma_coordinate); subset the model to z levels");
    }
    const std::size_t n = stretching.s.size();
    if (n == 0 || stretching.c.size() != n) {
        throw InputError(refused + ": its s and C(s) variables have " + std::to_string(n) + " and " +
                         std::to_string(stretching.c.size()) + " values");
    }
    if (var.depth_dim < 0 || var.dims[static_cast<std::size_t>(var.depth_dim)].length != n) {
        throw InputError(var.where() + ": its vertical dimension does not have the " + std::to_string(n) + " levels of '" +
                         coordinate + "'");
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(stretching.s[k]) || !std::isfinite(stretching.c[k]) || stretching.s[k] < -1.0 - 1e-9 ||
            stretching.s[k] > 1e-9 || stretching.c[k] < -1.0 - 1e-6 || stretching.c[k] > 1e-6) {
            throw InputError(refused + ": level " + std::to_string(k) + " has s = " + number(stretching.s[k]) +
                             " and C = " + number(stretching.c[k]) + "; both must lie in [-1, 0]");
        }
    }
    if (!std::isfinite(stretching.critical_depth_m) || stretching.critical_depth_m < 0.0) {
        throw InputError(refused + ": critical depth (depth_c) " + number(stretching.critical_depth_m) + " m is not a depth");
    }
}

// The seabed (on the RHO grid, where `var` lies on it) and the free surface;
// returns the deepest seabed.
double read_seabed_and_surface(const NetcdfFile& file, const std::string& coordinate, const FormulaTerms& term,
                               const GriddedVariable& var, TerrainFollowingLevels& levels) {
    const std::map<std::string, std::string>& terms = term.terms;
    // The seabed, on the RHO grid, and where the variable's points lie on it.
    levels.seabed_variable = term("depth");
    const std::vector<NetcdfDimension> rho_dims = file.dimensions(levels.seabed_variable);
    if (rho_dims.size() != 2) {
        throw InputError(file.path() + ": " + levels.seabed_variable + " (the seabed depth of '" + coordinate +
                         "') must be 2-D, on the horizontal grid");
    }
    const std::optional<StaggerOnRho> stagger = stagger_on_rho(var.dims, rho_dims);
    if (!stagger) {
        throw InputError(var.where() + ": its horizontal dimensions (" + var.dims[var.dims.size() - 2].name + ", " +
                         var.dims.back().name + ") do not say where it lies on the grid of " + levels.seabed_variable +
                         " (" + rho_dims[0].name + ", " + rho_dims[1].name + ")");
    }
    levels.stagger = *stagger;
    levels.seabed_m = read_scaled(file, levels.seabed_variable);
    double deepest = 0.0;
    for (double& h : levels.seabed_m) {
        if (!std::isfinite(h)) continue;
        if (h <= 0.0) h = std::nan("");  // dry (land) in the model's own bathymetry
        else deepest = std::max(deepest, h);
    }
    if (!(deepest > 0.0)) throw InputError(file.path() + ": " + levels.seabed_variable + ": no positive seabed depth anywhere");

    // The free surface, on the same grid, per time step (or fixed).
    const auto eta = terms.find("eta");
    if (eta != terms.end()) {
        const std::string& zeta = eta->second;
        const std::vector<NetcdfDimension> dims = file.dimensions(zeta);
        const bool with_time = dims.size() == 3;
        if (!(dims.size() == 2 || with_time) || dims[dims.size() - 2].name != rho_dims[0].name ||
            dims.back().name != rho_dims[1].name) {
            throw InputError(file.path() + ": " + zeta + " (the free surface of '" + coordinate + "') is not on the grid of " +
                             levels.seabed_variable);
        }
        if (with_time && (var.time_dim < 0 || dims[0].name != var.dims[static_cast<std::size_t>(var.time_dim)].name)) {
            throw InputError(file.path() + ": " + zeta + ": its time dimension '" + dims[0].name + "' is not that of " + var.name);
        }
        levels.surface_variable = zeta;
        levels.surface_has_time = with_time;
    }
    return deepest;
}

}  // namespace

std::shared_ptr<const TerrainFollowingLevels> establish_terrain_following(const NetcdfFile& file, const std::string& coordinate,
                                                                          const GriddedVariable& var,
                                                                          const std::vector<double>& fixed_depths_m) {
    for (std::size_t k = 0; k < fixed_depths_m.size(); ++k) {
        if (!std::isfinite(fixed_depths_m[k]) || fixed_depths_m[k] < 0.0 || (k > 0 && !(fixed_depths_m[k] > fixed_depths_m[k - 1]))) {
            throw InputError("--levels: depths must be finite, 0 or more and increasing (" + number(fixed_depths_m[k]) + " is not)");
        }
    }
    const std::string where = file.path() + ": vertical coordinate '" + coordinate + "'";
    const std::string standard = to_lower(attribute_or_empty(file, coordinate, "standard_name"));
    const std::string label = standard.empty() ? "sigma" : standard;
    const std::string refused = where + " is a parametric (" + label + ") coordinate: layer depths cannot be established";
    const std::optional<std::string> formula = file.text_attribute(coordinate, "formula_terms");
    if (!formula) throw InputError(refused + " (no formula_terms attribute)");
    const std::map<std::string, std::string> terms = formula_term_map(*formula);
    std::vector<std::string> missing;
    for (const auto& [term, name] : terms) {
        if (!file.has_variable(name)) missing.push_back(name);
    }
    if (!missing.empty()) {
        std::string message = refused + ": formula_terms '" + *formula + "' name variables missing from the file:";
        for (const std::string& name : missing) message += " " + name;
        throw InputError(message);
    }

    auto levels = std::make_shared<TerrainFollowingLevels>();
    levels->coordinate = coordinate;
    const FormulaTerms term{terms, *formula, label, refused};
    read_stretching(file, coordinate, standard, where, term, var, *levels);
    const TerrainStretching& stretching = levels->stretching;
    const std::size_t n = stretching.s.size();
    levels->surface_first.resize(n);
    std::iota(levels->surface_first.begin(), levels->surface_first.end(), std::size_t{0});
    std::stable_sort(levels->surface_first.begin(), levels->surface_first.end(),
                     [&](std::size_t a, std::size_t b) { return stretching.s[a] > stretching.s[b]; });

    const double deepest = read_seabed_and_surface(file, coordinate, term, var, *levels);
    levels->depths_m = fixed_depths_m.empty() ? standard_depth_levels_m(deepest) : fixed_depths_m;
    return levels;
}

std::vector<double> read_at_fixed_depth(const GriddedVariable& var, const TerrainFollowingLevels& levels,
                                        std::size_t time_index, std::size_t level, const GridWindow& window) {
    if (window.wraps) throw InputError(var.where() + ": a window across the longitude seam of terrain-following levels");
    const std::size_t points = window.ny() * window.nx(), n = levels.surface_first.size();
    std::lock_guard<std::mutex> lock(levels.columns_mutex);
    TerrainFollowingLevels::Columns& columns = levels.columns;
    if (!columns.filled || columns.time_index != time_index || columns.j0 != window.j0 || columns.j1 != window.j1 ||
        columns.i0 != window.i0 || columns.i1 != window.i1) {
        // Every source level of the window, then each column's depths.
        columns.values_m_s.assign(n * points, std::nan(""));
        columns.depths_m.assign(n * points, std::nan(""));
        columns.seabed_m.assign(points, std::nan(""));
        for (std::size_t r = 0; r < n; ++r) {
            const std::vector<double> slab = var.read_source_level(time_index, levels.surface_first[r], window);
            std::copy(slab.begin(), slab.end(), columns.values_m_s.begin() + static_cast<std::ptrdiff_t>(r * points));
        }
        // The RHO rows and columns the window's points lie between.
        const StaggerOnRho& on = levels.stagger;
        const std::size_t rj0 = std::min(window.j0, on.rho_ny - 1), rj1 = std::min(window.j1 + 1, on.rho_ny);
        const std::size_t ri0 = std::min(window.i0, on.rho_nx - 1), ri1 = std::min(window.i1 + 1, on.rho_nx);
        std::vector<double> zeta((rj1 - rj0) * (ri1 - ri0), 0.0);
        if (!levels.surface_variable.empty()) {
            std::vector<std::size_t> start{rj0, ri0}, count{rj1 - rj0, ri1 - ri0};
            if (levels.surface_has_time) {
                start.insert(start.begin(), time_index);
                count.insert(count.begin(), 1);
            }
            zeta = read_scaled_slab(*var.file, levels.surface_variable, start, count);
        }
        for (std::size_t j = window.j0; j < window.j1; ++j) {
            for (std::size_t i = window.i0; i < window.i1; ++i) {
                std::size_t neighbour[2];
                const std::size_t count = on.neighbours(std::min(j, on.rho_ny - 1), std::min(i, on.rho_nx - 1), neighbour);
                double h = 0.0, surface = 0.0;
                std::size_t wet = 0, with_surface = 0;
                for (std::size_t c = 0; c < count; ++c) {
                    const double hc = levels.seabed_m[neighbour[c]];
                    if (!std::isfinite(hc)) continue;
                    h += hc, ++wet;
                    const std::size_t rj = neighbour[c] / on.rho_nx, ri = neighbour[c] % on.rho_nx;
                    const double z = zeta[(rj - rj0) * (ri1 - ri0) + (ri - ri0)];
                    if (std::isfinite(z)) surface += z, ++with_surface;
                }
                if (wet == 0) continue;  // land: the column stays NaN
                h /= static_cast<double>(wet);
                surface = with_surface ? surface / static_cast<double>(with_surface) : 0.0;
                const std::size_t p = (j - window.j0) * window.nx() + (i - window.i0);
                columns.seabed_m[p] = h + surface;
                for (std::size_t r = 0; r < n; ++r) {
                    columns.depths_m[r * points + p] = surface - levels.stretching.level_height_m(levels.surface_first[r], h, surface);
                }
            }
        }
        columns.filled = true;
        columns.time_index = time_index;
        columns.j0 = window.j0, columns.j1 = window.j1, columns.i0 = window.i0, columns.i1 = window.i1;
    }
    const double depth = levels.depths_m.at(level);
    std::vector<double> values(points, std::nan(""));
    std::vector<double> column_depths(n), column_values(n);
    for (std::size_t p = 0; p < points; ++p) {
        if (!std::isfinite(columns.seabed_m[p])) continue;
        for (std::size_t r = 0; r < n; ++r) {
            column_depths[r] = columns.depths_m[r * points + p];
            column_values[r] = columns.values_m_s[r * points + p];
        }
        values[p] = column_value_at_depth(column_depths.data(), column_values.data(), n, columns.seabed_m[p], depth);
    }
    return values;
}

}  // namespace glidepath
