#include "ingest/tile_fidelity.hpp"

#include <cmath>

#include "glidepath/tile_format.hpp"
#include "ocean/tile_current_model.hpp"

namespace glidepath {

TileFidelity measure_fidelity(const TileContent& full, const tile::Tile& approximation, std::size_t cell_stride,
                              std::size_t time_stride) {
    const TileCurrentModel model(approximation, InterpolationMethods{});  // bilinear, linear, linear
    TileFidelity fidelity;
    double sum_squared = 0.0;
    const std::size_t nz = full.nz();
    for (std::size_t t = 0; t < full.nt(); t += time_stride) {
        const double time = static_cast<double>(full.times_utc_s[t]);
        for (std::size_t y = 0; y < full.ny; y += cell_stride) {
            for (std::size_t x = 0; x < full.nx; x += cell_stride) {
                const std::size_t levels = full.valid_levels[y * full.nx + x];
                const double x_m = full.origin_x_m + static_cast<double>(x) * full.spacing_m;
                const double y_m = full.origin_y_m + static_cast<double>(y) * full.spacing_m;
                for (std::size_t z = 0; z < levels; ++z) {
                    const CurrentSample s = model.sample(x_m, y_m, full.depths_m[z], time);
                    if (s.status != SampleStatus::ok && s.status != SampleStatus::held_first_step &&
                        s.status != SampleStatus::held_last_step) {
                        ++fidelity.uncovered;
                        continue;
                    }
                    const double u = full.samples[tile::sample_index(t, z, y, x, 0, full.nx, full.ny, nz)] * full.velocity_step_m_s;
                    const double v = full.samples[tile::sample_index(t, z, y, x, 1, full.nx, full.ny, nz)] * full.velocity_step_m_s;
                    const double error = std::hypot(s.u_m_s - u, s.v_m_s - v);
                    fidelity.max_error_m_s = std::fmax(fidelity.max_error_m_s, error);
                    sum_squared += error * error;
                    ++fidelity.compared;
                }
            }
        }
    }
    if (fidelity.compared > 0) fidelity.rms_error_m_s = std::sqrt(sum_squared / static_cast<double>(fidelity.compared));
    return fidelity;
}

}  // namespace glidepath
