#include "common/axis_interpolation.hpp"

#include <algorithm>
#include <cmath>

#include "common/input_error.hpp"

namespace glidepath {



AxisWindow axis_window(const double* nodes, std::size_t n, double position, AxisMethod method) {
    if (n <= 1 || position <= nodes[0]) return AxisWindow{0, 1};
    if (position >= nodes[n - 1]) return AxisWindow{n - 1, 1};
    const std::size_t upper = static_cast<std::size_t>(std::upper_bound(nodes, nodes + n, position) - nodes);
    const std::size_t lower = upper - 1;  // nodes[lower] <= position < nodes[upper]
    const long before = method == AxisMethod::cubic ? 1 : method == AxisMethod::akima ? 2 : 0;
    const long after = method == AxisMethod::cubic ? 2 : method == AxisMethod::akima ? 3 : 1;
    const long first = std::max<long>(0, static_cast<long>(lower) - before);
    const long last = std::min<long>(static_cast<long>(n) - 1, static_cast<long>(lower) + after);
    return AxisWindow{static_cast<std::size_t>(first), static_cast<std::size_t>(last - first + 1)};
}

namespace {

double linear(const double* x, const double* y, std::size_t i, double p) {
    const double t = (p - x[i]) / (x[i + 1] - x[i]);
    return y[i] + t * (y[i + 1] - y[i]);
}

// Akima's slope at node k from the five secant slopes m[k-2..k+1] (m[j] is
// the secant from node j to j+1, indices relative to the window, with the
// ends extended as in Akima 1970).
double akima_slope(const double* m, std::size_t k) {
    const double m1 = m[k], m2 = m[k + 1], m3 = m[k + 2], m4 = m[k + 3];
    const double w1 = std::fabs(m4 - m3), w2 = std::fabs(m2 - m1);
    if (w1 + w2 == 0.0) return 0.5 * (m2 + m3);
    return (w1 * m2 + w2 * m3) / (w1 + w2);
}

}  // namespace

double interpolate_on_axis(const double* nodes, const AxisWindow& window, const double* values, double position,
                           AxisMethod method) {
    const std::size_t n = window.count;
    const double* x = nodes + window.first;
    if (n == 1) return values[0];
    if (position <= x[0]) return values[0];
    if (position >= x[n - 1]) return values[n - 1];
    std::size_t i = 0;  // x[i] <= position < x[i+1]
    while (i + 2 < n && x[i + 1] <= position) ++i;
    if (method == AxisMethod::nearest) return position - x[i] < x[i + 1] - position ? values[i] : values[i + 1];
    if (method == AxisMethod::linear || n == 2) return linear(x, values, i, position);
    if (method == AxisMethod::cubic) {
        // Lagrange through four nodes around the interval (three at an end).
        std::size_t first = i > 0 ? i - 1 : 0;
        if (first + 4 > n) first = n >= 4 ? n - 4 : 0;
        const std::size_t count = std::min<std::size_t>(4, n - first);
        double sum = 0.0;
        for (std::size_t a = first; a < first + count; ++a) {
            double basis = 1.0;
            for (std::size_t b = first; b < first + count; ++b) {
                if (b != a) basis *= (position - x[b]) / (x[a] - x[b]);
            }
            sum += basis * values[a];
        }
        return sum;
    }
    // Akima: secant slopes with two extended at each end, then Hermite cubic.
    double m[16];
    const std::size_t secants = n - 1;
    for (std::size_t j = 0; j < secants; ++j) m[j + 2] = (values[j + 1] - values[j]) / (x[j + 1] - x[j]);
    m[1] = 2 * m[2] - (secants > 1 ? m[3] : m[2]);
    m[0] = 2 * m[1] - m[2];
    m[secants + 2] = 2 * m[secants + 1] - (secants > 1 ? m[secants] : m[secants + 1]);
    m[secants + 3] = 2 * m[secants + 2] - m[secants + 1];
    const double s0 = akima_slope(m, i), s1 = akima_slope(m, i + 1);
    const double h = x[i + 1] - x[i], t = (position - x[i]) / h;
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * values[i] + (t3 - 2 * t2 + t) * h * s0 + (-2 * t3 + 3 * t2) * values[i + 1] +
           (t3 - t2) * h * s1;
}

}  // namespace glidepath
