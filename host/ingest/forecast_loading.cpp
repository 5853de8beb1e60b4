#include "ingest/forecast_loading.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ingest/forecast_source.hpp"
#include "glidepath/tile_format.hpp"
#include "common/utc_time.hpp"
#include "common/input_error.hpp"
#include "ingest/remote_file.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "glidepath/units.hpp"

namespace glidepath {

bool is_tile_file(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return false;
    std::uint8_t magic[8] = {};
    const std::size_t read = std::fread(magic, 1, sizeof magic, file);
    std::fclose(file);
    return read == sizeof magic && std::equal(magic, magic + 8, tile::kMagic);
}

LoadedTile load_forecast(const std::vector<std::string>& named_inputs, const std::string& u_name, const std::string& v_name,
                         const ForecastArea& area) {
    const std::vector<std::string> inputs = local_inputs(named_inputs);  // URLs fetched into the cache
    if (inputs.size() == 1 && is_tile_file(inputs[0])) {
        if (area.realization) throw InputError(inputs[0] + ": a tile file holds one member; --realization is for ensemble netCDF files");
        return load_tile_file(inputs[0]);
    }
    ForecastOpenOptions open;
    open.u_name = u_name;
    open.v_name = v_name;
    open.realization = area.realization;
    const ForecastSource source = open_forecast(inputs, open);
    TileRequest request;
    if (area.region) {
        request.region = area.region;
    } else if (area.start && area.goal) {
        const double lat_margin = area.margin_km / 111.0;
        const double mid_lat = 0.5 * (area.start->lat_deg + area.goal->lat_deg);
        const double lon_margin = area.margin_km / (111.0 * std::max(0.1, std::cos(mid_lat * kDegToRad)));
        // The shorter way round: across 180 (or a file's 0/360 seam) when that is nearer.
        const double goal_lon = unwrap_longitude(area.goal->lon_deg, area.start->lon_deg);
        double west = std::min(area.start->lon_deg, goal_lon) - lon_margin;
        double east = std::max(area.start->lon_deg, goal_lon) + lon_margin;
        GeoBox box{std::min(area.start->lat_deg, area.goal->lat_deg) - lat_margin, west,
                   std::max(area.start->lat_deg, area.goal->lat_deg) + lat_margin, east};
        // Clip to the forecast's coverage (a basin-wide file needs no more).
        const GeoBox coverage = grid_coverage(source.u.grid);
        box.south_deg = std::max(box.south_deg, coverage.south_deg);
        box.north_deg = std::min(box.north_deg, coverage.north_deg);
        const double centre = box.centre_lon_deg();
        const double cw = unwrap_longitude(coverage.west_deg, centre), ce = cw + (coverage.east_deg - coverage.west_deg);
        if (ce - cw < 359.0) {
            box.west_deg = std::max(unwrap_longitude(box.west_deg, centre), cw);
            box.east_deg = std::min(unwrap_longitude(box.east_deg, centre), ce);
        }
        if (!(box.north_deg > box.south_deg) || !(box.east_deg > box.west_deg)) {
            throw InputError("the mission area does not overlap the forecast");
        }
        request.region = box;
    }
    request.spacing_m = area.tile_spacing_m;
    request.depth_max_m = area.depth_max_m;
    std::string label = inputs.front();
    if (label.find_last_of('/') != std::string::npos) label = label.substr(label.find_last_of('/') + 1);
    request.source_label = label;
    request.created_utc_s = file_creation_utc_s();
    TileBuildReport report;
    return load_tile_bytes(encode_tile(build_tile(source, request, report)), inputs.front() + " (converted)");
}

}  // namespace glidepath
