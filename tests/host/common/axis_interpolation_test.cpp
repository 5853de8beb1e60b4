#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "common/axis_interpolation.hpp"

using namespace glidepath;

namespace {
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double p, AxisMethod m) {
    const AxisWindow w = axis_window(x.data(), x.size(), p, m);
    return interpolate_on_axis(x.data(), w, y.data() + w.first, p, m);
}
}  // namespace

TEST_CASE("every method reproduces the nodes and linear data") {
    const std::vector<double> x = {0, 10, 20, 50, 100, 150, 200};
    std::vector<double> y;
    for (double v : x) y.push_back(0.3 - 0.003 * v);
    for (AxisMethod m : {AxisMethod::linear, AxisMethod::cubic, AxisMethod::akima}) {
        for (double p = 0; p <= 200; p += 7.3) CHECK(interpolate(x, y, p, m) == doctest::Approx(0.3 - 0.003 * p).epsilon(1e-12));
    }
    for (std::size_t k = 0; k < x.size(); ++k) CHECK(interpolate(x, y, x[k], AxisMethod::nearest) == y[k]);
}

TEST_CASE("cubic is exact on cubic polynomials on non-uniform nodes") {
    const std::vector<double> x = {0, 1, 3, 4, 7, 8, 12};
    std::vector<double> y;
    const auto f = [](double v) { return 2 - v + 0.5 * v * v - 0.03 * v * v * v; };
    for (double v : x) y.push_back(f(v));
    for (double p = 1.0; p <= 8.0; p += 0.37) CHECK(interpolate(x, y, p, AxisMethod::cubic) == doctest::Approx(f(p)).epsilon(1e-9));
}

TEST_CASE("Akima does not overshoot an abrupt change; cubic does") {
    const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6};
    const std::vector<double> y = {0, 0, 0, 1, 1, 1, 1};
    double akima_min = 1e9, akima_max = -1e9, cubic_min = 1e9;
    for (double p = 0; p <= 6; p += 0.05) {
        const double a = interpolate(x, y, p, AxisMethod::akima), c = interpolate(x, y, p, AxisMethod::cubic);
        akima_min = std::fmin(akima_min, a);
        akima_max = std::fmax(akima_max, a);
        cubic_min = std::fmin(cubic_min, c);
    }
    CHECK(akima_min >= -1e-12);
    CHECK(akima_max <= 1 + 1e-12);
    CHECK(cubic_min < -0.01);  // the wiggle the paper warns of
}

TEST_CASE("positions beyond the nodes hold the end values; one node is constant") {
    const std::vector<double> x = {0, 10, 20};
    const std::vector<double> y = {1, 2, 4};
    CHECK(interpolate(x, y, -5, AxisMethod::akima) == 1);
    CHECK(interpolate(x, y, 25, AxisMethod::cubic) == 4);
    CHECK(interpolate({5}, {3}, 100, AxisMethod::akima) == 3);
}
