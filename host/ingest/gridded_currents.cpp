#include "ingest/gridded_currents.hpp"

#include <cmath>

#include "glidepath/tile_format.hpp"
#include "ingest/tile_builder.hpp"

namespace glidepath {

GriddedCurrents gridded_currents_from_tile(const tile::Tile& tile) {
    const tile::TileHeader& h = tile.header;
    GriddedCurrents g;
    g.nx = h.nx;
    g.ny = h.ny;
    g.origin_x_m = h.origin_x_m;
    g.origin_y_m = h.origin_y_m;
    g.spacing_m = h.spacing_m;
    g.depths_m.assign(tile.depths_m, tile.depths_m + h.nz);
    for (std::size_t t = 0; t < h.nt; ++t) g.times_utc_s.push_back(static_cast<double>(tile.times_utc_s[t]));
    g.valid_levels.assign(tile.valid_levels, tile.valid_levels + h.cell_count());
    g.values_m_s.resize(h.sample_count());
    for (std::size_t k = 0; k < g.values_m_s.size(); ++k) {
        g.values_m_s[k] = tile.samples[k] == tile::kNoDataSample ? std::nanf("")
                                                             : static_cast<float>(tile.samples[k] * h.velocity_step_m_s);
    }
    return g;
}

GriddedCurrents gridded_currents_from_forecast(const ForecastSource& source, TileRequest request) {
    request.keep_plane_values = true;
    TileBuildReport report;
    const TileContent content = build_tile(source, request, report);
    GriddedCurrents g;
    g.nx = content.nx;
    g.ny = content.ny;
    g.origin_x_m = content.origin_x_m;
    g.origin_y_m = content.origin_y_m;
    g.spacing_m = content.spacing_m;
    g.depths_m.assign(content.depths_m.begin(), content.depths_m.end());
    for (std::int64_t t : content.times_utc_s) g.times_utc_s.push_back(static_cast<double>(t));
    g.valid_levels = content.valid_levels;
    g.values_m_s = std::move(report.plane_values_m_s);
    return g;
}

}  // namespace glidepath
