// glidepath tiles: real CF netCDF forecasts into a compact tile file.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>

#include "common/utc_time.hpp"
#include "common/atomic_file.hpp"
#include "common/command_line_values.hpp"
#include "cli/commands.hpp"
#include "cli/file_or_url.hpp"
#include "ingest/forecast_source.hpp"
#include "ingest/remote_file.hpp"
#include "common/input_error.hpp"
#include "ingest/forecast_loading.hpp"
#include "ingest/tile_budget.hpp"
#include "ingest/tile_update_encoder.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"
#include "ingest/tile_summary.hpp"

namespace glidepath {

namespace {

struct TilesOptions {
    std::vector<std::string> inputs;
    std::string out, region, depth = "0,1000", time, method = "bilinear", u_name, v_name;
    double spacing_m = 2000.0;
    int block_cells = 16;
    std::optional<std::size_t> max_bytes;
    std::string update_from;
    bool quiet = false;
    std::optional<std::size_t> realization;
    std::string levels;
};

// --update-from BASE: the update from BASE to the newer forecast `content`.
void write_update(const TilesOptions& options, const TileContent& content, std::chrono::steady_clock::time_point started) {
    if (!options.max_bytes) throw InputError("--update-from: needs --max-bytes (the update's budget)");
    const TileUpdate update = make_tile_update(read_file_bytes(options.update_from), content, *options.max_bytes);
    write_file_atomically(options.out, update.bytes.data(), update.bytes.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (options.quiet) return;
    std::printf("wrote update %s (%zu bytes) in %.3f s: %zu of %zu chunks sent (%zu for knots the base lacks) at %dx the base's "
                "coefficient step, the rest reused\n",
                options.out.c_str(), update.bytes.size(), seconds, update.chunks_sent, update.chunks_total, update.chunks_new_knots,
                1 << update.step_shift);
    std::printf("updated tile: %zu bytes; against the newer forecast rms %.2f cm/s, max %.2f cm/s (the base alone: rms %.2f, "
                "max %.2f cm/s); largest change left unsent %.2f cm/s\n",
                update.result.size(), 100 * update.result_fidelity.rms_error_m_s, 100 * update.result_fidelity.max_error_m_s,
                100 * update.stale_fidelity.rms_error_m_s, 100 * update.stale_fidelity.max_error_m_s,
                100 * update.largest_unsent_change_m_s);
}

// A tile file as input: re-encoded within the budget (region, depth and
// time options do not apply: the tile's own grid is kept).
bool run_tiles_from_tile(const TilesOptions& options, std::chrono::steady_clock::time_point started) {
    if (options.inputs.size() != 1 || !is_tile_file(options.inputs.front())) return false;
    const std::string& input = options.inputs.front();
    if (!options.max_bytes) throw InputError(input + ": a tile as input needs --max-bytes (it is re-encoded within the budget)");
    if (!options.region.empty() || !options.time.empty()) {
        throw InputError(input + ": --region and --time apply to netCDF input, not to a tile");
    }
    const LoadedTile full = load_tile_file(input);
    if (full.tile.header.budgeted()) throw InputError(input + ": already a budgeted tile; give the full tile it was made from");
    if (!options.update_from.empty()) {
        write_update(options, content_of(full), started);
        return true;
    }
    BudgetedTile budgeted = make_budgeted_tile(content_of(full), *options.max_bytes);
    const LoadedTile check = load_tile_bytes(budgeted.bytes, options.out + " (before writing)");
    write_file_atomically(options.out, budgeted.bytes.data(), budgeted.bytes.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (options.quiet) return true;
    std::printf("budget: %zu representations tried for a %zu-byte budget\n", budgeted.candidates_tried, *options.max_bytes);
    for (const std::string& note : budgeted.notes) std::printf("budget: %s\n", note.c_str());
    std::printf("wrote %s (%zu bytes) in %.3f s from %s\n", options.out.c_str(), budgeted.bytes.size(), seconds, input.c_str());
    std::fputs(summarise_tile(check, options.out).c_str(), stdout);
    return true;
}

void run_tiles(const TilesOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    if (run_tiles_from_tile(options, started)) return;
    ForecastOpenOptions open_options;
    open_options.u_name = options.u_name;
    open_options.v_name = options.v_name;
    open_options.realization = options.realization;
    if (!options.levels.empty()) open_options.fixed_depths_m = parse_number_list(options.levels, 0, "--levels (D1,D2,... metres)");
    const ForecastSource source = open_forecast(local_inputs(options.inputs), open_options);  // URLs fetched into the cache

    TileRequest request;
    if (!options.region.empty()) request.region = parse_region(options.region, "--region");
    const std::vector<double> depth = parse_number_list(options.depth, 2, "--depth (MIN,MAX metres)");
    request.depth_min_m = depth[0];
    request.depth_max_m = depth[1];
    if (!options.time.empty()) {
        const auto window = parse_time_window(options.time, "--time");
        request.time_start_utc_s = window.first;
        request.time_end_utc_s = window.second;
    }
    request.spacing_m = options.spacing_m;
    request.method = parse_resample_method(options.method, "--method");
    if (options.block_cells < 1 || options.block_cells > 256) throw InputError("--block: must be 1-256 cells");
    request.block_cells = static_cast<std::uint16_t>(options.block_cells);
    std::string label = options.inputs.front();
    const std::size_t slash = label.find_last_of('/');
    if (slash != std::string::npos) label = label.substr(slash + 1);
    request.source_label = label;
    request.created_utc_s = file_creation_utc_s();

    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    if (!options.update_from.empty()) {
        for (const std::string& note : report.notes) std::printf("note: %s\n", note.c_str());
        write_update(options, content, started);
        return;
    }
    std::vector<std::uint8_t> bytes;
    std::vector<std::string> budget_notes;
    if (options.max_bytes) {
        if (*options.max_bytes < 1024) throw InputError("--max-bytes: must be at least 1024 bytes");
        BudgetedTile budgeted = make_budgeted_tile(content, *options.max_bytes);
        bytes = std::move(budgeted.bytes);
        budget_notes = std::move(budgeted.notes);
        char text[160];
        std::snprintf(text, sizeof text, "%zu representations tried for a %zu-byte budget", budgeted.candidates_tried,
                      *options.max_bytes);
        budget_notes.insert(budget_notes.begin(), text);
    } else {
        bytes = encode_tile(content);
    }
    // Verify what we wrote with the onboard reader before it replaces anything.
    const LoadedTile check = load_tile_bytes(bytes, options.out + " (before writing)");
    write_file_atomically(options.out, bytes.data(), bytes.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (options.quiet) return;
    for (const std::string& note : report.notes) std::printf("note: %s\n", note.c_str());
    for (const std::string& note : budget_notes) std::printf("budget: %s\n", note.c_str());
    std::printf("wrote %s (%zu bytes) in %.3f s, %s resampling from u=%s v=%s\n", options.out.c_str(), bytes.size(),
                seconds, resample_method_name(request.method), source.u.name.c_str(), source.v.name.c_str());
    std::fputs(summarise_tile(check, options.out).c_str(), stdout);
}

}  // namespace

void add_tiles_command(CLI::App& app) {
    auto options = std::make_shared<TilesOptions>();
    CLI::App* command = app.add_subcommand(
        "tiles", "Convert CF netCDF ocean forecasts into a compact, verified glidepath tile file");
    command->add_option("forecast", options->inputs,
                        "netCDF file(s) or http(s):// URL(s); u and v may be in separate files, a forecast in several along time; "
                        "or one full tile file to re-encode with --max-bytes")
        ->required()
        ->check(file_or_url());
    command->add_option("--out,-o", options->out, "tile file to write (atomically)")->required();
    command->add_option("--realization", options->realization,
                        "ensemble files: the member to convert (its realization dimension, from 0)");
    command->add_option("--region", options->region,
                        "S,W,N,E in degrees (default: the forecast's coverage, at most 2000 km a side)");
    command->add_option("--depth", options->depth, "MIN,MAX depth in metres to keep, plus one level beyond each")
        ->capture_default_str();
    command->add_option("--levels", options->levels,
                        "D1,D2,... metres: the depths s-coordinate (ROMS) levels are read at (default 0, 5, ... 30, 40, 50, "
                        "60, 75, 100, 125, 150, 200, ... to the deepest seabed)");
    command->add_option("--time", options->time,
                        "START,END in ISO 8601 UTC to keep, plus one step beyond each (default: all)");
    command->add_option("--spacing", options->spacing_m, "grid spacing of the tile in metres")->capture_default_str();
    command->add_option("--method", options->method, "x/y resampling: nearest, bilinear or bicubic")
        ->capture_default_str();
    command->add_option("--u", options->u_name, "name of the eastward (or grid-x) velocity variable");
    command->add_option("--v", options->v_name, "name of the northward (or grid-y) velocity variable");
    command->add_option("--block", options->block_cells, "block edge in cells (unit of partial updates)")
        ->capture_default_str();
    command->add_option("--max-bytes", options->max_bytes,
                        "write the most faithful budgeted (version 2) tile of at most this many bytes, for Iridium");
    command->add_option("--update-from", options->update_from,
                        "write, instead of a tile, the update (within --max-bytes) that turns this budgeted tile the glider has "
                        "into the newer forecast (same --region, --depth, --spacing)")
        ->check(CLI::ExistingFile);
    command->add_flag("--quiet,-q", options->quiet, "print nothing on success");
    command->callback([options] { run_tiles(*options); });
}

}  // namespace glidepath
