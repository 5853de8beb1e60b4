// Everything a tile file holds, decoded: what the host builds from a forecast
// and hands to the encoder. Samples follow tile::sample_index().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glidepath {

struct TileContent {
    std::uint32_t nx = 0, ny = 0;
    std::uint16_t block_cells = 16;
    double origin_x_m = 0.0, origin_y_m = 0.0, spacing_m = 0.0;
    double projection_lat0_deg = 0.0, projection_lon0_deg = 0.0;
    double ellipsoid_a_m = 6378137.0, ellipsoid_inv_f = 298.257223563, projection_k0 = 1.0;
    double velocity_step_m_s = 1.0 / 512.0;
    double max_quantisation_error_m_s = 0.0, rms_quantisation_error_m_s = 0.0;
    std::int64_t created_utc_s = 0;
    std::string source_label;
    std::vector<std::int64_t> times_utc_s;  // nt, ascending
    std::vector<float> depths_m;            // nz, ascending
    std::vector<std::uint8_t> valid_levels; // nx*ny
    std::vector<std::int16_t> samples;      // nt*nz*ny*nx*2, kNoDataSample where invalid

    std::size_t nz() const { return depths_m.size(); }
    std::size_t nt() const { return times_utc_s.size(); }
};

}  // namespace glidepath
