#include "sim/truth_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/command_line_values.hpp"
#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "ingest/tile_content.hpp"
#include "ingest/tile_encoder.hpp"
#include "ocean/tile_current_model.hpp"

namespace glidepath {

namespace {


}  // namespace

std::string TruthPerturbation::spec() const {
    std::vector<std::string> parts;
    if (time_shift_s != 0.0) parts.push_back("shift_h=" + number_text(time_shift_s / 3600.0));
    if (amplitude_scale != 1.0) parts.push_back("scale=" + number_text(amplitude_scale));
    if (bias_x_m_s != 0.0 || bias_y_m_s != 0.0) parts.push_back("bias=" + number_text(bias_x_m_s) + "," + number_text(bias_y_m_s));
    if (displace_x_m != 0.0 || displace_y_m != 0.0) {
        parts.push_back("displace_km=" + number_text(displace_x_m / 1000.0) + "," + number_text(displace_y_m / 1000.0));
    }
    if (eddy_speed_m_s != 0.0) {
        parts.push_back("eddy=" + number_text(eddy_along_fraction) + "," + number_text(eddy_right_m / 1000.0) + "," +
                        number_text(eddy_speed_m_s) + "," + number_text(eddy_radius_m / 1000.0));
    }
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : ";") + part;
    return text;
}

TruthPerturbation parse_truth_perturbation(const std::string& text, const std::string& what) {
    TruthPerturbation p;
    std::stringstream items(text);
    std::string item;
    bool any = false;
    while (std::getline(items, item, ';')) {
        item = trim_blanks(item);
        if (item.empty()) continue;
        const std::size_t equals = item.find('=');
        if (equals == std::string::npos) throw InputError(what + ": '" + item + "' is not key=value");
        const std::string key = trim_blanks(item.substr(0, equals)), value = trim_blanks(item.substr(equals + 1));
        const std::string where = what + " " + key;
        if (key == "shift_h") {
            p.time_shift_s = parse_number_list(value, 1, where)[0] * 3600.0;
            if (std::fabs(p.time_shift_s) > 30 * 86400.0) throw InputError(where + ": at most 720 hours either way");
        } else if (key == "scale") {
            p.amplitude_scale = parse_number_list(value, 1, where)[0];
            if (!(p.amplitude_scale >= 0.0 && p.amplitude_scale <= 10.0)) throw InputError(where + ": must be between 0 and 10");
        } else if (key == "bias") {
            const std::vector<double> b = parse_number_list(value, 2, where);
            p.bias_x_m_s = b[0], p.bias_y_m_s = b[1];
            if (std::hypot(b[0], b[1]) > 5.0) throw InputError(where + ": more than 5 m/s");
        } else if (key == "displace_km") {
            const std::vector<double> d = parse_number_list(value, 2, where);
            p.displace_x_m = d[0] * 1000.0, p.displace_y_m = d[1] * 1000.0;
            if (std::hypot(d[0], d[1]) > 1000.0) throw InputError(where + ": more than 1000 km");
        } else if (key == "eddy") {
            const std::vector<double> e = parse_number_list(value, 4, where);
            p.eddy_along_fraction = e[0], p.eddy_right_m = e[1] * 1000.0, p.eddy_speed_m_s = e[2], p.eddy_radius_m = e[3] * 1000.0;
            if (!(e[3] > 0.0) || std::fabs(e[2]) > 5.0) throw InputError(where + ": needs a positive radius and |speed| <= 5 m/s");
        } else {
            throw InputError(what + ": unknown key '" + key + "' (shift_h, scale, bias, displace_km, eddy)");
        }
        any = true;
    }
    if (!any) throw InputError(what + ": empty; give e.g. \"shift_h=3;scale=1.3\"");
    return p;
}

PlanePoint eddy_velocity(const TruthPerturbation& perturbation, PlanePoint start, PlanePoint goal, PlanePoint p) {
    if (perturbation.eddy_speed_m_s == 0.0) return PlanePoint{};
    const double dx = goal.x_m - start.x_m, dy = goal.y_m - start.y_m, length = std::hypot(dx, dy);
    const double rx = length > 0 ? dy / length : 0.0, ry = length > 0 ? -dx / length : 0.0;  // to the right of the line
    const double cx = start.x_m + perturbation.eddy_along_fraction * dx + perturbation.eddy_right_m * rx;
    const double cy = start.y_m + perturbation.eddy_along_fraction * dy + perturbation.eddy_right_m * ry;
    const double R = perturbation.eddy_radius_m, ox = p.x_m - cx, oy = p.y_m - cy;
    // Azimuthal speed V (r / R) exp((1 - r^2 / R^2) / 2): V at r = R.
    const double k = perturbation.eddy_speed_m_s / R * std::exp(0.5 * (1.0 - (ox * ox + oy * oy) / (R * R)));
    return PlanePoint{-k * oy, k * ox};
}

