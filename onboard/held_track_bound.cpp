#include "held_track_bound.hpp"

#include <cmath>

#include "glidepath/units.hpp"

namespace glidepath {

BoundDirection bound_direction(double ex, double ey) {
    const double sector = 2.0 * kPi / kBoundDirections;
    double angle = std::atan2(ey, ex);
    if (angle < 0) angle += 2.0 * kPi;
    BoundDirection d;
    d.k = static_cast<int>(angle / sector);
    if (d.k >= kBoundDirections) d.k = kBoundDirections - 1;
    const double offset = angle - d.k * sector;
    d.a = std::sin(sector - offset) / std::sin(sector);
    d.b = std::sin(offset) / std::sin(sector);
    return d;
}

double held_track_speed_bound(const CurrentBounds& bounds, const BoundDirection& d, double speed_m_s) {
    if (!bounds.water) return 0.0;
    // The cross-track direction is e rotated by a quarter turn: the same
    // weights over e_(k+4), e_(k+5); its least value is minus the most
    // along e rotated by three quarters.
    constexpr int kQuarter = kBoundDirections / 4;
    BoundDirection left = d, right = d;
    left.k = (d.k + kQuarter) % kBoundDirections;
    right.k = (d.k + 3 * kQuarter) % kBoundDirections;
    const double cross_most = along_bound_m_s(bounds, left), cross_least = -along_bound_m_s(bounds, right);
    const double least_cross = cross_least > 0.0 ? cross_least : cross_most < 0.0 ? -cross_most : 0.0;
    if (least_cross > speed_m_s) return 0.0;
    const double speed = std::sqrt(speed_m_s * speed_m_s - least_cross * least_cross) + along_bound_m_s(bounds, d);
    return speed > 0.0 ? speed : 0.0;
}

}  // namespace glidepath
