// The forecast-error estimate against known perturbations: DACs synthesised
// from a truth that is the forecast displaced, scaled, late or biased (dive
// averages over the track and yo, sampled more finely than the estimator
// does), recovered within stated tolerances; a perfect forecast gives no
// error; a wild DAC is gated.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>

#include "allocation_counter.hpp"
#include "ocean/forecast_error_estimate.hpp"
#include "onboard/synthetic_tile.hpp"
#include "ocean/tile_current_model.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kT0 = 1704067200.0;
constexpr double kDiveS = 4 * 3600.0;
const TransverseMercator kFrame(48.25, -51.0, 6378137.0, 298.257223563, 1.0);
constexpr double kOmega = kM2OmegaRadS;

using Flow = std::function<PlaneCurrent(double x, double y, double z, double t_s)>;

SyntheticTile tile_of(const Flow& flow) {
    // 140 x 100 km, 0-100 m, 100 h of half-hourly steps: room for every synthesised track and a day after.
    return make_synthetic_tile(70, 50, 2000.0, {0, 50, 100}, static_cast<std::int64_t>(kT0), 1800, 200, flow);
}

// A tide that varies across the box (so amplitude, phase and bias separate).
PlaneCurrent tide(double x, double y, double, double t_s) {
    return PlaneCurrent{0.35 * std::cos(kOmega * t_s) * (1.0 + y / 150000.0) + 0.05,
                        0.12 * std::sin(kOmega * t_s + x / 80000.0), true};
}

// A steady eastward jet on y = offset.
PlaneCurrent jet(double y, double offset_m) {
    const double s = 1.0 / std::cosh((y - offset_m) / 15000.0);
    return PlaneCurrent{0.5 * s * s, 0.0, true};
}

// `count` dives of a glider making good `velocity` from `start`, each DAC
// the truth's exact dive average (0-100 m yo) plus `error`.
DacHistory synthesise(const tile::Tile& truth, PlanePoint start, PlanePoint velocity, std::size_t count,
                      PlanePoint error = PlanePoint{}) {
    const TileCurrentModel model(truth, InterpolationMethods{});
    DacHistory history;
    PlanePoint p = start;
    for (std::size_t k = 0; k < count; ++k) {
        const double t0 = kT0 + 3600.0 + k * (kDiveS + 900.0);
        const PlanePoint q{p.x_m + velocity.x_m * kDiveS, p.y_m + velocity.y_m * kDiveS};
        double su = 0, sv = 0;
        int n = 0;
        for (int i = 0; i < 40; ++i) {
            const double f = (i + 0.5) / 40;
            for (int j = 0; j < 10; ++j) {
                const CurrentSample c = model.sample(p.x_m + f * (q.x_m - p.x_m), p.y_m + f * (q.y_m - p.y_m), 10.0 * j + 5.0,
                                                     t0 + f * kDiveS);
                REQUIRE(has_current(c.status));
                su += c.u_m_s, sv += c.v_m_s, ++n;
            }
        }
        DiveRecord d;
        const GeoPoint a = kFrame.inverse(p), b = kFrame.inverse(q);
        d.start_utc_s = t0, d.end_utc_s = t0 + kDiveS;
        d.start_lat_deg = a.lat_deg, d.start_lon_deg = a.lon_deg, d.end_lat_deg = b.lat_deg, d.end_lon_deg = b.lon_deg;
        // Plane components to east/north, as a glider reports them.
        const EastNorth en = kFrame.east_north_basis(b).to_east_north(su / n + error.x_m * (k + 1 == count),
                                                                       sv / n + error.y_m * (k + 1 == count));
        d.dac_east_m_s = en.east, d.dac_north_m_s = en.north;
        d.climb_to_m = 0, d.dive_to_m = 100;
        d.track_known = d.profile_known = true;
        history.add(d, kMaxHistoryDives);
        p = q;
    }
    return history;
}

EstimateSettings settings_for_estimate() {
    EstimateSettings settings;
    settings.dac_memory_s = 30 * 86400.0;  // every synthesised dive counts alike
    return settings;
}

