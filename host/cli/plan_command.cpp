// glidepath plan: a forecast and a mission in, a time-optimal plan and every
// file a pilot uploads or looks at out (plan_outputs.hpp).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/atomic_file.hpp"
#include "common/utc_time.hpp"
#include "common/command_line_values.hpp"
#include "cli/commands.hpp"
#include "cli/file_or_url.hpp"
#include "ingest/forecast_loading.hpp"
#include "ingest/forecast_source.hpp"
#include "glidepath/tile_format.hpp"
#include "common/input_error.hpp"
#include "plan/mission.hpp"
#include "plan/mission_planner.hpp"
#include "plan/region_growth.hpp"
#include "outputs/output_folder.hpp"
#include "outputs/plan_outputs.hpp"
#include "ingest/tile_budget.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"

namespace glidepath {

namespace {

struct PlanOptions {
    std::vector<std::string> inputs;
    std::string out, mission_file, glider_file, start_from_glider, start, goal, depart, region, method, depth_method, time_method, u_name, v_name;
    std::optional<std::size_t> realization;
    std::string depart_sweep, speed_sweep, algorithm, coastline, waypoints_from;
    // Unset unless given; a given value is checked like any other.
    std::optional<double> speed_m_s, spacing_m, tile_spacing_m, extra_time_s, max_compute_s, search_weight;
    std::optional<int> stencil_radius, max_waypoints;
    bool compare_interpolation = false;
    std::string command_line;
};

Mission mission_from(const PlanOptions& options) {
    Mission m = options.mission_file.empty() ? Mission{} : read_mission_file(options.mission_file);
    if (options.mission_file.empty()) m.speed_source = "glidepath's default";
    if (!options.glider_file.empty()) apply_glider_file(options.glider_file, m);
    if (!options.start_from_glider.empty()) {
        const GliderFix fix = last_glider_fix(options.start_from_glider);
        m.start = GeoPosition{fix.lat_deg, fix.lon_deg};
        m.depart_utc_s = static_cast<std::int64_t>(std::llround(fix.utc_s));
    }
    if (!options.start.empty()) m.start = parse_position(options.start, "--start");
    if (!options.goal.empty()) m.goal = parse_position(options.goal, "--goal");
    if (!options.depart.empty()) m.depart_utc_s = parse_iso8601_utc(options.depart, "--depart");
    if (!options.coastline.empty()) m.coastline_source = options.coastline;
    if (!options.waypoints_from.empty()) {
        if (!options.goal.empty()) throw InputError("--goal and --waypoints-from both give the goal: give one");
        take_targets_from_goto_list(options.waypoints_from, m);
    }
    // Numeric flags: a value outside its range is refused, never ignored.
    const auto in_range = check_in_range;
    if (options.speed_m_s) {
        in_range("--speed", *options.speed_m_s, 0.05, 5.0, " m/s");
        m.speed_m_s = *options.speed_m_s;
        m.speed_source = "--speed";
    }
    if (!options.region.empty()) m.region = parse_region(options.region, "--region");
    if (options.spacing_m) {
        in_range("--spacing", *options.spacing_m, 100.0, 1.0e5, " m");
        m.lattice_spacing_m = *options.spacing_m;
    }
    if (options.stencil_radius) {
        in_range("--stencil", *options.stencil_radius, 1, 5, "");
        m.stencil_radius = *options.stencil_radius;
    }
    if (options.tile_spacing_m) {
        in_range("--tile-spacing", *options.tile_spacing_m, 10.0, 1.0e5, " m");
        m.tile_spacing_m = *options.tile_spacing_m;
    }
    if (options.max_waypoints) {
        in_range("--max-waypoints", *options.max_waypoints, 1, 64, "");
        m.max_waypoints_per_list = *options.max_waypoints;
    }
    if (options.extra_time_s) {
        in_range("--extra-time", *options.extra_time_s, 0.0, 30 * 86400.0, " s");
        m.extra_time_for_fewer_waypoints_s = *options.extra_time_s;
    }
    if (options.max_compute_s) {
        in_range("--max-compute", *options.max_compute_s, 0.0, 86400.0, " s (0: unlimited)");
        m.max_compute_s = *options.max_compute_s;
    }
    if (options.search_weight) {
        in_range("--search-weight", *options.search_weight, 1.0, kMaxSearchWeight, " (1: the lattice's best path)");
        m.search_weight = *options.search_weight;
    }
    if (!options.method.empty()) m.horizontal = parse_resample_method(options.method, "--method");
    if (!options.depth_method.empty()) m.depth_method = parse_axis_method(options.depth_method, "--depth-method");
    if (!options.time_method.empty()) m.time_method = parse_axis_method(options.time_method, "--time-method");
    if (!options.algorithm.empty()) {
        if (options.algorithm == "astar") m.algorithm = SearchAlgorithm::astar;
        else if (options.algorithm == "dijkstra") m.algorithm = SearchAlgorithm::dijkstra;
        else throw InputError("--algorithm: '" + options.algorithm + "' is not astar or dijkstra");
    }
    return m;
}

void print_row(const char* label, const PlannedMission& p) {
    std::printf("%-28s %-13s %-15s %9.2f km %7.3f s\n", label,
                format_duration(p.route.back().plan.arrival_utc_s - p.request.depart_utc_s).c_str(),
                p.straight_line_time_s ? format_duration(*p.straight_line_time_s).c_str() : "impassable", p.route_length_m / 1000,
                p.compute_s);
}

void run_plan(const PlanOptions& options) {
    const bool terminal = isatty(STDERR_FILENO) != 0;
    Mission mission = mission_from(options);
    if (terminal) std::fprintf(stderr, "glidepath: reading the forecast...\r");
    ForecastArea area = forecast_area(mission);
    area.realization = options.realization;
    const LoadedTile tile = load_forecast(options.inputs, options.u_name, options.v_name, area);
    PlanContext context;
    context.forecast_name = options.inputs.front();
    context.command_line = options.command_line;
    context.created_utc_s = file_creation_utc_s();

    // The studies share the loaded forecast and current model between runs.
    if (!options.depart_sweep.empty()) {
        const std::size_t a = options.depart_sweep.find(','), b = options.depart_sweep.rfind(',');
        if (a == std::string::npos || a == b) throw InputError("--depart-sweep: expected FROM,TO,STEP_HOURS");
        const std::int64_t from = parse_iso8601_utc(options.depart_sweep.substr(0, a), "--depart-sweep FROM");
        const std::int64_t to = parse_iso8601_utc(options.depart_sweep.substr(a + 1, b - a - 1), "--depart-sweep TO");
        const double step_h = parse_number_list(options.depart_sweep.substr(b + 1), 1, "--depart-sweep STEP_HOURS")[0];
        if (!(step_h > 0) || to < from) throw InputError("--depart-sweep: need FROM <= TO and a positive step");
        const MissionField field(tile, mission);
        std::printf("%-22s %-22s %-13s %s\n", "departure", "arrival", "travel time", "path length");
        std::int64_t best_depart = from;
        double best_arrival = 1e300;
        for (std::int64_t depart = from; depart <= to; depart += static_cast<std::int64_t>(step_h * 3600)) {
            Mission m = mission;
            m.depart_utc_s = depart;
            try {
                const PlannedMission p = plan_mission(tile, field, m);
                const double arrival = p.route.back().plan.arrival_utc_s;
                std::printf("%-22s %-22s %-13s %.2f km\n", format_iso8601_utc(depart).c_str(),
                            format_iso8601_utc(static_cast<std::int64_t>(arrival)).c_str(),
                            format_duration(arrival - depart).c_str(), p.route_length_m / 1000);
                if (arrival < best_arrival) {
                    best_arrival = arrival;
                    best_depart = depart;
                }
            } catch (const InputError& error) {
                std::printf("%-22s no plan: %s\n", format_iso8601_utc(depart).c_str(), error.what());
            }
        }
        std::printf("best departure %s (earliest arrival); the outputs are for it\n", format_iso8601_utc(best_depart).c_str());
        mission.depart_utc_s = best_depart;
    }
    if (!options.speed_sweep.empty()) {
        const MissionField field(tile, mission);
        std::printf("%-28s %-13s %-13s %12s %9s\n", "speed (Table VI)", "travel time", "straight line", "path length", "compute");
        std::stringstream list(options.speed_sweep);
        for (std::string item; std::getline(list, item, ',');) {
            Mission m = mission;
            m.speed_m_s = parse_number_list(item, 1, "--speed-sweep")[0];
            const PlannedMission p = plan_mission(tile, field, m);
            print_row((item + " m/s").c_str(), p);
        }
    }
    if (options.compare_interpolation) {
        std::printf("%-28s %-13s %-13s %12s %9s\n", "x/y method (Table III)", "travel time", "straight line", "path length",
                    "compute");
        for (ResampleMethod method : {ResampleMethod::nearest, ResampleMethod::bilinear, ResampleMethod::bicubic}) {
            Mission m = mission;
            m.horizontal = method;
            const MissionField field(tile, m);
            print_row(resample_method_name(method), plan_mission(tile, field, m));
        }
        std::printf("%-28s %-13s %-13s %12s %9s\n", "z,t method (Table IV)", "travel time", "straight line", "path length",
                    "compute");
        for (AxisMethod method : {AxisMethod::nearest, AxisMethod::linear, AxisMethod::akima, AxisMethod::cubic}) {
            Mission m = mission;
            m.depth_method = method;
            m.time_method = method;
            const MissionField field(tile, m);
            print_row(axis_method_name(method), plan_mission(tile, field, m));
        }
    }

    if (terminal) std::fprintf(stderr, "glidepath: planning...                 \r");
    const MissionField given_field(tile, mission);
    const GrownPlan grown = plan_mission_growing_region(tile, given_field, mission, [&](const ForecastArea& grown_area) {
        ForecastArea member_area = grown_area;
        member_area.realization = options.realization;
        return std::make_unique<LoadedTile>(load_forecast(options.inputs, options.u_name, options.v_name, member_area));
    });
    const PlannedMission& plan = grown.plan;
    OutputFolder folder(options.out);
    write_plan_outputs(folder.path(), plan, grown.tile_or(tile), grown.field_or(given_field), context);
    std::string onboard_note;
    if (mission.onboard_tile_max_bytes > 0) {
        // The forecast planned with, for the glider, within the byte budget.
        const LoadedTile& planned_with = grown.tile_or(tile);
        std::vector<std::uint8_t> bytes = planned_with.bytes;
        char text[200];
        if (bytes.size() > static_cast<std::size_t>(mission.onboard_tile_max_bytes)) {
            if (planned_with.tile.header.budgeted()) {
                throw InputError("[tiles] onboard_max_bytes: the forecast is already a budgeted tile larger than the budget");
            }
            const BudgetedTile budgeted = make_budgeted_tile(content_of(planned_with), static_cast<std::size_t>(mission.onboard_tile_max_bytes));
            bytes = budgeted.bytes;
            std::snprintf(text, sizeof text, ", onboard.tile (%zu bytes: %s; rms %.2f cm/s, max %.2f cm/s against the forecast)",
                          bytes.size(), budgeted.lossless ? "the full tile" : budgeted.representation.describe().c_str(),
                          100 * budgeted.fidelity.rms_error_m_s, 100 * budgeted.fidelity.max_error_m_s);
        } else {
            std::snprintf(text, sizeof text, ", onboard.tile (%zu bytes: the forecast planned with, within the budget)", bytes.size());
        }
        onboard_note = text;
        write_file_atomically(folder.path() + "/onboard.tile", bytes.data(), bytes.size());
    }
    folder.commit();
    if (terminal) std::fprintf(stderr, "                                        \r");
    std::fputs(plan_summary(plan).c_str(), stdout);
    std::printf("outputs in %s/: plan.json, %zu goto_lNN.ma + yoNN.ma, surfac06.ma, route.geojson/.kml/.gpx/.csv, map.svg, plan.html%s\n",
                options.out.c_str(), plan.goto_lists.size(), onboard_note.c_str());
}

}  // namespace

void add_plan_command(CLI::App& app) {
    auto o = std::make_shared<PlanOptions>();
    CLI::App* c = app.add_subcommand(
        "plan",
        "Plan a time-optimal glider mission through a forecast (tile or netCDF) and write the files a pilot uploads.\n"
        "Every mission-file key is documented in fixtures/demo/mission.toml; flags override the file.\n"
        "Defaults: region = start-goal box + 50 km, clipped to the forecast; lattice = the forecast's spacing\n"
        "(1-5 km) with 32 directions (within 1% of finer settings, docs/planning.md); where the currents exceed\n"
        "2.2x the glider's speed, 0.5 km with 16 directions where they may beat the glider and 2 km elsewhere;\n"
        "A* (weighted 1.1 in strong currents); bilinear/linear/linear.");
    c->add_option("forecast", o->inputs, "a tile file, or netCDF file(s) or URL(s) converted on the fly")->required()->check(file_or_url());
    c->add_option("--out,-o", o->out, "output folder (replaced whole, only when the plan succeeded)")->required();
    c->add_option("--mission,-m", o->mission_file, "mission file (TOML)")->check(CLI::ExistingFile);
    c->add_option("--glider", o->glider_file,
                  "glider file (glider.toml, measured from real dives by glidepath glider): its [glider] keys override "
                  "the mission file's")
        ->check(CLI::ExistingFile);
    c->add_option("--start-from-glider", o->start_from_glider,
                  "a glidepath glider output folder: start from its last fix (state.txt), departing at its time "
                  "(--start and --depart still override)");
    c->add_option("--start", o->start, "start LAT,LON (decimal degrees)");
    c->add_option("--goal", o->goal, "goal LAT,LON (decimal degrees)");
    c->add_option("--depart", o->depart, "departure, ISO 8601 UTC");
    c->add_option("--waypoints-from", o->waypoints_from,
                  "a pilot's goto list (goto_lNN.ma): its waypoints are the mission's targets, passed in order from the "
                  "start, the last the goal (a looping or closest-first list is read as one traverse from its first point)")
        ->check(CLI::ExistingFile);
    c->add_option("--coastline", o->coastline,
                  "GSHHG coastline the route keeps [coastline] clearance_m off: auto (the finest installed), f, h, i, l, c, "
                  "none, or a binned_GSHHS_?.nc file (default: the mission file's, auto)");
    c->add_option("--speed", o->speed_m_s, "glider speed through the water, m/s (default 0.3)");
    c->add_option("--realization", o->realization, "ensemble netCDF: the member to plan with (realization dimension, from 0)");
    c->add_option("--region", o->region, "S,W,N,E: the planning area (default: start-goal box + margin)");
    c->add_option("--spacing", o->spacing_m, "lattice spacing, m");
    c->add_option("--stencil", o->stencil_radius, "stencil radius 1-5: 8, 16, 32, 48 or 80 directions (default 3; 2 in strong currents)");
    c->add_option("--algorithm", o->algorithm, "astar (default) or dijkstra");
    c->add_option("--method", o->method, "x/y interpolation: nearest, bilinear (default), bicubic");
    c->add_option("--depth-method", o->depth_method, "depth interpolation: nearest, linear (default), cubic, akima");
    c->add_option("--time-method", o->time_method, "time interpolation: nearest, linear (default), cubic, akima");
    c->add_option("--max-waypoints", o->max_waypoints, "waypoints per goto list (default 8)");
    c->add_option("--extra-time", o->extra_time_s, "seconds of arrival a pilot gives up for fewer waypoints (default 0)");
    c->add_option("--max-compute", o->max_compute_s, "search wall-clock budget in seconds (default unlimited)");
    c->add_option("--search-weight", o->search_weight,
                  "A* weight 1-4: a lattice path within that factor of the best, found faster (default 1; 1.1 in strong currents)");
    c->add_option("--tile-spacing", o->tile_spacing_m, "netCDF input: tile spacing, m (default 2000)");
    c->add_option("--u", o->u_name, "netCDF input: eastward velocity variable");
    c->add_option("--v", o->v_name, "netCDF input: northward velocity variable");
    c->add_option("--depart-sweep", o->depart_sweep, "FROM,TO,STEP_HOURS: plan each departure, report the best");
    c->add_option("--speed-sweep", o->speed_sweep, "a,b,c: plan at each glider speed (the paper's Table VI)");
    c->add_flag("--compare-interpolation", o->compare_interpolation,
                "plan with every x/y and z,t interpolation method (Tables III and IV)");
    c->callback([o, &app] {
        o->command_line = "glidepath plan";
        for (const std::string& arg : app.remaining()) o->command_line += " " + arg;
        run_plan(*o);
    });
}

}  // namespace glidepath