LoadedTile perturb_tile(const LoadedTile& base, const TruthPerturbation& perturbation, PlanePoint start, PlanePoint goal) {
    const tile::Tile& t = base.tile;
    const tile::TileHeader& h = t.header;
    TileContent content;
    content.nx = h.nx, content.ny = h.ny, content.block_cells = h.block_cells;
    content.origin_x_m = h.origin_x_m, content.origin_y_m = h.origin_y_m, content.spacing_m = h.spacing_m;
    content.projection_lat0_deg = h.projection_lat0_deg, content.projection_lon0_deg = h.projection_lon0_deg;
    content.ellipsoid_a_m = h.ellipsoid_a_m, content.ellipsoid_inv_f = h.ellipsoid_inv_f, content.projection_k0 = h.projection_k0;
    content.velocity_step_m_s = h.velocity_step_m_s;
    content.created_utc_s = h.created_utc_s;
    content.source_label = ("perturbed " + perturbation.spec()).substr(0, tile::kSourceLabelBytes);
    content.times_utc_s.assign(t.times_utc_s, t.times_utc_s + h.nt);
    content.depths_m.assign(t.depths_m, t.depths_m + h.nz);
    content.valid_levels.assign(t.valid_levels, t.valid_levels + h.cell_count());
    content.samples.assign(t.samples, t.samples + h.sample_count());
    const TileCurrentModel model(t, InterpolationMethods{});
    const double step = h.velocity_step_m_s;
    double max_error = 0.0, sum_squares = 0.0;
    std::size_t counted = 0;
    for (std::size_t k = 0; k < h.nt; ++k) {
        const double time = static_cast<double>(t.times_utc_s[k]) - perturbation.time_shift_s;
        for (std::size_t z = 0; z < h.nz; ++z) {
            for (std::size_t iy = 0; iy < h.ny; ++iy) {
                for (std::size_t ix = 0; ix < h.nx; ++ix) {
                    if (t.valid_levels[iy * h.nx + ix] <= z) continue;
                    const std::size_t iu = tile::sample_index(k, z, iy, ix, 0, h.nx, h.ny, h.nz);
                    const PlanePoint p{h.origin_x_m + ix * h.spacing_m, h.origin_y_m + iy * h.spacing_m};
                    const CurrentSample moved = model.sample(p.x_m - perturbation.displace_x_m, p.y_m - perturbation.displace_y_m,
                                                             t.depths_m[z], time);
                    const CurrentSample here = has_current(moved.status) ? moved : model.sample(p.x_m, p.y_m, t.depths_m[z], time);
                    double u = here.u_m_s, v = here.v_m_s;
                    if (!has_current(here.status)) u = t.samples[iu] * step, v = t.samples[iu + 1] * step;
                    const PlanePoint eddy = eddy_velocity(perturbation, start, goal, p);
                    const double exact[2] = {perturbation.amplitude_scale * u + perturbation.bias_x_m_s + eddy.x_m,
                                             perturbation.amplitude_scale * v + perturbation.bias_y_m_s + eddy.y_m};
                    for (std::size_t c = 0; c < 2; ++c) {
                        const double q = std::clamp(std::nearbyint(exact[c] / step), -32767.0, 32767.0);
                        content.samples[iu + c] = static_cast<std::int16_t>(q);
                        const double error = std::fabs(q * step - exact[c]);
                        max_error = std::max(max_error, error);
                        sum_squares += error * error;
                        ++counted;
                    }
                }
            }
        }
    }
    content.max_quantisation_error_m_s = max_error;
    content.rms_quantisation_error_m_s = counted ? std::sqrt(sum_squares / static_cast<double>(counted)) : 0.0;
    return load_tile_bytes(encode_tile(content), "the perturbed truth");
}

}  // namespace glidepath