ForecastErrorEstimate estimate(const tile::Tile& forecast, DacHistory& history) {
    const TileCurrentModel model(forecast, InterpolationMethods{});
    return estimate_forecast_error(model, kFrame, history, settings_for_estimate(), history.newest().end_utc_s + 900.0);
}

}  // namespace

TEST_CASE("a perfect forecast yields an estimate of no error") {
    const SyntheticTile forecast = tile_of(tide);
    DacHistory history = synthesise(forecast.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 16);
    const ForecastErrorEstimate e = estimate(forecast.tile, history);
    MESSAGE("bias " << e.bias_x_m_s << "," << e.bias_y_m_s << " amplitude " << e.amplitude << " lag " << e.lag_s / 3600
                    << " h shift " << e.shift_x_m << "," << e.shift_y_m << " m");
    CHECK(e.bias_m_s() < 0.005);
    CHECK(e.amplitude == doctest::Approx(1.0).epsilon(0.02));
    CHECK(std::fabs(e.lag_s) < 0.1 * 3600);
    CHECK(std::hypot(e.shift_x_m, e.shift_y_m) < 500.0);
    CHECK(e.dives_used == 16);
    CHECK(e.dives_rejected == 0);
}

TEST_CASE("a tide late, stronger and a uniform bias are recovered from dive-averaged DACs") {
    const SyntheticTile forecast = tile_of(tide);
    struct Case {
        const char* name;
        double lag_s, scale, bias_x, bias_y;
    };
    for (const Case& c : {Case{"2.5 h late", 2.5 * 3600, 1.0, 0.0, 0.0}, Case{"1.5 h early", -1.5 * 3600, 1.0, 0.0, 0.0},
                          Case{"30% stronger", 0.0, 1.3, 0.0, 0.0}, Case{"40% weaker", 0.0, 0.6, 0.0, 0.0},
                          Case{"bias", 0.0, 1.0, 0.08, -0.05}, Case{"all three", 2.0 * 3600, 1.25, -0.05, 0.04}}) {
        const std::string name = c.name;
        CAPTURE(name);
        const SyntheticTile truth = tile_of([&](double x, double y, double z, double t) {
            PlaneCurrent f = tide(x, y, z, t - c.lag_s);
            // The tidal part scaled; the 0.05 mean too (the model scales all).
            f.u_m_s = c.scale * f.u_m_s + c.bias_x;
            f.v_m_s = c.scale * f.v_m_s + c.bias_y;
            return f;
        });
        DacHistory history = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 18);
        const ForecastErrorEstimate e = estimate(forecast.tile, history);
        MESSAGE(name << ": bias " << e.bias_x_m_s << "," << e.bias_y_m_s << " amplitude " << e.amplitude << " lag "
                       << e.lag_s / 3600 << " h, sigma amplitude " << e.sigma[2]);
        CHECK(std::fabs(e.lag_s - c.lag_s) < 0.3 * 3600);
        CHECK(e.amplitude == doctest::Approx(c.scale).epsilon(0.05));
        CHECK(std::fabs(e.bias_x_m_s - c.bias_x) < 0.015);
        CHECK(std::fabs(e.bias_y_m_s - c.bias_y) < 0.015);
        CHECK(e.dives_rejected == 0);
    }
}

TEST_CASE("a displaced jet is found from dives across it") {
    const SyntheticTile forecast = tile_of([](double, double y, double, double) { return jet(y, 0.0); });
    for (const double offset_m : {6000.0, -8000.0}) {
        CAPTURE(offset_m);
        const SyntheticTile truth = tile_of([&](double, double y, double, double) { return jet(y, offset_m); });
        DacHistory history = synthesise(truth.tile, PlanePoint{0, -40000}, PlanePoint{0.0, 0.25}, 20);
        const ForecastErrorEstimate e = estimate(forecast.tile, history);
        MESSAGE("shift " << e.shift_x_m << "," << e.shift_y_m << " m, sigma " << e.sigma[5] << " amplitude " << e.amplitude
                         << " bias " << e.bias_x_m_s << "," << e.bias_y_m_s);
        CHECK(std::fabs(e.shift_y_m - offset_m) < 1500.0);
        CHECK(e.amplitude == doctest::Approx(1.0).epsilon(0.1));
        CHECK(e.bias_m_s() < 0.03);
    }
}

