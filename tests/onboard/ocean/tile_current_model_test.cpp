#include <doctest/doctest.h>

#include <cmath>
#include <algorithm>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "onboard/synthetic_tile.hpp"
#include "ocean/tile_current_model.hpp"
#include "glidepath/units.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kStep = 1.0 / 512.0;  // the synthetic tiles' quantum

fixtures::AnalyticFlow flow(fixtures::FlowKind kind, double speed = 0.3) {
    fixtures::FlowParameters p;
    p.kind = kind;
    p.speed_m_s = speed;
    return fixtures::AnalyticFlow(p, fixtures::FixtureBox{});
}

}  // namespace

TEST_CASE("bilinear/linear currents from fixed-point tiles agree with the analytic flow within the stated error") {
    // A tidal jet (U = 0.3 m/s, w = 15 km, M2) on 2 km cells, hourly steps.
    const fixtures::AnalyticFlow jet = flow(fixtures::FlowKind::tidal_jet);
    const SyntheticTile s = make_synthetic_tile(80, 60, 2000.0, {0, 50, 100, 200}, 1704067200, 3600, 25, plane_field_of(jet));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const PlaneField truth = plane_field_of(jet);
    // Interpolation error bounds, h^2/8 max|f''| per axis:
    //   y: h = 2 km, |f''| <= 2U/w^2  -> 1.33 mm/s
    //   t: dt = 1 h, |f''| <= U w_M2^2 -> 9.6 mm/s
    // plus half a quantum (0.98 mm/s); x and depth: the jet does not vary.
    const double omega = 2 * kPi / (12.42 * 3600);
    const double bound = 2000.0 * 2000.0 / 8 * 2 * 0.3 / (15000.0 * 15000.0) + 3600.0 * 3600.0 / 8 * 0.3 * omega * omega +
                         0.5 * kStep + 1e-4;  // 1e-4: the meridian convergence varies across a cell
    std::mt19937 random(11);
    std::uniform_real_distribution<double> ux(-75e3, 75e3), uy(-55e3, 55e3), ud(0, 200), ut(0, 24 * 3600);
    double worst = 0.0;
    for (int k = 0; k < 5000; ++k) {
        const double x = ux(random), y = uy(random), d = ud(random), t = ut(random);
        const PlaneCurrent expected = truth(x, y, d, t);
        if (!expected.water) continue;
        const CurrentSample got = model.sample(x, y, d, 1704067200 + t);
        // Beside the island, or on the bank between its deepest valid level
        // (50 m) and the bank itself (60 m).
        if (got.status == SampleStatus::land || got.status == SampleStatus::below_seabed) continue;
        REQUIRE(got.status == SampleStatus::ok);
        worst = std::fmax(worst, std::fmax(std::fabs(got.u_m_s - expected.u_m_s), std::fabs(got.v_m_s - expected.v_m_s)));
    }
    MESSAGE("worst error " << worst * 1000 << " mm/s, bound " << bound * 1000 << " mm/s");
    CHECK(worst <= bound);
}

TEST_CASE("at cell centres and time steps every method returns the stored sample") {
    const SyntheticTile s = make_synthetic_tile(20, 20, 2000.0, {0, 50, 100}, 0, 3600, 4,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre)));
    for (InterpolationMethods m : {InterpolationMethods{}, InterpolationMethods{HorizontalInterpolation::nearest,
                                                                                AxisInterpolation::nearest,
                                                                                AxisInterpolation::nearest}}) {
        const TileCurrentModel model(s.tile, m);
        for (std::size_t t = 0; t < 4; ++t) {
            for (std::size_t z = 0; z < 3; ++z) {
                for (std::size_t y = 0; y < 20; y += 3) {
                    for (std::size_t x = 0; x < 20; x += 3) {
                        if (s.levels[y * 20 + x] <= z) continue;
                        const CurrentSample c = model.sample(s.tile.header.origin_x_m + 2000.0 * x,
                                                             s.tile.header.origin_y_m + 2000.0 * y, s.depths[z],
                                                             static_cast<double>(s.times[t]));
                        CHECK(c.u_m_s == s.samples[tile::sample_index(t, z, y, x, 0, 20, 20, 3)] * kStep);
                        CHECK(c.v_m_s == s.samples[tile::sample_index(t, z, y, x, 1, 20, 20, 3)] * kStep);
                    }
                }
            }
        }
    }
}

