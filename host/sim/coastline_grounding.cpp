#include "sim/coastline_grounding.hpp"

#include <algorithm>
#include <cmath>

namespace glidepath {

CoastlineGroundedField::CoastlineGroundedField(const CurrentField& truth, const Coastline& coast) : truth_(truth) {
    if (coast.line_count == 0) return;
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (std::uint32_t k = 0; k < coast.line_starts[coast.line_count]; ++k) {
        lo_x = std::min(lo_x, coast.points[k].x_m);
        lo_y = std::min(lo_y, coast.points[k].y_m);
        hi_x = std::max(hi_x, coast.points[k].x_m);
        hi_y = std::max(hi_y, coast.points[k].y_m);
    }
    x0_m_ = lo_x - kGroundingCellM;
    y0_m_ = lo_y - kGroundingCellM;
    const CellGrid grid{x0_m_, y0_m_, kGroundingCellM, static_cast<std::uint32_t>((hi_x - x0_m_) / kGroundingCellM) + 2,
                        static_cast<std::uint32_t>((hi_y - y0_m_) / kGroundingCellM) + 2};
    Coastline near = coast;
    near.blocked_within_m = kGroundingReachM;
    for_each_cell_near_coastline(near, grid, [this](std::uint32_t i, std::uint32_t j) { cells_.insert(key(i, j)); });
}

bool CoastlineGroundedField::aground(double x_m, double y_m) const {
    if (cells_.empty()) return false;
    const auto i = static_cast<std::int64_t>(std::floor((x_m - x0_m_) / kGroundingCellM));
    const auto j = static_cast<std::int64_t>(std::floor((y_m - y0_m_) / kGroundingCellM));
    return cells_.count(key(i, j)) > 0;
}

CurrentSample CoastlineGroundedField::sample(double x_m, double y_m, double depth_m, double t_utc_s) const {
    if (aground(x_m, y_m)) {
        CurrentSample land;
        land.status = SampleStatus::land;
        return land;
    }
    return truth_.sample(x_m, y_m, depth_m, t_utc_s);
}

double CoastlineGroundedField::seabed_depth_m(double x_m, double y_m) const {
    return aground(x_m, y_m) ? -1.0 : truth_.seabed_depth_m(x_m, y_m);
}

}  // namespace glidepath
