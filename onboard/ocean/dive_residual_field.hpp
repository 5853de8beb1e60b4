// The correction field of the dives: what each accepted dive's DAC says the
// fitted forecast still misses (its residual), spread in space and time by
// objective analysis (optimal interpolation, Bretherton et al. 1976):
//   c(x, t) = k(x, t)^T (K + n^2 I)^-1 r,
//   k(x, t)_i = s^2 exp(-|x - x_i| / L - |t - t_i| / T),
// over the dives' residuals r_i at their middles x_i and times t_i, with the
// signal's spread s, the DAC's noise n, the correlation length L and time
// scale T. Ahead of the present the exponential's time factor is one
// number, exp(-(t - now) / T), so the field is kept as its present values
// on a grid over the dives (bilinear between nodes, none beyond 4 L of the
// farthest dive), faded ahead of now and held at its present behind it.
// Its posterior spread, s^2 - k^T (K + n^2 I)^-1 k, is kept at the nodes too.
// Fixed-size (kGridNodes^2 nodes, 2 x 18 KB of floats plus the spread),
// no heap; Eigen's fixed-capacity matrices for the solve (on the stack,
// kMaxHistoryDives squared: 32 KB).
#pragma once

#include <cstddef>

#include "base/transverse_mercator.hpp"
#include "ocean/dive_history.hpp"

namespace glidepath {

// One dive's residual (plane x/y, m/s) at its track's middle and mid time.
struct DiveResidual {
    PlanePoint at;
    double utc_s = 0.0;
    double x_m_s = 0.0, y_m_s = 0.0;
};

// The analysis' scales (the mission plan's dac_field_* keys).
struct ResidualFieldScales {
    double length_m = 10000.0;    // L
    double time_s = 6 * 3600.0;   // T
    double signal_m_s = 0.1;      // s: how large a missed current is expected to be
    double noise_m_s = 0.04;      // n: one DAC's error (dac_noise_m_s)
};

// NOLINTNEXTLINE(cppcoreguidelines-pro-type-member-init): the grids are set by build() before any read
class DiveResidualField {
public:
    static constexpr int kGridNodes = 48;  // per side

    // The analysis of residuals[0, count) (count <= kMaxHistoryDives) as of
    // now_utc_s; empty with no residual or scales not positive.
    void build(const DiveResidual* residuals, std::size_t count, const ResidualFieldScales& scales, double now_utc_s);
    bool empty() const { return empty_; }
    // Adds the correction at (x, y, t) to (u, v).
    void add_to(double x_m, double y_m, double t_utc_s, double& u_m_s, double& v_m_s) const;
    // The posterior spread of one component at (x, y) now (s where no dive tells).
    double spread_m_s(double x_m, double y_m) const;
    // No correction anywhere, at any time, is faster than this.
    double bound_m_s() const { return bound_m_s_; }

private:
    // The grid cell and weights of (x, y), or false beyond the grid.
    bool locate(double x_m, double y_m, int& ix, int& iy, double& fx, double& fy) const;

    bool empty_ = true;
    double x0_m_ = 0.0, y0_m_ = 0.0, spacing_m_ = 1.0;
    double now_utc_s_ = 0.0, time_s_ = 1.0, signal_m_s_ = 0.0;
    double bound_m_s_ = 0.0;
    // (Left unset until build() fills them: a field never built, as when
    // the plan leaves it off, costs no stores and touches no pages.)
    float u_m_s_[kGridNodes][kGridNodes];
    float v_m_s_[kGridNodes][kGridNodes];
    float spread_m_s_[kGridNodes][kGridNodes];
};

}  // namespace glidepath