TEST_CASE("depth interpolation: linear is exact on a linear profile, nearest picks the nearer level") {
    const SyntheticTile s = make_synthetic_tile(10, 10, 2000.0, {0, 20, 50, 100, 200}, 0, 3600, 2,
                                                [](double, double, double depth, double) {
                                                    return PlaneCurrent{0.3 * (1 - 2 * depth / 200), 0.0, true};
                                                });
    const TileCurrentModel linear(s.tile, InterpolationMethods{});
    CHECK(linear.sample(0, 0, 75, 0).u_m_s == doctest::Approx(0.075).epsilon(0.5 * kStep / 0.075));
    CHECK(linear.sample(0, 0, 150, 0).u_m_s == doctest::Approx(-0.15).epsilon(0.5 * kStep / 0.15));
    const TileCurrentModel nearest(s.tile, InterpolationMethods{HorizontalInterpolation::bilinear,
                                                                AxisInterpolation::nearest, AxisInterpolation::linear});
    CHECK(nearest.sample(0, 0, 74, 0).u_m_s == doctest::Approx(0.15).epsilon(0.01));  // the 50 m level
    CHECK(nearest.sample(0, 0, 76, 0).u_m_s == doctest::Approx(0.0).epsilon(0.01));   // the 100 m level
    // Every level is valid, so deeper than the last level holds it, shallower than the first holds that.
    CHECK(linear.sample(0, 0, 500, 0).status == SampleStatus::ok);
    CHECK(linear.sample(0, 0, 500, 0).u_m_s == doctest::Approx(-0.3).epsilon(0.01));
}

TEST_CASE("outside the forecast's time span the first or last step is held, and said so") {
    const SyntheticTile s = make_synthetic_tile(10, 10, 2000.0, {0}, 1000, 3600, 3,
                                                [](double, double, double, double t) {
                                                    return PlaneCurrent{0.1 + t / 36000.0, 0.0, true};
                                                });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const CurrentSample before = model.sample(0, 0, 0, 0);
    CHECK(before.status == SampleStatus::held_first_step);
    CHECK(before.u_m_s == doctest::Approx(0.1).epsilon(0.01));
    const CurrentSample after = model.sample(0, 0, 0, 1000 + 3 * 3600);
    CHECK(after.status == SampleStatus::held_last_step);
    CHECK(after.u_m_s == doctest::Approx(0.3).epsilon(0.01));
    CHECK(model.sample(0, 0, 0, 1000 + 3600).status == SampleStatus::ok);
    CHECK(model.sample(0, 0, 0, 1000 + 1800).u_m_s == doctest::Approx(0.15).epsilon(0.01));
}

TEST_CASE("outside the region, on land and below the seabed there is no current") {
    const fixtures::AnalyticFlow f = flow(fixtures::FlowKind::uniform);
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0, 20, 50, 100, 200}, 0, 3600, 2, plane_field_of(f));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const tile::TileHeader& h = s.tile.header;
    CHECK(model.sample(h.origin_x_m - 1500, 0, 0, 0).status == SampleStatus::outside_region);
    CHECK(model.sample(0, h.origin_y_m + 80 * 2000.0, 0, 0).status == SampleStatus::outside_region);
    CHECK(model.sample(h.origin_x_m - 900, 0, 0, 0).status == SampleStatus::ok);  // within the edge cell
    // The island and the bank of the fixture box, in plane metres.
    const TransverseMercator tm(48.25, -51.0, 6378137.0, 298.257223563, 1.0);
    const PlanePoint island = tm.forward(GeoPoint{48.25 + 0.4 * 0.75, -51.0 - 0.4 * 1.5});
    const PlanePoint bank = tm.forward(GeoPoint{48.25 - 0.4 * 0.75, -51.0 + 0.4 * 1.5});
    CHECK(model.sample(island.x_m, island.y_m, 0, 0).status == SampleStatus::land);
    CHECK(model.seabed_depth_m(island.x_m, island.y_m) < 0);
    CHECK(model.sample(bank.x_m, bank.y_m, 30, 0).status == SampleStatus::ok);
    CHECK(model.sample(bank.x_m, bank.y_m, 70, 0).status == SampleStatus::below_seabed);
    CHECK(model.seabed_depth_m(bank.x_m, bank.y_m) == 50.0);  // deepest valid level above the 60 m bank
    CHECK(std::isinf(model.seabed_depth_m(0, 0)));
    CHECK(model.max_speed_m_s() == doctest::Approx(0.3).epsilon(0.01));
}

