// The correction field of the dives against closed forms (one dive) and
// known currents the forecast lacks: an along-track jet and an eddy the
// glider crossed, sampled dive by dive as residuals with noise.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "ocean/dive_residual_field.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kNow = 1704067200.0 + 5 * 86400.0;
constexpr double kDiveS = 5 * 3600.0;

}  // namespace

TEST_CASE("one dive: the correction is its residual times the signal's share, fading with distance and time") {
    ResidualFieldScales scales;  // L 20 km, T 2 days, s 0.1, n 0.04
    scales.length_m = 20000.0;
    scales.time_s = 2 * 86400.0;
    DiveResidual one;
    one.at = PlanePoint{1000.0, -2000.0};
    one.utc_s = kNow;
    one.x_m_s = 0.2;
    one.y_m_s = -0.1;
    DiveResidualField field;
    field.build(&one, 1, scales, kNow);
    REQUIRE(!field.empty());
    const double gain = 0.01 / (0.01 + 0.0016);
    // The grid (47 cells over 8 L) has the dive at a cell's middle: at the
    // nodes around it the field is the closed form (to float), between
    // nodes bilinear (within 4% here, the kernel's cusp at the dive).
    const double spacing = 8 * 20000.0 / 47.0;
    const double node_x = 1000.0 + 0.5 * spacing, node_y = -2000.0 + 0.5 * spacing;
    for (int k = 0; k < 6; ++k) {
        const double x = node_x + k * spacing, y = node_y + (k % 2) * spacing;
        double u = 0.0, v = 0.0;
        field.add_to(x, y, kNow, u, v);
        const double expected = gain * std::exp(-std::hypot(x - 1000.0, y + 2000.0) / 20000.0);
        CAPTURE(k);
        CHECK(u == doctest::Approx(0.2 * expected).epsilon(1e-6));
        CHECK(v == doctest::Approx(-0.1 * expected).epsilon(1e-6));
        double um = 0.0, vm = 0.0;
        field.add_to(x + 0.37 * spacing, y - 0.21 * spacing, kNow, um, vm);
        const double at_m = gain * std::exp(-std::hypot(x + 0.37 * spacing - 1000.0, y - 0.21 * spacing + 2000.0) / 20000.0);
        CHECK(um == doctest::Approx(0.2 * at_m).epsilon(0.04));
        CHECK(std::hypot(um, vm) <= field.bound_m_s());
    }
    // A day ahead it has faded by exp(-1/2); behind now it is held.
    double u_later = 0.0, v_later = 0.0, u_before = 0.0, v_before = 0.0, u_now = 0.0, v_now = 0.0;
    field.add_to(1000.0, -2000.0, kNow + 86400.0, u_later, v_later);
    field.add_to(1000.0, -2000.0, kNow - 86400.0, u_before, v_before);
    field.add_to(1000.0, -2000.0, kNow, u_now, v_now);
    CHECK(u_later == doctest::Approx(u_now * std::exp(-0.5)).epsilon(1e-9));
    CHECK(u_before == u_now);
    // Beyond the grid (over 4 L away): nothing.
    double u_far = 0.0, v_far = 0.0;
    field.add_to(1000.0 + 100000.0, -2000.0, kNow, u_far, v_far);
    CHECK(u_far == 0.0);
    CHECK(v_far == 0.0);
    // The spread: s^2 - s^4 / (s^2 + n^2) at the dive; s far away.
    const double at_node = 0.01 * std::exp(-std::hypot(0.5 * spacing, 0.5 * spacing) / 20000.0);
    CHECK(field.spread_m_s(node_x, node_y) == doctest::Approx(std::sqrt(0.01 - at_node * at_node / 0.0116)).epsilon(1e-5));
    CHECK(field.spread_m_s(1000.0 + 100000.0, -2000.0) == doctest::Approx(0.1));
    // The bound is the largest node's: at the nodes nearest the dive.
    CHECK(field.bound_m_s() == doctest::Approx(gain * std::hypot(0.2, 0.1) * at_node / 0.01).epsilon(1e-5));
}