TEST_CASE("a single wild DAC is gated and does not throw the estimate off; two in a row are believed") {
    const SyntheticTile forecast = tile_of(tide);
    DacHistory history = synthesise(forecast.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 12, PlanePoint{0.8, -0.5});
    const ForecastErrorEstimate wild = estimate(forecast.tile, history);
    CHECK(wild.newest_rejected);
    CHECK(history.newest().rejected);
    CHECK(wild.bias_m_s() < 0.005);
    CHECK(wild.amplitude == doctest::Approx(1.0).epsilon(0.02));
    CHECK(wild.residual_m_s() == 0.0);  // no local correction from a rejected dive

    // The next dive is off the same way: the ocean changed, both count.
    DiveRecord next = history.newest();
    next.start_utc_s += kDiveS + 900.0;
    next.end_utc_s += kDiveS + 900.0;
    next.rejected = false;
    history.add(next, kMaxHistoryDives);
    const ForecastErrorEstimate believed = estimate(forecast.tile, history);
    CHECK_FALSE(believed.newest_rejected);
    CHECK(history.dives_rejected_count() == 0);
    CHECK(believed.bias_m_s() > 0.02);
}

TEST_CASE("the estimate and the corrected field allocate nothing, and the field applies the estimate") {
    const SyntheticTile forecast = tile_of(tide);
    const SyntheticTile truth = tile_of([](double x, double y, double z, double t) {
        PlaneCurrent f = tide(x, y, z, t - 2 * 3600.0);
        f.u_m_s += 0.06;
        return f;
    });
    DacHistory history = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 16);
    const TileCurrentModel model(forecast.tile, InterpolationMethods{});
    const TileCurrentModel truth_model(truth.tile, InterpolationMethods{});
    const AllocationScope scope;
    const ForecastErrorEstimate e =
        estimate_forecast_error(model, kFrame, history, settings_for_estimate(), history.newest().end_utc_s + 900.0);
    const EstimatedField corrected(model, e, 20000.0, 6 * 3600.0);
    double forecast_error = 0, corrected_error = 0;
    for (int k = 0; k < 48; ++k) {
        const double t = history.newest().end_utc_s + k * 1800.0, x = -20000 + 1000.0 * k, y = 10000;
        const CurrentSample a = truth_model.sample(x, y, 50, t), b = model.sample(x, y, 50, t), c = corrected.sample(x, y, 50, t);
        forecast_error += std::hypot(a.u_m_s - b.u_m_s, a.v_m_s - b.v_m_s);
        corrected_error += std::hypot(a.u_m_s - c.u_m_s, a.v_m_s - c.v_m_s);
    }
    CHECK(scope.allocations() == 0);
    MESSAGE("mean error over the next day: forecast " << forecast_error / 48 << " m/s, corrected " << corrected_error / 48);
    CHECK(corrected_error < 0.25 * forecast_error);
}

