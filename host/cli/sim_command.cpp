// glidepath sim: fly a mission through a "true" ocean different from the
// forecast it was planned with, four ways (mission_simulation.hpp).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/command_line_values.hpp"
#include "common/utc_time.hpp"
#include "cli/commands.hpp"
#include "cli/file_or_url.hpp"
#include "ingest/forecast_loading.hpp"
#include "common/input_error.hpp"
#include "plan/mission.hpp"
#include "outputs/sim_report.hpp"
#include "sim/mission_simulation.hpp"
#include "sim/truth_perturbation.hpp"
#include "outputs/output_folder.hpp"
#include "outputs/plan_outputs.hpp"
#include "ocean/tile_current_model.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

struct SimOptions {
    std::vector<std::string> truth, forecast;
    std::string mission_file, glider_file, out, depart, perturb_truth;
    std::optional<double> surface_hours, drift_minutes, vertical_speed_m_s, speed_m_s;  // default: the mission file's
    std::string coastline;  // default: the mission file's
    std::string waypoints_from;  // a pilot's goto list as the targets
    double dt_s = 10.0, max_days = 30.0;
    // The harness glider's own estimate errors (host/sim/glider_simulator.hpp).
    std::optional<double> dr_speed_error, compass_bias_deg, drift_in_dac;  // default: the mission's (or glider file's)
};

std::string tracks_csv(const MissionSimulation& sim, const TransverseMercator& frame) {
    std::ostringstream out;
    out << "scenario,time,lat,lon,x_m,y_m,depth_m,heading_deg,estimated_u_m_s,estimated_v_m_s,true_u_m_s,true_v_m_s\n";
    char line[320];
    for (const ScenarioResult& s : sim.scenarios) {
        const std::string tag = s.name.substr(1, 1);
        for (const TrackPoint& p : s.outcome.track) {
            const GeoPoint g = frame.inverse(PlanePoint{p.x_m, p.y_m});
            std::snprintf(line, sizeof line, "%s,%s,%.6f,%.6f,%.1f,%.1f,%.1f,%.1f,%.4f,%.4f,%.4f,%.4f\n", tag.c_str(),
                          format_iso8601_utc(static_cast<std::int64_t>(p.t_utc_s)).c_str(), g.lat_deg, g.lon_deg, p.x_m,
                          p.y_m, p.depth_m, p.heading_deg, p.estimated_u_m_s, p.estimated_v_m_s, p.true_u_m_s, p.true_v_m_s);
            out << line;
        }
    }
    return out.str();
}

std::string surfacings_csv(const MissionSimulation& sim, const TransverseMercator& frame) {
    std::ostringstream out;
    out << "scenario,time,lat,lon,dac_u_m_s,dac_v_m_s,replanned,replan_compute_s,replan\n";
    char line[256];
    for (const ScenarioResult& s : sim.scenarios) {
        for (const SurfacingRecord& r : s.outcome.surfacing_log) {
            const GeoPoint g = frame.inverse(PlanePoint{r.x_m, r.y_m});
            std::snprintf(line, sizeof line, "%s,%s,%.6f,%.6f,%.4f,%.4f,%d,%.4f,", s.name.substr(1, 1).c_str(),
                          format_iso8601_utc(static_cast<std::int64_t>(r.t_utc_s)).c_str(), g.lat_deg, g.lon_deg,
                          r.dac_u_m_s, r.dac_v_m_s, r.replanned ? 1 : 0, r.replan_compute_s);
            out << line << '"' << r.replan_note << "\"\n";  // the replanner's status and estimate ((c) only)
        }
    }
    return out.str();
}