TEST_CASE("an along-track jet the forecast lacks is kept along the track, and fades away from it") {
    // A jet of 0.3 m/s eastward along y = 0 (Gaussian, 8 km wide) the glider
    // flew along for 24 dives of 5 h, 6 km each, the DACs with 0.04 m/s
    // noise; a jet that stays (T 60 days): the field holds it on the track.
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.04);
    const auto jet = [](double y) { return 0.3 * std::exp(-y * y / (8000.0 * 8000.0)); };
    std::vector<DiveResidual> dives;
    for (int i = 0; i < 24; ++i) {
        DiveResidual d;
        d.at = PlanePoint{-70000.0 + 6000.0 * i, 500.0 * std::sin(i)};
        d.utc_s = kNow - (23 - i) * kDiveS;
        d.x_m_s = jet(d.at.y_m) + noise(random);
        d.y_m_s = noise(random);
        dives.push_back(d);
    }
    ResidualFieldScales scales;
    scales.length_m = 20000.0;
    scales.time_s = 60 * 86400.0;
    DiveResidualField field;
    const AllocationScope scope;
    field.build(dives.data(), dives.size(), scales, kNow);
    CHECK(scope.allocations() == 0);
    REQUIRE(!field.empty());
    for (double x = -64000.0; x <= 62000.0; x += 3000.0) {
        double u = 0.0, v = 0.0;
        field.add_to(x, 0.0, kNow, u, v);
        CAPTURE(x);
        CHECK(std::fabs(u - 0.3) < 0.06);
        CHECK(std::fabs(v) < 0.04);
        // 3 L across the track little is left (the field cannot know the
        // jet's width: it falls with L), and it is unsure there.
        double u_off = 0.0, v_off = 0.0;
        field.add_to(x, 60000.0, kNow, u_off, v_off);
        CHECK(u_off < 0.06);
        CHECK(field.spread_m_s(x, 60000.0) > field.spread_m_s(x, 0.0) + 0.03);
    }
    // Ahead of now it fades with T: half of it after ln 2 T.
    double u_ahead = 0.0, v_ahead = 0.0, u_now = 0.0, v_now = 0.0;
    field.add_to(0.0, 0.0, kNow + std::log(2.0) * scales.time_s, u_ahead, v_ahead);
    field.add_to(0.0, 0.0, kNow, u_now, v_now);
    CHECK(u_ahead == doctest::Approx(0.5 * u_now).epsilon(1e-9));
}

TEST_CASE("the field at its grid's nodes is the analysis itself, solved in double precision here") {
    // Dives of no pattern; the oracle solves (K + n^2 I) w = r directly and
    // sums k^T w at the nodes the field keeps (to float) and between them
    // (within bilinear interpolation's error of an exponential kernel).
    std::mt19937 random(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<DiveResidual> dives;
    for (int i = 0; i < 30; ++i) {
        DiveResidual d;
        d.at = PlanePoint{30000.0 * unit(random), 30000.0 * unit(random)};
        d.utc_s = kNow - 3 * 86400.0 * (0.5 + 0.5 * unit(random));
        d.x_m_s = 0.2 * unit(random);
        d.y_m_s = 0.2 * unit(random);
        dives.push_back(d);
    }
    ResidualFieldScales scales;
    scales.length_m = 20000.0;
    scales.time_s = 2 * 86400.0;
    DiveResidualField field;
    field.build(dives.data(), dives.size(), scales, kNow);
    REQUIRE(!field.empty());
    const std::size_t n = dives.size();
    const double s2 = scales.signal_m_s * scales.signal_m_s;
    // Gaussian elimination on the (K + n^2 I) [wx wy] = [rx ry] system.
    std::vector<std::vector<double>> a(n, std::vector<double>(n + 2));
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
            a[i][j] = s2 * std::exp(-std::hypot(dives[i].at.x_m - dives[j].at.x_m, dives[i].at.y_m - dives[j].at.y_m) / scales.length_m -
                                    std::fabs(dives[i].utc_s - dives[j].utc_s) / scales.time_s);
        }
        a[i][i] += scales.noise_m_s * scales.noise_m_s;
        a[i][n] = dives[i].x_m_s;
        a[i][n + 1] = dives[i].y_m_s;
    }
    for (std::size_t c = 0; c < n; ++c) {
        for (std::size_t r = c + 1; r < n; ++r) {
            const double f = a[r][c] / a[c][c];
            for (std::size_t k = c; k < n + 2; ++k) a[r][k] -= f * a[c][k];
        }
    }
    std::vector<double> wx(n), wy(n);
    for (std::size_t c = n; c-- > 0;) {
        double sx = a[c][n], sy = a[c][n + 1];
        for (std::size_t k = c + 1; k < n; ++k) {
            sx -= a[c][k] * wx[k];
            sy -= a[c][k] * wy[k];
        }
        wx[c] = sx / a[c][c];
        wy[c] = sy / a[c][c];
    }
    const auto analysis = [&](double x, double y, double& u, double& v) {
        u = v = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double k = s2 * std::exp(-std::hypot(x - dives[i].at.x_m, y - dives[i].at.y_m) / scales.length_m -
                                           (kNow - dives[i].utc_s) / scales.time_s);
            u += k * wx[i];
            v += k * wy[i];
        }
    };
    double x_min = 1e9, y_min = 1e9, x_max = -1e9, y_max = -1e9;
    for (const DiveResidual& d : dives) {
        x_min = std::fmin(x_min, d.at.x_m), x_max = std::fmax(x_max, d.at.x_m);
        y_min = std::fmin(y_min, d.at.y_m), y_max = std::fmax(y_max, d.at.y_m);
    }
    const double spacing = (std::fmax(x_max - x_min, y_max - y_min) + 8.0 * scales.length_m) / 47.0;
    int nodes = 0, between = 0;
    for (int iy = 5; iy < 47; iy += 7) {
        for (int ix = 3; ix < 47; ix += 5) {
            const double x = x_min - 4.0 * scales.length_m + ix * spacing, y = y_min - 4.0 * scales.length_m + iy * spacing;
            double u = 0.0, v = 0.0, eu = 0.0, ev = 0.0;
            field.add_to(x, y, kNow, u, v);
            analysis(x, y, eu, ev);
            CHECK(u == doctest::Approx(eu).epsilon(1e-5).scale(1e-3));
            CHECK(v == doctest::Approx(ev).epsilon(1e-5).scale(1e-3));
            ++nodes;
            double mu = 0.0, mv = 0.0, mu_e = 0.0, mv_e = 0.0;
            field.add_to(x + 0.5 * spacing, y + 0.5 * spacing, kNow, mu, mv);
            analysis(x + 0.5 * spacing, y + 0.5 * spacing, mu_e, mv_e);
            CHECK(std::hypot(mu - mu_e, mv - mv_e) < 0.02);
            ++between;
        }
    }
    CHECK(nodes > 40);
    CHECK(between > 40);
}

