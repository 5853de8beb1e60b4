// One-dimensional interpolation on non-uniform nodes, for depth and time on
// the host: nearest, linear, cubic (Lagrange through the four nearest nodes)
// and Akima (1970: local, no overshoot at abrupt changes). Cubic and Akima
// fall back to fewer points near the ends (Akima extends slopes as Akima did).
#pragma once

#include <cstddef>
#include <string>

#include "common/interpolation_methods.hpp"

namespace glidepath {


// The nodes an interpolation at `position` needs: [first, first + count).
// `nodes` ascending, n >= 1; position clamped to [nodes[0], nodes[n-1]].
struct AxisWindow {
    std::size_t first = 0, count = 1;
};
AxisWindow axis_window(const double* nodes, std::size_t n, double position, AxisMethod method);

// Interpolates values[k] given at nodes[first + k] (k < window.count) at
// `position` within the window's span.
double interpolate_on_axis(const double* nodes, const AxisWindow& window, const double* values, double position,
                           AxisMethod method);

}  // namespace glidepath
