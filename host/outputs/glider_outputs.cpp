#include "outputs/glider_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "glidepath/units.hpp"
#include "ingest/proj_transform.hpp"
#include "replan/dac_history.hpp"
#include "replan/replan_inputs.hpp"

namespace glidepath {

namespace {

using slocum::Deployment;
using slocum::Dive;

constexpr double kEarthRadiusM = 6371008.8;

bool known(double v) { return v == v; }

double median(std::vector<double> values) {
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !known(v); }), values.end());
    if (values.empty()) return slocum::kUnknown;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// A number for a CSV cell: empty where unknown.
std::string cell(double value, int decimals) {
    if (!known(value)) return "";
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string utc(double utc_s) { return known(utc_s) ? format_iso8601_utc(static_cast<std::int64_t>(std::llround(utc_s))) : ""; }

nlohmann::json number(double value) { return known(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

nlohmann::json fix_json(const slocum::Fix& f) {
    if (!f.known()) return nullptr;
    return {{"utc", utc(f.utc_s)}, {"utc_s", f.utc_s}, {"lat_deg", number(f.lat_deg)}, {"lon_deg", number(f.lon_deg)}};
}

const char* kCsvColumns[] = {
    "dive", "clean", "mid_dive_fix", "start_utc", "start_lat_deg", "start_lon_deg", "end_utc", "end_lat_deg", "end_lon_deg",
    "dive_utc", "surface_utc", "underwater_s", "m_dr_time_s", "dac_used_east_m_s", "dac_used_north_m_s",
    "dac_first_east_m_s", "dac_first_north_m_s", "dac_refined_east_m_s", "dac_refined_north_m_s",
    "dac_formula_east_m_s", "dac_formula_north_m_s", "depth_min_m", "depth_max_m", "yo_min_depth_m",
    "u_use_current_correction", "waypoints", "switches", "mean_m_speed_m_s", "surface_time_s", "surface_drift_m_s",
    "dead_reckoned_lat_deg", "dead_reckoned_lon_deg", "dr_error_m"};

// The fix, the dead-reckoned position before it and m_dr_time: what the glider's DAC formula needs.
bool formula_inputs_known(const Dive& d) {
    return d.end.known() && known(d.dead_reckoned.lat_deg) && known(d.dead_reckoned.lon_deg) && known(d.dr_time_s) &&
           d.dr_time_s > 0;
}

}  // namespace

void dac_from_formula(const Dive& d, double& east_m_s, double& north_m_s) {
    east_m_s = north_m_s = slocum::kUnknown;
    if (!formula_inputs_known(d)) return;
    // The miss on the UTM grid of the fix's zone, turned onto the glider's
    // axes by its GPS's magnetic variation (base/glider_frame.hpp).
    const TransverseMercator utm(0.0, utm_central_meridian_deg(d.end.lon_deg), kWgs84SemiMajorAxisM, kWgs84InverseFlattening,
                                 kUtmScaleFactor);
    const PlanePoint fix = utm.forward(GeoPoint{d.end.lat_deg, d.end.lon_deg});
    const PlanePoint reckoned = utm.forward(GeoPoint{d.dead_reckoned.lat_deg, d.dead_reckoned.lon_deg});
    const double turn_rad = -d.gps_mag_var_or_zero();
    const double grid_x_m_s = (fix.x_m - reckoned.x_m) / d.dr_time_s, grid_y_m_s = (fix.y_m - reckoned.y_m) / d.dr_time_s;
    east_m_s = std::cos(turn_rad) * grid_x_m_s - std::sin(turn_rad) * grid_y_m_s;
    north_m_s = std::sin(turn_rad) * grid_x_m_s + std::cos(turn_rad) * grid_y_m_s;
    // With current correction on, the dead reckoning already drifted with the
    // DAC it used: the new DAC is that one plus what it still missed.
    if (d.current_correction == 1.0) {
        if (!known(d.dac_used_east_m_s)) {
            east_m_s = north_m_s = slocum::kUnknown;
            return;
        }
        east_m_s += d.dac_used_east_m_s;
        north_m_s += d.dac_used_north_m_s;
    }
}

namespace {

// The same miss as true east/north on the fix's tangent plane (what the
// files' DACs were taken for before the glider's axes were found).
void dac_from_tangent_formula(const Dive& d, double& east_m_s, double& north_m_s) {
    east_m_s = north_m_s = slocum::kUnknown;
    if (!formula_inputs_known(d) || (d.current_correction == 1.0 && !known(d.dac_used_east_m_s))) return;
    const double north_m = (d.end.lat_deg - d.dead_reckoned.lat_deg) * kDegToRad * kEarthRadiusM;
    const double east_m = (d.end.lon_deg - d.dead_reckoned.lon_deg) * kDegToRad * kEarthRadiusM *
                          std::cos(0.5 * (d.end.lat_deg + d.dead_reckoned.lat_deg) * kDegToRad);
    const bool correcting = d.current_correction == 1.0;
    east_m_s = east_m / d.dr_time_s + (correcting ? d.dac_used_east_m_s : 0.0);
    north_m_s = north_m / d.dr_time_s + (correcting ? d.dac_used_north_m_s : 0.0);
}

}  // namespace

GliderMeasures measure_glider(const Deployment& deployment) {
    GliderMeasures m;
    m.dives = deployment.dives.size();
    std::vector<double> speed, underwater, surface, drift, switching, dr_error;
    std::map<double, std::size_t> correction;
    double squared = 0.0, tangent_squared = 0.0, dot = 0.0, cross = 0.0, lat_sum = 0.0, lon_sum = 0.0;
    std::size_t formula_dives = 0;
    struct Pair {
        double fe, fn, ge, gn;  // the formula's and the glider's DAC, less the DAC used when correcting
    };
    std::vector<Pair> pairs;
    for (std::size_t k = 0; k < deployment.dives.size(); ++k) {
        const Dive& d = deployment.dives[k];
        if (!d.clean()) continue;
        ++m.clean_dives;
        speed.push_back(d.mean_speed_m_s);
        underwater.push_back(d.underwater_s() / 3600.0);
        // The last dive's surface time may be cut by the end of the files.
        if (k + 1 < deployment.dives.size()) {
            surface.push_back(d.surface_time_s / 60.0);
            drift.push_back(d.surface_drift_m_s);
        }
        for (const slocum::CommandedWaypoint& w : d.waypoints) switching.push_back(w.distance_at_switch_m);
        dr_error.push_back(d.dr_error_m);
        if (known(d.current_correction)) ++correction[d.current_correction];
        double east = 0, north = 0, tangent_east = 0, tangent_north = 0;
        dac_from_formula(d, east, north);
        dac_from_tangent_formula(d, tangent_east, tangent_north);
        if (known(east) && known(d.dac_first_east_m_s)) {
            squared += (east - d.dac_first_east_m_s) * (east - d.dac_first_east_m_s) +
                       (north - d.dac_first_north_m_s) * (north - d.dac_first_north_m_s);
            tangent_squared += (tangent_east - d.dac_first_east_m_s) * (tangent_east - d.dac_first_east_m_s) +
                               (tangent_north - d.dac_first_north_m_s) * (tangent_north - d.dac_first_north_m_s);
            ++formula_dives;
            const double ue = d.current_correction == 1.0 ? d.dac_used_east_m_s : 0.0;
            const double un = d.current_correction == 1.0 ? d.dac_used_north_m_s : 0.0;
            const Pair p{east - ue, north - un, d.dac_first_east_m_s - ue, d.dac_first_north_m_s - un};
            dot += p.fe * p.ge + p.fn * p.gn;
            cross += p.fe * p.gn - p.fn * p.ge;
            pairs.push_back(p);
            lat_sum += d.end.lat_deg;
            lon_sum += d.end.lon_deg;
        }
    }
    m.speed_m_s = median(speed);
    m.underwater_h = median(underwater);
    m.surface_time_min = median(surface);
    m.surface_drift_m_s = median(drift);
    m.switch_distance_m = median(switching);
    m.dr_error_m = median(dr_error);
    std::size_t most = 0;
    for (const auto& [value, count] : correction) {
        if (count > most) {
            most = count;
            m.current_correction = value;
        }
    }
    if (formula_dives > 0) {
        const double n = static_cast<double>(formula_dives);
        m.dac_formula_rms_m_s = std::sqrt(squared / (2.0 * n));
        m.dac_formula_tangent_rms_m_s = std::sqrt(tangent_squared / (2.0 * n));
        const double theta = std::atan2(cross, dot);  // minimises the sum of |R(theta) f - g|^2
        double rotated = 0.0;
        for (const Pair& p : pairs) {
            const double e = std::cos(theta) * p.fe - std::sin(theta) * p.fn;
            const double no = std::sin(theta) * p.fe + std::cos(theta) * p.fn;
            rotated += (e - p.ge) * (e - p.ge) + (no - p.gn) * (no - p.gn);
        }
        m.dac_rotation_deg = theta / kDegToRad;
        m.dac_formula_rotated_rms_m_s = std::sqrt(rotated / (2.0 * n));
        const double lat = lat_sum / n, lon = lon_sum / n;
        const double central = 6.0 * std::floor((lon + 180.0) / 6.0) - 180.0 + 3.0;  // the UTM zone's meridian
        m.utm_convergence_deg = std::atan(std::tan((lon - central) * kDegToRad) * std::sin(lat * kDegToRad)) / kDegToRad;
    }
    return m;
}

std::string dives_csv(const Deployment& deployment) {
    std::string text = "# glidepath glider: " + deployment.glider + ", " + std::to_string(deployment.files.size()) +
                       " flight files, " + std::to_string(deployment.dives.size()) + " dives; sensors in none of the files: ";
    if (deployment.missing_sensors.empty()) text += "none";
    for (std::size_t k = 0; k < deployment.missing_sensors.size(); ++k) text += (k ? " " : "") + deployment.missing_sensors[k];
    text += deployment.has_dr_state ? "\n" : " (dives bounded by their fixes and depth, not x_dr_state)\n";
    for (std::size_t c = 0; c < std::size(kCsvColumns); ++c) text += std::string(c ? "," : "") + kCsvColumns[c];
    text += "\n";
    for (std::size_t k = 0; k < deployment.dives.size(); ++k) {
        const Dive& d = deployment.dives[k];
        double fe = 0, fn = 0;
        dac_from_formula(d, fe, fn);
        std::string waypoints, switches;
        for (const slocum::CommandedWaypoint& w : d.waypoints) {
            waypoints += (waypoints.empty() ? "" : ";") + cell(w.lat_deg, 6) + " " + cell(w.lon_deg, 6);
            if (w.switched_at.known()) {
                switches += (switches.empty() ? "" : ";") + utc(w.switched_at.utc_s) + " " + cell(w.switched_at.lat_deg, 6) +
                            " " + cell(w.switched_at.lon_deg, 6) + " " + cell(w.distance_at_switch_m, 0);
            }
        }
        const std::vector<std::string> row = {
            std::to_string(k + 1), d.clean() ? "1" : "0", d.mid_dive_fix ? "1" : "0", utc(d.start.utc_s),
            cell(d.start.lat_deg, 6), cell(d.start.lon_deg, 6), utc(d.end.utc_s), cell(d.end.lat_deg, 6),
            cell(d.end.lon_deg, 6), utc(d.dive_utc_s), utc(d.surface_utc_s), cell(d.underwater_s(), 0), cell(d.dr_time_s, 1),
            cell(d.dac_used_east_m_s, 4), cell(d.dac_used_north_m_s, 4), cell(d.dac_first_east_m_s, 4),
            cell(d.dac_first_north_m_s, 4), cell(d.dac_refined_east_m_s, 4), cell(d.dac_refined_north_m_s, 4), cell(fe, 4),
            cell(fn, 4), cell(d.depth_min_m, 1), cell(d.depth_max_m, 1), cell(d.yo_min_depth_m, 1),
            cell(d.current_correction, 0), waypoints, switches, cell(d.mean_speed_m_s, 3), cell(d.surface_time_s, 0),
            cell(d.surface_drift_m_s, 3), cell(d.dead_reckoned.lat_deg, 6), cell(d.dead_reckoned.lon_deg, 6),
            cell(d.dr_error_m, 0)};
        for (std::size_t c = 0; c < row.size(); ++c) text += (c ? "," : "") + row[c];
        text += "\n";
    }
    return text;
}

std::string dives_json(const Deployment& deployment, const GliderMeasures& m) {
    nlohmann::json dives = nlohmann::json::array();
    for (std::size_t k = 0; k < deployment.dives.size(); ++k) {
        const Dive& d = deployment.dives[k];
        double fe = 0, fn = 0;
        dac_from_formula(d, fe, fn);
        nlohmann::json waypoints = nlohmann::json::array();
        for (const slocum::CommandedWaypoint& w : d.waypoints) {
            waypoints.push_back({{"lat_deg", number(w.lat_deg)}, {"lon_deg", number(w.lon_deg)},
                                 {"switched_at", fix_json(w.switched_at)}, {"m_dist_to_wpt_at_switch_m", number(w.distance_at_switch_m)}});
        }
        dives.push_back({{"dive", k + 1},
                         {"clean", d.clean()},
                         {"mid_dive_fix", d.mid_dive_fix},
                         {"start", fix_json(d.start)},
                         {"end", fix_json(d.end)},
                         {"dive_utc_s", number(d.dive_utc_s)},
                         {"surface_utc_s", number(d.surface_utc_s)},
                         {"underwater_s", number(d.underwater_s())},
                         {"m_dr_time_s", number(d.dr_time_s)},
                         {"dac_used_m_s", {number(d.dac_used_east_m_s), number(d.dac_used_north_m_s)}},
                         {"dac_first_m_s", {number(d.dac_first_east_m_s), number(d.dac_first_north_m_s)}},
                         {"dac_refined_m_s", {number(d.dac_refined_east_m_s), number(d.dac_refined_north_m_s)}},
                         {"dac_formula_m_s", {number(fe), number(fn)}},
                         {"depth_min_m", number(d.depth_min_m)},
                         {"depth_max_m", number(d.depth_max_m)},
                         {"yo_min_depth_m", number(d.yo_min_depth_m)},
                         {"u_use_current_correction", number(d.current_correction)},
                         {"waypoints", waypoints},
                         {"mean_m_speed_m_s", number(d.mean_speed_m_s)},
                         {"surface_time_s", number(d.surface_time_s)},
                         {"surface_drift_m_s", number(d.surface_drift_m_s)},
                         {"dead_reckoned", fix_json(d.dead_reckoned)},
                         {"dr_error_m", number(d.dr_error_m)}});
    }
    const nlohmann::json out = {
        {"glider", deployment.glider},
        {"files", deployment.files},
        {"missing_sensors", deployment.missing_sensors},
        {"dives_bounded_by", deployment.has_dr_state ? "x_dr_state" : "fixes and depth"},
        {"measured", {{"dives", m.dives},
                      {"clean_dives", m.clean_dives},
                      {"median_m_speed_m_s", number(m.speed_m_s)},
                      {"median_underwater_h", number(m.underwater_h)},
                      {"median_surface_time_min", number(m.surface_time_min)},
                      {"median_surface_drift_m_s", number(m.surface_drift_m_s)},
                      {"median_switch_distance_m", number(m.switch_distance_m)},
                      {"median_dr_error_m", number(m.dr_error_m)},
                      {"u_use_current_correction", number(m.current_correction)},
                      {"dac_formula_rms_m_s", number(m.dac_formula_rms_m_s)},
                      {"dac_formula_tangent_rms_m_s", number(m.dac_formula_tangent_rms_m_s)},
                      {"dac_formula_rotation_deg", number(m.dac_rotation_deg)},
                      {"dac_formula_rotated_rms_m_s", number(m.dac_formula_rotated_rms_m_s)},
                      {"utm_grid_convergence_deg", number(m.utm_convergence_deg)}}},
        {"dives", dives}};
    return out.dump(2) + "\n";
}

std::string surfacing_state_text(const Deployment& deployment) {
    for (auto d = deployment.dives.rbegin(); d != deployment.dives.rend(); ++d) {
        if (!d->end.known() || !known(d->dac_refined_east_m_s)) continue;
        char line[160];
        std::string text = "# the surfacing of " + utc(d->end.utc_s) + ", written by glidepath glider from " + deployment.glider +
                           "'s files\n";
        std::snprintf(line, sizeof line, "time_utc_s %.3f\nlat_deg %.7f\nlon_deg %.7f\nm_water_vx %.5f\nm_water_vy %.5f\n",
                      d->end.utc_s, d->end.lat_deg, d->end.lon_deg, d->dac_refined_east_m_s, d->dac_refined_north_m_s);
        text += line;
        if (d->start.known()) {
            std::snprintf(line, sizeof line, "prev_time_utc_s %.3f\nprev_lat_deg %.7f\nprev_lon_deg %.7f\n", d->start.utc_s,
                          d->start.lat_deg, d->start.lon_deg);
            text += line;
        }
        if (known(d->dr_time_s)) {
            std::snprintf(line, sizeof line, "m_dr_time %.1f\n", d->dr_time_s);
            text += line;
        }
        if (known(d->gps_mag_var_rad)) {
            std::snprintf(line, sizeof line, "m_gps_mag_var %.6f\n", d->gps_mag_var_rad);
            text += line;
        }
        const double climb_to = known(d->yo_min_depth_m) ? d->yo_min_depth_m : d->depth_min_m;
        if (known(climb_to) && known(d->depth_max_m)) {
            std::snprintf(line, sizeof line, "climb_to_m %.1f\ndive_to_m %.1f\n", std::fmax(0.0, climb_to), d->depth_max_m);
            text += line;
        }
        return text;
    }
    throw InputError("glider files: no dive has both an end fix and a DAC (m_water_vx/vy): no surfacing state to write");
}

std::string dac_history_text(const Deployment& deployment) {
    DacHistory history;
    const std::size_t capacity = static_cast<std::size_t>(MissionPlanFile{}.dac_history_dives);
    for (const Dive& d : deployment.dives) {
        if (!d.clean() || !known(d.dac_refined_east_m_s)) continue;
        history.add(slocum::dive_record(d), capacity);
    }
    std::vector<char> text(64 * 1024);
    const std::size_t size = format_dac_history(history, text.data(), text.size());
    if (size == 0) throw InternalError("the DAC history does not fit 64 KiB");
    return std::string(text.data(), size);
}

namespace {

struct MissColumn {
    const char* key;
    const char* label;
    double DiveReplay::*miss;
};
const MissColumn kMisses[] = {
    {"forward", "forward (the DAC it used)", &DiveReplay::forward_miss_m},
    {"hindsight", "hindsight (the DAC it reported)", &DiveReplay::hindsight_miss_m},
    {"estimated", "estimated (the onboard estimate)", &DiveReplay::estimated_miss_m},
    {"glider_dead_reckoning", "the glider's own dead reckoning", &DiveReplay::dead_reckoning_miss_m},
};

std::vector<double> misses(const GliderCheck& check, double DiveReplay::*miss) {
    std::vector<double> out;
    for (const DiveReplay& d : check.dives) out.push_back(d.*miss);
    return out;
}

}  // namespace

std::string check_json(const GliderCheck& check, const GliderMeasures& measures) {
    nlohmann::json out = {{"glider", check.glider}, {"dives", check.dives.size()}, {"dives_skipped", check.dives_skipped},
                          {"skipped_for_lack_of", check.skipped_for}};
    for (const MissColumn& c : kMisses) {
        const std::vector<double> values = misses(check, c.miss);
        out[c.key] = {{"median_m", number(percentile(values, 0.5))}, {"p90_m", number(percentile(values, 0.9))}};
    }
    const ErrorModelFit& fit = check.error_model;
    out["error_model"] = {{"dives", fit.dives},
                          {"dr_speed_error_fraction", fit.dives ? number(fit.errors.dr_speed_error_fraction) : nullptr},
                          {"compass_bias_deg", fit.dives ? number(fit.errors.compass_bias_deg) : nullptr},
                          {"surface_drift_in_dac_fraction", fit.dives ? number(fit.errors.surface_drift_in_dac_fraction) : nullptr},
                          {"hindsight_along_bias_m", number(fit.hindsight_along_bias_m)},
                          {"hindsight_across_bias_m", number(fit.hindsight_across_bias_m)},
                          {"forward_along_rms_fraction", number(fit.forward_along_rms_fraction)},
                          {"forward_across_rms_fraction", number(fit.forward_across_rms_fraction)}};
    // Each replayed dive's misses, to find the ones behind a percentile.
    nlohmann::json per_dive = nlohmann::json::array();
    for (const DiveReplay& r : check.dives) {
        const auto miss = [](const SurfacingMiss& m) {
            return nlohmann::json{{"distance_m", number(m.distance_m)}, {"along_m", number(m.along_m)}, {"across_m", number(m.across_m)}};
        };
        per_dive.push_back({{"dive", r.dive},
                            {"forward", miss(r.forward)},
                            {"hindsight", miss(r.hindsight)},
                            {"estimated", miss(r.estimated)},
                            {"glider_dead_reckoning_m", number(r.dead_reckoning_miss_m)}});
    }
    out["per_dive"] = per_dive;
    out["dac_formula_rms_m_s"] = number(measures.dac_formula_rms_m_s);
    out["dac_formula_tangent_rms_m_s"] = number(measures.dac_formula_tangent_rms_m_s);
    out["dac_formula_rotation_deg"] = number(measures.dac_rotation_deg);
    out["dac_formula_rotated_rms_m_s"] = number(measures.dac_formula_rotated_rms_m_s);
    out["dac_rms_m_s"] = {{"dives_predicted", check.dac.predicted},
                          {"estimator", number(check.dac.estimator_rms_m_s)},
                          {"persistence", number(check.dac.persistence_rms_m_s)},
                          {"mean", number(check.dac.mean_rms_m_s)}};
    return out.dump(2) + "\n";
}

std::string check_text(const GliderCheck& check, const GliderMeasures& measures) {
    char line[256];
    std::string text = check.glider + ": " + std::to_string(check.dives.size()) + " clean dives replayed with the vehicle model";
    if (check.dives_skipped > 0) {
        text += " (" + std::to_string(check.dives_skipped) + " clean dives not: the files lack " + check.skipped_for + ")";
    }
    text += "\n";
    if (!check.dives.empty()) text += "distance from the predicted to the real surfacing fix:\n";
    for (const MissColumn& c : kMisses) {
        const std::vector<double> values = misses(check, c.miss);
        const double median = percentile(values, 0.5), p90 = percentile(values, 0.9);
        if (!known(median)) continue;
        std::snprintf(line, sizeof line, "  %-36s median %6.0f m, 90th percentile %6.0f m\n", c.label, median, p90);
        text += line;
    }
    if (known(measures.dac_formula_rms_m_s)) {
        std::snprintf(line, sizeof line,
                      "DAC formula against the glider's own: rms %.5f m/s along its axes (%.4f m/s taken as east/north)\n",
                      measures.dac_formula_rms_m_s, measures.dac_formula_tangent_rms_m_s);
        text += line;
    }
    const ErrorModelFit& fit = check.error_model;
    if (fit.dives > 0) {
        std::snprintf(line, sizeof line,
                      "estimate errors fitted to the hindsight misses (%zu dives): dead-reckoning speed %.1f%%, compass "
                      "%.2f degrees, %.0f%% of the surface drift before the fix; forward misses %.1f%% along, %.1f%% across "
                      "of the run through the water\n",
                      fit.dives, 100 * fit.errors.dr_speed_error_fraction, fit.errors.compass_bias_deg,
                      100 * fit.errors.surface_drift_in_dac_fraction, 100 * fit.forward_along_rms_fraction,
                      100 * fit.forward_across_rms_fraction);
        text += line;
    }
    if (check.dac.predicted > 0) {
        std::snprintf(line, sizeof line,
                      "each DAC predicted from the dives before it (%zu dives), rms: estimator %.4f, persistence %.4f, "
                      "mean %.4f m/s\n",
                      check.dac.predicted, check.dac.estimator_rms_m_s, check.dac.persistence_rms_m_s, check.dac.mean_rms_m_s);
        text += line;
    }
    return text;
}

std::string glider_toml(const Deployment& deployment, const GliderMeasures& m, const GliderCheck& check) {
    char line[256];
    std::string text = "# The glider's keys measured from its dives by glidepath glider: " + deployment.glider + ", " +
                       std::to_string(m.clean_dives) + " clean dives of " + std::to_string(m.dives) + " (medians).\n";
    text += "# Keys of the mission file's [glider] table; a key left out here was not measured.\n[glider]\n";
    if (known(m.speed_m_s)) {
        std::snprintf(line, sizeof line, "speed_m_s = %.3f                # median m_speed underwater\n", m.speed_m_s);
        text += line;
    }
    if (known(m.underwater_h)) {
        std::snprintf(line, sizeof line, "surface_interval_h = %.2f        # median time underwater per dive\n", m.underwater_h);
        text += line;
    }
    if (known(m.surface_time_min)) {
        std::snprintf(line, sizeof line, "surface_time_min = %.1f          # median time at the surface between dives\n",
                      m.surface_time_min);
        text += line;
    }
    if (known(m.current_correction)) {
        // A mission's choice (its .mi), not the vehicle's: a comment only.
        std::snprintf(line, sizeof line, "# current_correction = \"%s\"   # u_use_current_correction most dives flew with\n",
                      m.current_correction != 0 ? "on" : "off");
        text += line;
    }
    const ErrorModelFit& fit = check.error_model;
    if (fit.dives > 0) {
        std::snprintf(line, sizeof line,
                      "dr_speed_error_fraction = %.3f  # the estimate errors whose flights miss as %zu replayed dives do\n"
                      "compass_bias_deg = %.2f          #   (glidepath glider check, docs/glider-data.md)\n"
                      "surface_drift_in_dac_fraction = %.2f\n",
                      fit.errors.dr_speed_error_fraction, fit.dives, fit.errors.compass_bias_deg,
                      fit.errors.surface_drift_in_dac_fraction);
        text += line;
    }
    // What is measured, keys or not yet (docs/glider-data.md), as comments.
    text += "\n# Measured (docs/glider-data.md), a ";
    for (const char c : measures_text(m)) {
        text += c;
        if (c == '\n') text += "#";
    }
    text.pop_back();
    return text;
}

std::string measures_text(const GliderMeasures& m) {
    std::string text = "median over the clean dives:\n";
    const auto show = [&](const char* what, double value, const char* unit) {
        if (!known(value)) return;
        char line[160];
        std::snprintf(line, sizeof line, "  %-44s %.4g %s\n", what, value, unit);
        text += line;
    };
    show("m_speed underwater", m.speed_m_s, "m/s");
    show("time underwater per dive", m.underwater_h, "h");
    show("time at the surface", m.surface_time_min, "min");
    show("surface drift", m.surface_drift_m_s, "m/s");
    show("m_dist_to_wpt at a waypoint switch", m.switch_distance_m, "m");
    show("dead-reckoning error at the fix", m.dr_error_m, "m");
    show("DAC formula against the glider's own (rms)", m.dac_formula_rms_m_s, "m/s");
    show("  taken as true east/north instead", m.dac_formula_tangent_rms_m_s, "m/s");
    show("  a rotation left onto the glider's DAC", m.dac_rotation_deg, "degrees");
    show("  rms after that rotation", m.dac_formula_rotated_rms_m_s, "m/s");
    show("  UTM grid convergence at the dives", m.utm_convergence_deg, "degrees");
    return text;
}

}  // namespace glidepath