// The four tracks over arrows of the true current at departure.
std::string sim_svg(const MissionSimulation& sim, const LoadedTile& truth, const Mission& mission) {
    const tile::TileHeader& h = truth.tile.header;
    const TileCurrentModel ocean(truth.tile, InterpolationMethods{});
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const ScenarioResult& s : sim.scenarios) {
        for (const TrackPoint& p : s.outcome.track) {
            x0 = std::min(x0, p.x_m), y0 = std::min(y0, p.y_m), x1 = std::max(x1, p.x_m), y1 = std::max(y1, p.y_m);
        }
    }
    const double pad = 0.1 * std::max(x1 - x0, y1 - y0) + h.spacing_m;
    x0 -= pad, y0 -= pad, x1 += pad, y1 += pad;
    const double scale = 900.0 / (x1 - x0), height = (y1 - y0) * scale;
    const auto sx = [&](double x) { return 20 + (x - x0) * scale; };
    const auto sy = [&](double y) { return 50 + (y1 - y) * scale; };
    std::ostringstream svg;
    char t[256];
    std::snprintf(t, sizeof t,
                  "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"940\" "
                  "height=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" "
                  "fill=\"white\"/>\n",
                  height + 130);
    svg << t;
    svg << "<text x=\"20\" y=\"22\" font-size=\"16\">glidepath sim: four ways through the true ocean, departure "
        << format_iso8601_utc(static_cast<std::int64_t>(sim.depart_utc_s)) << "</text>\n";
    svg << "<text x=\"20\" y=\"40\">arrows: the true current at departure near the surface</text>\n";
    const double step = (x1 - x0) / 30.0;
    double vmax = 0.05;
    for (double y = y0 + step / 2; y < y1; y += step) {
        for (double x = x0 + step / 2; x < x1; x += step) {
            const CurrentSample c = ocean.sample(x, y, 0, sim.depart_utc_s);
            if (has_current(c.status)) vmax = std::max(vmax, std::hypot(c.u_m_s, c.v_m_s));
        }
    }
    svg << "<g stroke=\"#9ecae1\" stroke-width=\"1.5\">\n";
    for (double y = y0 + step / 2; y < y1; y += step) {
        for (double x = x0 + step / 2; x < x1; x += step) {
            const CurrentSample c = ocean.sample(x, y, 0, sim.depart_utc_s);
            if (!has_current(c.status)) continue;
            const double k = 0.9 * step * scale / vmax;
            std::snprintf(t, sizeof t, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"/>\n", sx(x), sy(y),
                          sx(x) + c.u_m_s * k, sy(y) - c.v_m_s * k);
            svg << t;
        }
    }
    svg << "</g>\n";
    const char* colours[4] = {"#000000", "#1f78b4", "#e31a1c", "#33a02c"};
    for (std::size_t k = 0; k < sim.scenarios.size(); ++k) {
        svg << "<polyline fill=\"none\" stroke=\"" << colours[k % 4] << "\" stroke-width=\"2\" points=\"";
        const std::vector<TrackPoint>& track = sim.scenarios[k].outcome.track;
        for (std::size_t i = 0; i < track.size(); i += 10) {
            std::snprintf(t, sizeof t, "%.1f,%.1f ", sx(track[i].x_m), sy(track[i].y_m));
            svg << t;
        }
        svg << "\"/>\n";
        std::snprintf(t, sizeof t, "<line x1=\"20\" y1=\"%.0f\" x2=\"50\" y2=\"%.0f\" stroke=\"%s\" stroke-width=\"3\"/>"
                      "<text x=\"56\" y=\"%.0f\">",
                      height + 70 + 16.0 * k, height + 70 + 16.0 * k, colours[k % 4], height + 74 + 16.0 * k);
        svg << t << sim.scenarios[k].name << ": "
            << (sim.scenarios[k].outcome.arrived
                    ? format_duration(sim.scenarios[k].outcome.arrival_utc_s - sim.depart_utc_s)
                    : "not arrived (" + sim.scenarios[k].outcome.stop_reason + ")")
            << "</text>\n";
    }
    (void)mission;
    svg << "</svg>\n";
    return svg.str();
}