TEST_CASE("an eddy the glider crossed is kept where it was met, within the DACs' noise") {
    // A Gaussian eddy (0.25 m/s at radius 12 km, centred 5 km off the
    // track) crossed by a straight track of 20 dives, 3 km each; the field
    // on the track against the eddy.
    std::mt19937 random(11);
    std::normal_distribution<double> noise(0.0, 0.03);
    const PlanePoint centre{0.0, 5000.0};
    const auto eddy = [&](PlanePoint p, double& u, double& v) {
        const double dx = p.x_m - centre.x_m, dy = p.y_m - centre.y_m, r = std::hypot(dx, dy), radius = 12000.0;
        const double speed = r > 0 ? 0.25 * (r / radius) * std::exp(0.5 * (1.0 - r * r / (radius * radius))) : 0.0;
        u = r > 0 ? -speed * dy / r : 0.0;
        v = r > 0 ? speed * dx / r : 0.0;
    };
    std::vector<DiveResidual> dives;
    for (int i = 0; i < 20; ++i) {
        DiveResidual d;
        d.at = PlanePoint{-30000.0 + 3000.0 * i, 0.0};
        d.utc_s = kNow - (19 - i) * 2 * 3600.0;
        eddy(d.at, d.x_m_s, d.y_m_s);
        d.x_m_s += noise(random);
        d.y_m_s += noise(random);
        dives.push_back(d);
    }
    ResidualFieldScales scales;  // an eddy of 0.25 m/s that stays where it is: s 0.2, T 60 days, L 10 km
    scales.length_m = 10000.0;
    scales.time_s = 60 * 86400.0;
    scales.signal_m_s = 0.2;
    DiveResidualField field;
    field.build(dives.data(), dives.size(), scales, kNow);
    REQUIRE(!field.empty());
    double worst = 0.0, error_squared = 0.0, truth_squared = 0.0;
    for (double x = -20000.0; x <= 20000.0; x += 2000.0) {
        double u = 0.0, v = 0.0, tu = 0.0, tv = 0.0;
        field.add_to(x, 0.0, kNow, u, v);
        eddy(PlanePoint{x, 0.0}, tu, tv);
        worst = std::fmax(worst, std::hypot(u - tu, v - tv));
        error_squared += (u - tu) * (u - tu) + (v - tv) * (v - tv);
        truth_squared += tu * tu + tv * tv;
        CHECK(std::hypot(u, v) <= field.bound_m_s());
    }
    // Within twice the DACs' noise everywhere, and nine tenths of the
    // eddy's variance along the track explained.
    CHECK(worst < 0.09);
    CHECK(error_squared < 0.1 * truth_squared);
    // Where the eddy turns the other way (north of its centre, off the
    // track) the field does not invent it: it fades toward none.
    double u_north = 0.0, v_north = 0.0;
    field.add_to(0.0, 30000.0, kNow, u_north, v_north);
    CHECK(std::hypot(u_north, v_north) < 0.08);
}

TEST_CASE("no residuals or scales not positive: no field") {
    DiveResidualField field;
    DiveResidual one;
    field.build(&one, 0, ResidualFieldScales{}, kNow);
    CHECK(field.empty());
    ResidualFieldScales bad;
    bad.length_m = 0.0;
    field.build(&one, 1, bad, kNow);
    CHECK(field.empty());
    double u = 0.0, v = 0.0;
    field.add_to(0.0, 0.0, kNow, u, v);
    CHECK(u == 0.0);
    CHECK(field.bound_m_s() == 0.0);
}
