#include "ingest/forecast_aggregation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "common/input_error.hpp"
#include "common/text_helpers.hpp"
#include "common/utc_time.hpp"
#include "ingest/cf_coordinates.hpp"
#include "ingest/cf_time.hpp"

namespace glidepath {

namespace {

// The file's forecast reference time (UTC s): a variable of CF standard_name
// forecast_reference_time, else nullopt.
std::optional<double> forecast_reference_time(const NetcdfFile& file) {
    for (const std::string& name : file.variable_names()) {
        if (to_lower(attribute_or_empty(file, name, "standard_name")) != "forecast_reference_time") continue;
        const auto units = file.text_attribute(name, "units");
        const std::vector<double> values = file.read_all(name);
        if (!units || values.empty() || !std::isfinite(values[0])) continue;
        const CfTimeAxis axis(*units, file.text_attribute(name, "calendar").value_or(""), file.path() + ": " + name);
        return axis.to_utc_seconds(values[0]);
    }
    return std::nullopt;
}

std::string iso(double utc_s) { return format_iso8601_utc(static_cast<std::int64_t>(std::llround(utc_s))); }

}  // namespace

void aggregate_in_time(ForecastSource& source, const ForecastOpenOptions& options) {
    std::vector<ForecastSource> pieces(source.files.size());
    std::vector<double> references(source.files.size());
    for (std::size_t f = 0; f < source.files.size(); ++f) {
        establish_pair(pieces[f], {source.files[f].get()}, options);
        const ForecastSource& piece = pieces[f];
        const ForecastSource& first = pieces[0];
        const auto differ = [&](const std::string& what) {
            throw InputError(piece.u.where() + ": " + what + " differs from that of " + first.u.where() +
                             "; the files of one forecast must share their grid, levels and variables");
        };
        if (piece.u.grid.nx != first.u.grid.nx || piece.u.grid.ny != first.u.grid.ny ||
            piece.u.grid.lon_deg != first.u.grid.lon_deg || piece.u.grid.lat_deg != first.u.grid.lat_deg) {
            differ("the horizontal grid (" + std::to_string(piece.u.grid.nx) + " x " + std::to_string(piece.u.grid.ny) +
                   " points, or their longitudes and latitudes)");
        }
        if (piece.depths_m != first.depths_m) differ("the depth levels");
        if (piece.grid_relative != first.grid_relative || piece.u.name != first.u.name || piece.v.name != first.v.name) {
            differ("the velocity variables (" + piece.u.name + ", " + piece.v.name + ")");
        }
        references[f] = forecast_reference_time(*source.files[f]).value_or(piece.times_utc_s.front());
    }
    struct Step {
        double t;
        std::size_t file, index;
    };
    std::vector<Step> steps;
    for (std::size_t f = 0; f < pieces.size(); ++f) {
        for (std::size_t k = 0; k < pieces[f].times_utc_s.size(); ++k) steps.push_back({pieces[f].times_utc_s[k], f, k});
    }
    // In time order; at one time the winner first (later reference, then later file).
    std::stable_sort(steps.begin(), steps.end(), [&](const Step& a, const Step& b) {
        if (std::fabs(a.t - b.t) >= 1.0) return a.t < b.t;
        if (references[a.file] != references[b.file]) return references[a.file] > references[b.file];
        return a.file > b.file;
    });
    std::vector<Step> kept;
    std::vector<std::size_t> replaced(pieces.size(), 0);
    for (const Step& step : steps) {
        if (!kept.empty() && std::fabs(step.t - kept.back().t) < 1.0) {
            ++replaced[step.file];
            continue;
        }
        kept.push_back(step);
    }
    ForecastSource& first = pieces[0];
    source.u = first.u;
    source.v = first.v;
    source.angle = first.angle;
    source.grid_relative = first.grid_relative;
    source.depths_m = first.depths_m;
    source.notes = first.notes;
    source.times_utc_s.clear();
    for (std::size_t f = 0; f < pieces.size(); ++f) {
        source.u.time_parts.push_back(pieces[f].u);
        source.v.time_parts.push_back(pieces[f].v);
    }
    for (const Step& step : kept) {
        source.times_utc_s.push_back(step.t);
        source.u.time_steps.emplace_back(step.file, step.index);
        source.v.time_steps.emplace_back(step.file, step.index);
    }
    source.notes.push_back("aggregated " + std::to_string(pieces.size()) + " files along time: " +
                           std::to_string(kept.size()) + " steps from " + iso(kept.front().t) + " to " + iso(kept.back().t));
    for (std::size_t f = 0; f < pieces.size(); ++f) {
        if (replaced[f] > 0) {
            source.notes.push_back(source.files[f]->path() + ": " + std::to_string(replaced[f]) +
                                   " overlapping steps replaced by a file with a later forecast reference time");
        }
    }
    // Gaps: an interval over 1.5 times the typical one.
    if (kept.size() >= 3) {
        std::vector<double> intervals;
        for (std::size_t k = 1; k < kept.size(); ++k) intervals.push_back(kept[k].t - kept[k - 1].t);
        std::vector<double> sorted = intervals;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
        const double typical = sorted[sorted.size() / 2];
        for (std::size_t k = 1; k < kept.size(); ++k) {
            if (intervals[k - 1] > 1.5 * typical) {
                source.notes.push_back("warning: a gap of " + std::to_string(std::llround(intervals[k - 1] / 3600.0)) +
                                       " h between " + iso(kept[k - 1].t) + " (" + source.files[kept[k - 1].file]->path() +
                                       ") and " + iso(kept[k].t) + " (" + source.files[kept[k].file]->path() +
                                       "), against a step of " + std::to_string(std::llround(typical / 60.0)) +
                                       " min: currents there are interpolated across it");
            }
        }
    }
}

}  // namespace glidepath
