#include "ingest/tile_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_format.hpp"
#include "ingest/cf_time.hpp"
#include "base/transverse_mercator.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

void append(std::string& text, const char* format, ...) {
    char buffer[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buffer, sizeof buffer, format, args);
    va_end(args);
    text += buffer;
}

}  // namespace

std::string summarise_tile(const LoadedTile& loaded, const std::string& name) {
    const tile::Tile& t = loaded.tile;
    const tile::TileHeader& h = t.header;
    std::string text;
    append(text, "file:         %s (%zu bytes)\n", name.c_str(), loaded.bytes.size());
    append(text, "format:       glidepath tile v%u, all CRCs verified; file CRC-32 %08x, tile id %08x (header CRC, as the replan log names it)\n",
           h.format_version, crc32(loaded.bytes.data(), loaded.bytes.size()), le::load_u32(loaded.bytes.data() + tile::offset::header_crc));
    append(text, "source:       %s\n", h.source_label);
    append(text, "created:      %s\n", format_iso8601_utc(h.created_utc_s).c_str());
    append(text, "projection:   transverse Mercator lat0=%.6f lon0=%.6f k0=%.6f, ellipsoid a=%.3f m 1/f=%.9f\n",
           h.projection_lat0_deg, h.projection_lon0_deg, h.projection_k0, h.ellipsoid_a_m, h.ellipsoid_inv_f);
    append(text, "grid:         %u x %u cells of %.1f m (%.1f x %.1f km), origin (%.1f, %.1f) m, %u blocks of %u cells\n",
           h.nx, h.ny, h.spacing_m, h.nx * h.spacing_m / 1000.0, h.ny * h.spacing_m / 1000.0, h.origin_x_m, h.origin_y_m,
           h.block_count(), h.block_cells);

    const TransverseMercator projection = tile_frame(h);
    // The bounds come from the whole boundary: in the transverse Mercator
    // plane a box's top edge reaches its highest latitude at the central
    // meridian, not at a corner. Longitudes unwrapped about lon0, then
    // printed in [-180, 180).
    double lat_min = 90, lat_max = -90, lon_min = 1e9, lon_max = -1e9;
    const double half = 0.5 * h.spacing_m;
    const double x0 = h.origin_x_m - half, y0 = h.origin_y_m - half, width = h.nx * h.spacing_m, height = h.ny * h.spacing_m;
    constexpr int kEdgeSteps = 256;
    for (int edge = 0; edge < 4; ++edge) {
        for (int k = 0; k <= kEdgeSteps; ++k) {
            const double f = static_cast<double>(k) / kEdgeSteps;
            const double x = edge < 2 ? x0 + f * width : x0 + (edge == 2 ? 0.0 : width);
            const double y = edge < 2 ? y0 + (edge == 0 ? 0.0 : height) : y0 + f * height;
            const GeoPoint p = projection.inverse(PlanePoint{x, y});
            const double lon = h.projection_lon0_deg + std::remainder(p.lon_deg - h.projection_lon0_deg, 360.0);
            lat_min = std::min(lat_min, p.lat_deg), lat_max = std::max(lat_max, p.lat_deg);
            lon_min = std::min(lon_min, lon), lon_max = std::max(lon_max, lon);
        }
    }
    const auto normalised = [](double lon) {
        const double r = std::remainder(lon, 360.0);  // [-180, 180]
        return r >= 180.0 ? r - 360.0 : r;
    };
    const bool across_180 = normalised(lon_min) > normalised(lon_max);
    lon_min = normalised(lon_min), lon_max = normalised(lon_max);
    append(text, "coverage:     lat %.4f to %.4f, lon %.4f to %.4f (outer cell edges%s)\n", lat_min, lat_max, lon_min, lon_max,
           across_180 ? "; across 180" : "");

    append(text, "depths (%u):  ", h.nz);
    for (std::size_t z = 0; z < h.nz; ++z) append(text, "%s%.2f", z ? ", " : "", t.depths_m[z]);
    append(text, " m\n");
    append(text, "times (%u):   %s to %s", h.nt, format_iso8601_utc(t.times_utc_s[0]).c_str(),
           format_iso8601_utc(t.times_utc_s[h.nt - 1]).c_str());
    if (h.nt > 1) append(text, ", mean step %.0f s", static_cast<double>(t.times_utc_s[h.nt - 1] - t.times_utc_s[0]) / (h.nt - 1));
    append(text, "\n");

    std::size_t water = 0, full_depth = 0;
    for (std::size_t c = 0; c < h.cell_count(); ++c) {
        water += t.valid_levels[c] > 0;
        full_depth += t.valid_levels[c] == h.nz;
    }
    append(text, "water:        %zu of %zu cells (%.1f%%), %zu with every level; land/seabed from fill values\n", water,
           h.cell_count(), 100.0 * water / h.cell_count(), full_depth);

    double max_speed = 0.0, sum_speed = 0.0;
    std::size_t speeds = 0;
    for (std::size_t s = 0; s + 1 < h.sample_count(); s += 2) {
        if (t.samples[s] == tile::kNoDataSample) continue;
        const double speed = std::hypot(t.samples[s], t.samples[s + 1]) * h.velocity_step_m_s;
        max_speed = std::max(max_speed, speed);
        sum_speed += speed;
        ++speeds;
    }
    append(text, "currents:     max %.3f m/s, mean %.3f m/s over %zu samples (grid x/y components)\n", max_speed,
           speeds ? sum_speed / speeds : 0.0, speeds);
    if (h.budgeted()) {
        const std::uint8_t* basis = loaded.bytes.data() + h.basis_offset;
        const double spacing_h = static_cast<double>(le::load_i64(basis + 8) - le::load_i64(basis)) / 3600.0;
        append(text,
               "budgeted:     %u x %u cells of %u source cells each, %u depth mode%s, %u knots %.0f h apart%s, coefficient "
               "step %.5f m/s, %u chunks (blocks x knots)\n",
               h.nx, h.ny, h.spatial_factor, h.mode_count, h.mode_count == 1 ? "" : "s", h.knot_count, spacing_h,
               h.frequency_count == 0 ? "" : h.frequency_count == 1 ? " x semidiurnal harmonic" : " x semidiurnal and diurnal harmonics",
               h.coefficient_step_m_s,
               static_cast<unsigned>(h.chunk_count()));
        append(text, "error:        against the full tile it was made from: max %.2f cm/s, rms %.2f cm/s (decoded step %.6f m/s)\n",
               h.max_quantisation_error_m_s * 100.0, h.rms_quantisation_error_m_s * 100.0, h.velocity_step_m_s);
    } else {
        append(text, "quantisation: step %.6f m/s; error against the resampled source max %.3f mm/s, rms %.3f mm/s\n",
               h.velocity_step_m_s, h.max_quantisation_error_m_s * 1000.0, h.rms_quantisation_error_m_s * 1000.0);
    }
    append(text, "compactness:  %.3f bytes per stored velocity component (%zu components)\n",
           speeds ? static_cast<double>(loaded.bytes.size()) / (2.0 * speeds) : 0.0, 2 * speeds);
    return text;
}

}  // namespace glidepath