TEST_CASE("with no forecast, a DAC series' mean and M2 tide are recovered and predict the next dive better than the last DAC") {
    // The forecast knows nothing (zero everywhere); the truth is a mean flow
    // with an M2 tide the same everywhere (as a shelf DAC series holds).
    const SyntheticTile forecast = tile_of([](double, double, double, double) { return PlaneCurrent{0.0, 0.0, true}; });
    constexpr double kMeanX = 0.12, kMeanY = -0.04, kCosX = 0.10, kSinX = 0.03, kCosY = -0.02, kSinY = 0.07;
    const auto truth_at = [&](double t) {
        return PlaneCurrent{kMeanX + kCosX * std::cos(kOmega * t) + kSinX * std::sin(kOmega * t),
                            kMeanY + kCosY * std::cos(kOmega * t) + kSinY * std::sin(kOmega * t), true};
    };
    // truth_at takes UTC seconds; the tile's flow is given seconds since its start.
    const SyntheticTile truth = tile_of([&](double, double, double, double t) { return truth_at(kT0 + t); });

    // One dive (4 h 15 min a cycle) spans less than half an M2 period: no tide yet.
    DacHistory one = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 1);
    const ForecastErrorEstimate early = estimate(forecast.tile, one);
    CHECK_FALSE(early.tides[0].fitted);
    CHECK_FALSE(early.tides[1].fitted);
    CHECK(early.tide_bound_m_s() == 0.0);

    // 14 dives (2.5 days): M2 and K1 are both fitted; M2 comes out as made, K1
    // near none. A tide this strong needs the tidal prior raised (the
    // mission plan's dac_tide_sigma_m_s), as a pilot would in such waters.
    DacHistory history = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 14);
    const TileCurrentModel zero(forecast.tile, InterpolationMethods{});
    EstimateSettings strong_tides = settings_for_estimate();
    strong_tides.tide_sigma_m_s = 0.10;
    const ForecastErrorEstimate e =
        estimate_forecast_error(zero, kFrame, history, strong_tides, history.newest().end_utc_s + 900.0);
    const TideHarmonic& m2 = e.tides[0];
    MESSAGE("mean " << e.bias_x_m_s << "," << e.bias_y_m_s << " M2 cos " << m2.cos_x_m_s << "," << m2.cos_y_m_s << " sin "
                    << m2.sin_x_m_s << "," << m2.sin_y_m_s << " K1 bound " << e.tides[1].amplitude_bound_m_s());
    REQUIRE(m2.fitted);
    REQUIRE(e.tides[1].fitted);
    // Dive averages over 4 h damp an M2 amplitude by sinc(w 2 h) = 0.89; the
    // estimator samples along each dive, so it undoes that: within 0.02 m/s.
    CHECK(std::fabs(e.bias_x_m_s - kMeanX) < 0.01);
    CHECK(std::fabs(e.bias_y_m_s - kMeanY) < 0.01);
    CHECK(std::fabs(m2.cos_x_m_s - kCosX) < 0.02);
    CHECK(std::fabs(m2.sin_x_m_s - kSinX) < 0.02);
    CHECK(std::fabs(m2.cos_y_m_s - kCosY) < 0.02);
    CHECK(std::fabs(m2.sin_y_m_s - kSinY) < 0.02);
    CHECK(e.tides[1].amplitude_bound_m_s() < 0.02);

    // The corrected field over the next dive against the truth, and against persistence (the last DAC).
    const TileCurrentModel model(forecast.tile, InterpolationMethods{});
    const EstimatedField corrected(model, e, 20000.0, 6 * 3600.0);
    const double t0 = history.newest().end_utc_s + 900.0;
    double su = 0, sv = 0, tu = 0, tv = 0;
    for (int k = 0; k < 40; ++k) {
        const double t = t0 + (k + 0.5) / 40 * kDiveS;
        const CurrentSample c = corrected.sample(0.0, 0.0, 50.0, t);
        su += c.u_m_s / 40, sv += c.v_m_s / 40;
        tu += truth_at(t).u_m_s / 40, tv += truth_at(t).v_m_s / 40;
    }
    const PlanePoint last = kFrame.east_north_basis(GeoPoint{history.newest().end_lat_deg, history.newest().end_lon_deg})
                                .to_plane(history.newest().dac_east_m_s, history.newest().dac_north_m_s);
    const double estimated_miss = std::hypot(su - tu, sv - tv), persistence_miss = std::hypot(last.x_m - tu, last.y_m - tv);
    MESSAGE("next dive's DAC: estimated off by " << estimated_miss << " m/s, the last DAC by " << persistence_miss);
    CHECK(estimated_miss < 0.02);
    CHECK(estimated_miss < 0.25 * persistence_miss);
    // The bound covers the tide.
    CHECK(corrected.speed_bound_m_s() >= e.bias_m_s() + m2.amplitude_bound_m_s());

    // With the default prior (0.02 m/s a term) the tide is shrunk (a strong
    // tide is taken for less than it is) but the estimate still beats persistence by half.
    DacHistory again = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 14);
    const ForecastErrorEstimate shrunk = estimate(forecast.tile, again);
    const EstimatedField shrunk_field(model, shrunk, 20000.0, 6 * 3600.0);
    double du = 0, dv = 0;
    for (int k = 0; k < 40; ++k) {
        const double t = t0 + (k + 0.5) / 40 * kDiveS;
        const CurrentSample c = shrunk_field.sample(0.0, 0.0, 50.0, t);
        du += (c.u_m_s - truth_at(t).u_m_s) / 40, dv += (c.v_m_s - truth_at(t).v_m_s) / 40;
    }
    MESSAGE("default prior: M2 bound " << shrunk.tides[0].amplitude_bound_m_s() << " of " << m2.amplitude_bound_m_s()
                                       << ", next dive off by " << std::hypot(du, dv));
    CHECK(shrunk.tides[0].amplitude_bound_m_s() < m2.amplitude_bound_m_s());
    CHECK(std::hypot(du, dv) < 0.5 * persistence_miss);
}