TEST_CASE("a one-level tile is uniform in depth") {
    const SyntheticTile s = make_synthetic_tile(5, 5, 2000.0, {0.5f}, 0, 3600, 1, [](double, double, double, double) {
        return PlaneCurrent{0.25, -0.125, true};
    });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const CurrentSample deep = model.sample(0, 0, 150, 0);
    CHECK(deep.status == SampleStatus::ok);
    CHECK(deep.u_m_s == 0.25);
    CHECK(deep.v_m_s == -0.125);
    CHECK(std::isinf(model.seabed_depth_m(0, 0)));
}

TEST_CASE("sampling the current makes no heap allocation") {
    const SyntheticTile s = make_synthetic_tile(30, 30, 2000.0, {0, 50, 100}, 0, 3600, 5,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre)));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    double sum = 0.0;
    const AllocationScope scope;
    for (int k = 0; k < 1000; ++k) sum += model.sample(k * 10.0, -k * 7.0, k % 100, k * 30.0).u_m_s;
    CHECK(scope.allocations() == 0);
    CHECK(std::isfinite(sum));
}

TEST_CASE("regional bounds hold every sample inside their box, at every depth and time, and are tight within a cell") {
    // The double gyre with its island and bank (dry cells, a shallow shelf),
    // 4 levels, 5 steps: boxes anywhere, sampled inside at random.
    const SyntheticTile s = make_synthetic_tile(40, 30, 2000.0, {0, 20, 50, 100}, 0, 3600, 5,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre, 0.8)));
    const tile::TileHeader& h = s.tile.header;
    std::mt19937 random(41);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const HorizontalInterpolation horizontal : {HorizontalInterpolation::bilinear, HorizontalInterpolation::nearest}) {
        InterpolationMethods methods;
        methods.horizontal = horizontal;
        const TileCurrentModel model(s.tile, methods);
        int samples_checked = 0;
        for (int trial = 0; trial < 300; ++trial) {
            // Some boxes reach beyond the tile; some are a fraction of a cell.
            const double width = trial % 3 == 0 ? 600.0 * unit(random) : 12000.0 * unit(random);
            const double x0 = h.origin_x_m - 3000.0 + (40 * 2000.0 + 6000.0) * unit(random);
            const double y0 = h.origin_y_m - 3000.0 + (30 * 2000.0 + 6000.0) * unit(random);
            const CurrentBounds b = model.bounds_within(x0, y0, x0 + width, y0 + 0.7 * width);
            for (int k = 0; k < 40; ++k) {
                const double x = x0 + width * unit(random), y = y0 + 0.7 * width * unit(random);
                const double depth = 120.0 * unit(random), t = -1800.0 + 6.0 * 3600.0 * unit(random);
                const CurrentSample c = model.sample(x, y, depth, t);
                if (!has_current(c.status)) continue;
                ++samples_checked;
                CHECK(b.water);
                for (int d = 0; d < kBoundDirections; ++d) {
                    const double a = 2.0 * kPi * d / kBoundDirections;
                    CHECK(c.u_m_s * std::cos(a) + c.v_m_s * std::sin(a) <= b.along_m_s[d]);
                }
                CHECK(std::hypot(c.u_m_s, c.v_m_s) <= b.speed_m_s);
            }
        }
        CHECK(samples_checked > 5000);
        // Never looser than the whole tile's bound, and the whole tile's
        // bound is the directional bound A* had before.
        const CurrentBounds whole = model.bounds_within(-1e9, -1e9, 1e9, 1e9);
        CHECK(whole.speed_m_s == doctest::Approx(model.max_speed_m_s()).epsilon(1e-6));
        CHECK(model.directional_bound_m_s(1, 0) == doctest::Approx(whole.along_m_s[0]).epsilon(1e-6));
    }
    // Bilinear inside one wet cell: the bound is the largest of the box's
    // corners (e . c is bilinear there), not of the cell's nodes.
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const double cx = h.origin_x_m + 20 * 2000.0 + 300.0, cy = h.origin_y_m + 8 * 2000.0 + 500.0;
    const CurrentBounds b = model.bounds_within(cx, cy, cx + 900.0, cy + 700.0);
    const CurrentBounds cell = model.bounds_within(cx - 300.0, cy - 500.0, cx + 1700.0, cy + 1500.0);
    double corners_most = -1e9;
    for (const double x : {cx, cx + 900.0}) {
        for (const double y : {cy, cy + 700.0}) {
            for (const float depth : s.depths) {
                for (const std::int64_t t : s.times) {
                    const CurrentSample c = model.sample(x, y, depth, static_cast<double>(t));
                    REQUIRE(c.status == SampleStatus::ok);
                    corners_most = std::fmax(corners_most, c.u_m_s);
                }
            }
        }
    }
    CHECK(b.along_m_s[0] == doctest::Approx(corners_most).epsilon(1e-5));
    CHECK(b.along_m_s[0] <= cell.along_m_s[0]);
    // No water: a box on land more than a cell from the sea has none; one
    // within a cell of it has the sea's currents.
    const SyntheticTile coast = make_synthetic_tile(20, 10, 2000.0, {0}, 0, 3600, 1, [](double x, double, double, double) {
        return PlaneCurrent{0.4, 0.1, x > 0.0};
    });
    const TileCurrentModel coast_model(coast.tile, InterpolationMethods{});
    CHECK_FALSE(coast_model.bounds_within(-12000.0, -2000.0, -6000.0, 2000.0).water);
    const CurrentBounds shore = coast_model.bounds_within(-900.0, -2000.0, -100.0, 2000.0);
    CHECK(shore.water);
    CHECK(shore.along_m_s[0] == doctest::Approx(0.4).epsilon(0.01));
}