void run_sim(const SimOptions& o) {
    Mission mission = read_mission_file(o.mission_file);
    if (!o.coastline.empty()) mission.coastline_source = o.coastline;
    if (!o.waypoints_from.empty()) take_targets_from_goto_list(o.waypoints_from, mission);
    if (!o.glider_file.empty()) apply_glider_file(o.glider_file, mission);
    // Flags override the mission (and glider) file, for the plans and the glider alike.
    if (!o.depart.empty()) mission.depart_utc_s = parse_iso8601_utc(o.depart, "--depart");
    // Numeric flags: a value outside its range is refused, never ignored.
    if (o.speed_m_s) {
        check_in_range("--speed", *o.speed_m_s, 0.05, 5.0, " m/s");
        mission.speed_m_s = *o.speed_m_s;
    }
    if (o.surface_hours) check_in_range("--surface-hours", *o.surface_hours, 0.05, 48.0, " h");
    if (o.drift_minutes) check_in_range("--drift-minutes", *o.drift_minutes, 0.0, 240.0, " min");
    if (o.vertical_speed_m_s) check_in_range("--vertical-speed", *o.vertical_speed_m_s, 0.01, 1.0, " m/s");
    check_in_range("--dt", o.dt_s, 0.1, 600.0, " s");
    check_in_range("--max-days", o.max_days, 0.01, 365.0, " days");
    if (o.surface_hours) mission.surface_interval_h = *o.surface_hours;
    if (o.drift_minutes) mission.surface_time_min = *o.drift_minutes;
    if (o.vertical_speed_m_s) mission.vertical_speed_m_s = *o.vertical_speed_m_s;
    const bool terminal = isatty(STDERR_FILENO) != 0;
    if (terminal) std::fprintf(stderr, "glidepath sim: reading the truth and the forecast...\r");
    // Without --truth the truth is the forecast (perturbed, if asked).
    const std::vector<std::string>& truth_inputs = o.truth.empty() ? o.forecast : o.truth;
    const LoadedTile forecast = load_forecast(o.forecast, "", "", forecast_area(mission));
    LoadedTile truth = load_forecast(truth_inputs, "", "", forecast_area(mission));
    std::string truth_name = truth_inputs.front();
    if (!o.perturb_truth.empty()) {
        const TruthPerturbation perturbation = parse_truth_perturbation(o.perturb_truth, "--perturb-truth");
        const TransverseMercator truth_frame = tile_frame(truth.tile.header);
        if (!mission.start || !mission.goal) throw InputError(o.mission_file + ": the mission needs a start and a goal");
        const PlanePoint start = truth_frame.forward(GeoPoint{mission.start->lat_deg, mission.start->lon_deg});
        const PlanePoint goal = truth_frame.forward(GeoPoint{mission.goal->lat_deg, mission.goal->lon_deg});
        truth = perturb_tile(truth, perturbation, start, goal);
        truth_name += " perturbed " + perturbation.spec();
    }
    GliderModel model;
    model.surface_interval_s = mission.surface_interval_h * 3600.0;
    model.surface_drift_s = mission.surface_time_min * 60.0;
    model.vertical_speed_m_s = mission.vertical_speed_m_s;
    model.dt_s = o.dt_s;
    // The harness glider errs as the plans' error flights assume (the mission's
    // or the glider file's measured errors), unless the flags say otherwise.
    model.dr_speed_error_fraction = o.dr_speed_error.value_or(mission.estimate_errors.dr_speed_error_fraction);
    model.compass_bias_deg = o.compass_bias_deg.value_or(mission.estimate_errors.compass_bias_deg);
    model.surface_drift_in_dac_fraction = o.drift_in_dac.value_or(mission.estimate_errors.surface_drift_in_dac_fraction);
    if (terminal) std::fprintf(stderr, "glidepath sim: planning with the forecast and with the truth...\r");
    const SimulationProgress progress = [&](double flown_s, std::size_t replans) {
        if (!terminal) return;
        std::fprintf(stderr, "glidepath sim: flying (a)-(d); (c) at day %.1f of at most %.0f, %zu replans     \r",
                     flown_s / 86400.0, o.max_days, replans);
    };
    const MissionSimulation sim = simulate_mission(forecast, truth, mission, model, o.max_days * 86400.0, progress);
    const TransverseMercator frame = tile_frame(forecast.tile.header);
    OutputFolder folder(o.out);
    write_file_atomically(folder.path() + "/track.csv", tracks_csv(sim, frame));
    write_file_atomically(folder.path() + "/surfacings.csv", surfacings_csv(sim, frame));
    write_file_atomically(folder.path() + "/sim.svg", sim_svg(sim, truth, mission));
    const std::string table = simulation_table(sim);
    write_file_atomically(folder.path() + "/summary.txt", table);
    write_file_atomically(folder.path() + "/sim.json", simulation_json(sim, truth_name, o.forecast.front()));
    folder.commit();
    if (terminal) std::fprintf(stderr, "%90s\r", "");
    std::fputs(table.c_str(), stdout);
    double integration = 0, replanning = 0;
    for (const ScenarioResult& s : sim.scenarios) {
        integration += s.outcome.integration_s;
        replanning += s.outcome.replan_compute_s;
    }
    std::printf("glider integration %.3f s, onboard replanning %.3f s; outputs in %s/: track.csv, surfacings.csv, "
                "sim.svg, summary.txt, sim.json\n",
                integration, replanning, o.out.c_str());
}

}  // namespace

