#include "base/current_field.hpp"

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

}  // namespace glidepath