TEST_CASE("an eddy the forecast lacks: the correction field keeps what every dive across it said, the newest residual only its own") {
    // Truth: the tidal forecast plus a Gaussian eddy (0.2 m/s at 12 km) on
    // the track of 16 dives; the global terms cannot hold it.
    const SyntheticTile forecast = tile_of(tide);
    const PlanePoint centre{-30000.0, -12000.0};
    const auto eddy = [centre](double x, double y, double& u, double& v) {
        const double dx = x - centre.x_m, dy = y - centre.y_m, r2 = dx * dx + dy * dy, radius = 12000.0;
        const double gain = 0.2 / radius * std::exp(0.5 * (1.0 - r2 / (radius * radius)));
        u = -gain * dy;
        v = gain * dx;
    };
    const SyntheticTile truth = tile_of([&](double x, double y, double z, double t) {
        PlaneCurrent f = tide(x, y, z, t);
        double u = 0.0, v = 0.0;
        eddy(x, y, u, v);
        f.u_m_s += u;
        f.v_m_s += v;
        return f;
    });
    DacHistory history = synthesise(truth.tile, PlanePoint{-60000, -20000}, PlanePoint{0.25, 0.08}, 16);
    const TileCurrentModel model(forecast.tile, InterpolationMethods{});
    EstimateSettings settings = settings_for_estimate();
    settings.dive_residuals = true;
    const double now = history.newest().end_utc_s + 900.0;
    const AllocationScope scope;
    const ForecastErrorEstimate e = estimate_forecast_error(model, kFrame, history, settings, now);
    ResidualFieldScales scales;
    scales.length_m = 10000.0;
    scales.time_s = 2 * 86400.0;
    DiveResidualField field;
    field.build(e.dive_residuals, e.dive_residual_count, scales, now);
    const EstimatedField with_field(model, e, 20000.0, 6 * 3600.0, -1e300, &field);
    const EstimatedField newest_only(model, e, 20000.0, 6 * 3600.0);
    CHECK(scope.allocations() == 0);
    CHECK(e.dive_residual_count == e.dives_used);
    // Along the track the glider flew (through the eddy), now: the eddy's
    // error left by each.
    double field_error = 0.0, newest_error = 0.0, eddy_size = 0.0;
    for (int k = 0; k < 40; ++k) {
        const double f = k / 39.0, x = -60000.0 + f * 0.25 * kDiveS * 14, y = -20000.0 + f * 0.08 * kDiveS * 14;
        double u = 0.0, v = 0.0;
        eddy(x, y, u, v);
        const CurrentSample b = model.sample(x, y, 50, now);
        const CurrentSample a = with_field.sample(x, y, 50, now), c = newest_only.sample(x, y, 50, now);
        field_error += std::hypot(a.u_m_s - b.u_m_s - u, a.v_m_s - b.v_m_s - v);
        newest_error += std::hypot(c.u_m_s - b.u_m_s - u, c.v_m_s - b.v_m_s - v);
        eddy_size += std::hypot(u, v);
        CHECK(std::hypot(a.u_m_s, a.v_m_s) <= with_field.speed_bound_m_s());
    }
    MESSAGE("mean eddy error along the track: field " << field_error / 40 << " m/s, newest residual " << newest_error / 40
                                                      << ", the eddy " << eddy_size / 40);
    CHECK(field_error < 0.6 * newest_error);
    CHECK(field_error < 0.6 * eddy_size);
}