void add_sim_command(CLI::App& app) {
    auto o = std::make_shared<SimOptions>();
    CLI::App* c = app.add_subcommand(
        "sim",
        "Fly a mission through a 'true' ocean (TRUTH) that differs from the forecast it was planned with:\n"
        "(a) straight line with current correction, (b) the plan, (c) the plan with onboard replanning at\n"
        "every surfacing, (d) a plan made with the truth. TRUTH and FORECAST are tile or netCDF files; the\n"
        "fixture generator's --shift-hours, --scale, --jet-offset-km and --eddy make perturbed truths.");
    c->add_option("--truth", o->truth, "the ocean the glider flies through (default: the forecast)")->check(file_or_url());
    c->add_option("--perturb-truth", o->perturb_truth,
                  "make the truth a perturbed copy: \"shift_h=H;scale=S;bias=U,V;displace_km=DX,DY;eddy=F,RIGHT_KM,SPEED,RADIUS_KM\" "
                  "(host/sim/truth_perturbation.hpp)");
    c->add_option("--forecast", o->forecast, "the forecast the plans are made with")->required()->check(file_or_url());
    c->add_option("--mission,-m", o->mission_file, "mission file (TOML; start, goal, departure needed)")->required()->check(CLI::ExistingFile);
    c->add_option("--glider", o->glider_file,
                  "glider file (glider.toml, measured from real dives by glidepath glider): its [glider] keys override "
                  "the mission file's, for the plans and the simulated glider")
        ->check(CLI::ExistingFile);
    c->add_option("--out,-o", o->out, "output folder (replaced whole on success)")->required();
    c->add_option("--depart", o->depart, "departure, ISO 8601 UTC (default: the mission file's)");
    c->add_option("--speed", o->speed_m_s, "glider speed through the water, m/s (default: the mission file's)");
    c->add_option("--waypoints-from", o->waypoints_from,
                  "a pilot's goto list (goto_lNN.ma) as the mission's targets, in order, the last the goal")
        ->check(CLI::ExistingFile);
    c->add_option("--coastline", o->coastline,
                  "GSHHG coastline (auto, f, h, i, l, c, none or a file): the plans and replans keep clear of it and "
                  "the truth runs aground on it (default: the mission file's, auto)");
    c->add_option("--surface-hours", o->surface_hours, "surfacing timer (default: [glider] surface_interval_h, 4)");
    c->add_option("--drift-minutes", o->drift_minutes, "time at the surface each surfacing (default: [glider] surface_time_min, 15)");
    c->add_option("--vertical-speed", o->vertical_speed_m_s, "dive and climb rate, m/s (default: [glider] vertical_speed_m_s, 0.15)");
    c->add_option("--dt", o->dt_s, "integration step, s")->capture_default_str();
    c->add_option("--max-days", o->max_days, "give up after this long")->capture_default_str();
    c->add_option("--dr-speed-error", o->dr_speed_error,
                  "the simulated glider's dead reckoning takes its speed through the water this fraction too high "
                  "(default: [glider] dr_speed_error_fraction, 0.05)")
        ->check(CLI::Range(-0.5, 0.5));
    c->add_option("--compass-bias-deg", o->compass_bias_deg,
                  "the simulated glider's compass error, degrees (default: [glider] compass_bias_deg, 2)")
        ->check(CLI::Range(-30.0, 30.0));
    c->add_option("--drift-in-dac", o->drift_in_dac,
                  "fraction of each surfacing's drift before the GPS fix, counted in the DAC (0 to 1; default: [glider] "
                  "surface_drift_in_dac_fraction, 0.2)")
        ->check(CLI::Range(0.0, 1.0));
    c->callback([o] { run_sim(*o); });
}

}  // namespace glidepath