namespace {

// The tile's own trilinear-in-(x, y, z)-then-linear-in-t interpolation, in
// double precision from the stored quanta, for a tile wet everywhere: the
// oracle for the model's cached path.
CurrentSample direct_sample(const SyntheticTile& s, double x_m, double y_m, double depth_m, double t_utc_s) {
    const tile::TileHeader& h = s.tile.header;
    const auto axis = [](double f, std::size_t n, std::size_t& i0, std::size_t& i1, double& w) {
        f = std::fmin(std::fmax(f, 0.0), static_cast<double>(n - 1));
        i0 = static_cast<std::size_t>(std::floor(f));
        i1 = std::min(i0 + 1, n - 1);
        w = f - static_cast<double>(i0);
    };
    std::size_t x0, x1, y0, y1, z0 = 0, z1 = 0, t0 = 0, t1 = 0;
    double wx, wy, wz = 0.0, wt = 0.0;
    axis((x_m - h.origin_x_m) / h.spacing_m, h.nx, x0, x1, wx);
    axis((y_m - h.origin_y_m) / h.spacing_m, h.ny, y0, y1, wy);
    while (z0 + 1 < s.depths.size() && s.depths[z0 + 1] <= depth_m) ++z0;
    z1 = std::min<std::size_t>(z0 + 1, s.depths.size() - 1);
    if (z1 != z0) wz = std::fmin(std::fmax((depth_m - s.depths[z0]) / (s.depths[z1] - s.depths[z0]), 0.0), 1.0);
    while (t0 + 1 < s.times.size() && static_cast<double>(s.times[t0 + 1]) <= t_utc_s) ++t0;
    t1 = std::min<std::size_t>(t0 + 1, s.times.size() - 1);
    if (t1 != t0) wt = (t_utc_s - static_cast<double>(s.times[t0])) / static_cast<double>(s.times[t1] - s.times[t0]);
    CurrentSample out;
    double uv[2] = {0.0, 0.0};
    for (std::size_t c = 0; c < 2; ++c) {
        for (const auto& [t, w_t] : {std::pair{t0, 1.0 - wt}, std::pair{t1, wt}}) {
            for (const auto& [z, w_z] : {std::pair{z0, 1.0 - wz}, std::pair{z1, wz}}) {
                for (const auto& [y, w_y] : {std::pair{y0, 1.0 - wy}, std::pair{y1, wy}}) {
                    for (const auto& [x, w_x] : {std::pair{x0, 1.0 - wx}, std::pair{x1, wx}}) {
                        uv[c] += w_t * w_z * w_y * w_x *
                                 s.samples[tile::sample_index(t, z, y, x, c, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                    }
                }
            }
        }
    }
    out.u_m_s = uv[0];
    out.v_m_s = uv[1];
    return out;
}

}  // namespace

TEST_CASE("the column cache changes no sample: any order, repeats, other models and threads between") {
    // Points sampled as a leg's profiles sample them (the same point at other
    // depths and nearly the same times), shuffled, repeated, interleaved with
    // a second model of another tile; each against the direct interpolation.
    // Water everywhere, varying along every axis.
    const auto varying = [](double scale) {
        return [scale](double x, double y, double depth, double t) {
            PlaneCurrent c;
            c.u_m_s = scale * (0.3 * std::sin(x / 9000.0) * std::cos(t / 7000.0) + 0.1 * (1.0 - depth / 100.0));
            c.v_m_s = scale * (0.2 * std::cos(y / 7000.0 + depth / 80.0) + 0.05 * std::sin(t / 5000.0));
            return c;
        };
    };
    const SyntheticTile s = make_synthetic_tile(40, 30, 2000.0, {0, 20, 50, 100, 150, 200}, 0, 3600, 6, varying(1.0));
    const SyntheticTile other = make_synthetic_tile(40, 30, 2000.0, {0, 20, 50, 100, 150, 200}, 0, 3600, 6, varying(-0.7));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const TileCurrentModel other_model(other.tile, InterpolationMethods{});
    struct Query {
        double x, y, depth, t;
    };
    std::vector<Query> queries;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> along(-35000.0, 35000.0), depth(0.0, 200.0), time(0.0, 5 * 3600.0);
    for (int p = 0; p < 200; ++p) {
        const double x = along(random), y = 0.7 * along(random), t = time(random);
        for (int k = 0; k < 10; ++k) queries.push_back({x, y, depth(random), t + 60.0 * k});
    }
    // Straddling a time step at one point: two brackets in turn.
    for (int k = 0; k < 10; ++k) queries.push_back({1234.5, -678.9, 20.0 * k, 3600.0 + (k % 2 ? 30.0 : -30.0)});
    std::vector<Query> shuffled = queries;
    shuffled.insert(shuffled.end(), queries.begin(), queries.end());
    std::shuffle(shuffled.begin() + static_cast<std::ptrdiff_t>(queries.size()), shuffled.end(), random);
    const auto check_all = [&](const std::vector<Query>& list, double& worst_m_s) {
        for (std::size_t i = 0; i < list.size(); ++i) {
            const Query& q = list[i];
            const CurrentSample got = model.sample(q.x, q.y, q.depth, q.t);
            if (!has_current(got.status)) worst_m_s = 1.0;  // the oracle's tile is water everywhere
            const CurrentSample want = direct_sample(s, q.x, q.y, q.depth, q.t);
            worst_m_s = std::fmax(worst_m_s, std::hypot(got.u_m_s - want.u_m_s, got.v_m_s - want.v_m_s));
            if (i % 7 == 0) {  // the other model, at the same point, in between
                const CurrentSample other_got = other_model.sample(q.x, q.y, q.depth, q.t);
                const CurrentSample other_want = direct_sample(other, q.x, q.y, q.depth, q.t);
                worst_m_s = std::fmax(worst_m_s, std::hypot(other_got.u_m_s - other_want.u_m_s, other_got.v_m_s - other_want.v_m_s));
            }
        }
    };
    double worst_m_s = 0.0;
    check_all(shuffled, worst_m_s);
    CHECK(worst_m_s < 1e-12);
    // Two threads through the one model, each in its own order.
    double worst_a = 0.0, worst_b = 0.0;
    std::vector<Query> reversed(shuffled.rbegin(), shuffled.rend());
    std::thread a([&] { check_all(shuffled, worst_a); });
    std::thread b([&] { check_all(reversed, worst_b); });
    a.join();
    b.join();
    CHECK(worst_a < 1e-12);
    CHECK(worst_b < 1e-12);
    // To the bit, whatever came before: a fresh model sampling the list
    // backwards gives each query exactly what this one gave it forwards.
    std::vector<CurrentSample> forward;
    for (const Query& q : shuffled) forward.push_back(model.sample(q.x, q.y, q.depth, q.t));
    const TileCurrentModel fresh(s.tile, InterpolationMethods{});
    std::size_t differing = 0;
    for (std::size_t i = shuffled.size(); i-- > 0;) {
        const CurrentSample c = fresh.sample(shuffled[i].x, shuffled[i].y, shuffled[i].depth, shuffled[i].t);
        if (c.u_m_s != forward[i].u_m_s || c.v_m_s != forward[i].v_m_s) ++differing;
    }
    CHECK(differing == 0);
}

TEST_CASE("the tile's speed and directional bounds are those of every valid sample, scanned or not") {
    // Currents of no pattern (a hash of the point), land in one corner and a
    // seabed that shoals westward, in a narrow span of u quanta (the scan by
    // each u's least and greatest v) and a wide one (every sample).
    for (const double amplitude_quanta : {1500.0, 20000.0}) {
        CAPTURE(amplitude_quanta);
        const auto noise = [](double x, double y, double depth, double t, double salt) {
            const double h = std::sin(x * 12.9898e-3 + y * 78.233e-3 + depth * 0.37 + t * 1.1e-3 + salt) * 43758.5453;
            return 2.0 * (h - std::floor(h)) - 1.0;
        };
        const PlaneField field = [&](double x, double y, double depth, double t) {
            PlaneCurrent c;
            c.water = !(x < -10000.0 && y < 0.0) && depth <= 100.0 + 0.004 * (x + 30000.0);
            c.u_m_s = amplitude_quanta * kStep * noise(x, y, depth, t, 0.0);
            c.v_m_s = amplitude_quanta * kStep * noise(x, y, depth, t, 1.7);
            return c;
        };
        const SyntheticTile s = make_synthetic_tile(30, 20, 2000.0, {0, 50, 100, 200}, 0, 3600, 6, field);
        const TileCurrentModel model(s.tile, InterpolationMethods{});
        const tile::TileHeader& h = s.tile.header;
        double most[kBoundDirections], max_squared = 0.0;
        for (double& m : most) m = -1e300;
        for (std::size_t t = 0; t < h.nt; ++t) {
            for (std::size_t z = 0; z < h.nz; ++z) {
                for (std::size_t c = 0; c < std::size_t{h.nx} * h.ny; ++c) {
                    if (s.levels[c] <= z) continue;
                    const double u = s.samples[tile::sample_index(t, z, c / h.nx, c % h.nx, 0, h.nx, h.ny, h.nz)];
                    const double v = s.samples[tile::sample_index(t, z, c / h.nx, c % h.nx, 1, h.nx, h.ny, h.nz)];
                    max_squared = std::max(max_squared, u * u + v * v);
                    for (int k = 0; k < kBoundDirections; ++k) {
                        const double a = 2.0 * kPi * k / kBoundDirections;
                        most[k] = std::max(most[k], u * std::cos(a) + v * std::sin(a));
                    }
                }
            }
        }
        CHECK(model.max_speed_m_s() == doctest::Approx(std::sqrt(max_squared) * kStep).epsilon(1e-12));
        for (int k = 0; k < kBoundDirections; ++k) {
            CAPTURE(k);
            const double a = 2.0 * kPi * k / kBoundDirections;
            // Within rounding of the float the bound is kept in: a quantum apart would fail.
            CHECK(model.directional_bound_m_s(std::cos(a), std::sin(a)) == doctest::Approx(most[k] * kStep).epsilon(1e-6));
        }
    }
}
