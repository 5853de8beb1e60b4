#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "allocation_counter.hpp"
#include "onboard/synthetic_tile.hpp"
#include "ocean/tile_current_model.hpp"
#include "flight/travel_time.hpp"
#include "glidepath/units.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {


// An exact uniform current everywhere: the oracle field.
class UniformField final : public CurrentField {
public:
    UniformField(double u, double v) : u_(u), v_(v) {}
    CurrentSample sample(double, double, double, double) const override { return CurrentSample{u_, v_, SampleStatus::ok}; }
    double seabed_depth_m(double, double) const override { return 1e9; }

private:
    double u_, v_;
};

// The closed form for a straight leg d in a uniform current c at speed V.
double closed_form_time(double dx, double dy, double cu, double cv, double speed) {
    const double dc = dx * cu + dy * cv, d2 = dx * dx + dy * dy, k = speed * speed - (cu * cu + cv * cv);
    return (-dc + std::sqrt(dc * dc + d2 * k)) / k;
}

fixtures::AnalyticFlow flow(fixtures::FlowKind kind, double speed) {
    fixtures::FlowParameters p;
    p.kind = kind;
    p.speed_m_s = speed;
    return fixtures::AnalyticFlow(p, fixtures::FixtureBox{});
}

}  // namespace

TEST_CASE("in a uniform current the leg time equals the closed form") {
    TravelSettings settings;
    struct Case {
        double dx, dy, cu, cv;
    };
    for (const Case c : {Case{20000, 0, 0.1, 0.0}, Case{20000, 0, -0.2, 0.1}, Case{-5000, 12000, 0.15, -0.25},
                         Case{3000, 3000, 0.0, 0.0}, Case{-7000, -1000, 0.29, 0.0}}) {
        const UniformField field(c.cu, c.cv);
        const LegTime leg = travel_time_segment(field, PlanePoint{0, 0}, PlanePoint{c.dx, c.dy}, 0, 100, 0, settings);
        REQUIRE(leg.passable());
        const double expected = closed_form_time(c.dx, c.dy, c.cu, c.cv, settings.speed_m_s);
        CHECK(leg.time_s == doctest::Approx(expected).epsilon(1e-9));
        // Table I's split into dives changes nothing in a uniform current.
        const LegTime glider = travel_time_glider(field, PlanePoint{0, 0}, PlanePoint{c.dx, c.dy}, DiveProfile{0, 200}, 0, settings);
        CHECK(glider.time_s == doctest::Approx(expected).epsilon(1e-9));
    }
}

TEST_CASE("a uniform current read from a fixed-point tile gives the closed form to 1e-6") {
    const double cu = 51.0 / 512, cv = -30.0 / 512;  // exactly representable
    const SyntheticTile s = make_synthetic_tile(40, 40, 2000.0, {0, 100, 200}, 0, 3600, 3, [&](double, double, double, double) {
        return PlaneCurrent{cu, cv, true};
    });
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    TravelSettings settings;
    const LegTime leg = travel_time_glider(model, PlanePoint{-30000, -10000}, PlanePoint{25000, 20000}, DiveProfile{0, 200}, 0, settings);
    REQUIRE(leg.passable());
    CHECK(leg.time_s == doctest::Approx(closed_form_time(55000, 30000, cu, cv, 0.3)).epsilon(1e-6));
}

TEST_CASE("a cross current stronger than the glider, or a head current, makes the leg impassable") {
    TravelSettings settings;
    const UniformField cross(0.0, 0.31);
    CHECK(travel_time_segment(cross, PlanePoint{0, 0}, PlanePoint{10000, 0}, 0, 0, 0, settings).outcome ==
          LegOutcome::impassable_cross_current);
    const UniformField head(-0.35, 0.0);
    CHECK(travel_time_segment(head, PlanePoint{0, 0}, PlanePoint{10000, 0}, 0, 0, 0, settings).outcome ==
          LegOutcome::impassable_head_current);
    // The same head current helps the other way.
    CHECK(travel_time_segment(head, PlanePoint{10000, 0}, PlanePoint{0, 0}, 0, 0, 0, settings).time_s ==
          doctest::Approx(10000 / 0.65));
    // And through the Table I glider cost, impassable propagates.
    CHECK(travel_time_glider(cross, PlanePoint{0, 0}, PlanePoint{10000, 0}, DiveProfile{0, 100}, 0, settings).outcome ==
          LegOutcome::impassable_cross_current);
}

TEST_CASE("depth-varying current: the profile that stays in the favourable layer wins") {
    // Surface flows east at 0.3 m/s, reversing linearly to 0.3 m/s west at 200 m.
    const fixtures::AnalyticFlow shear = flow(fixtures::FlowKind::depth_shear, 0.3);
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0, 10, 20, 50, 100, 150, 200}, 0, 3600, 2, plane_field_of(shear));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    DiveProfileSet profiles;
    REQUIRE(profiles.build(DiveProfileParameters{}) == Status::ok);  // 9 profiles, 0-200 m
    TravelSettings settings;
    settings.speed_m_s = 0.35;
    const PlanePoint west{-60000, 0}, east{-20000, 0};  // open water between the island and the bank
    const LegTime eastward = leg_travel_time(model, west, east, profiles, 0, settings);
    REQUIRE(eastward.passable());
    CHECK(profiles[eastward.profile_index].climb_to_m == 0.0);  // (0, 50): all in the eastward layer
    CHECK(profiles[eastward.profile_index].dive_to_m == 50.0);
    const LegTime westward = leg_travel_time(model, east, west, profiles, 0, settings);
    REQUIRE(westward.passable());
    CHECK(profiles[westward.profile_index].climb_to_m == 100.0);  // (100, 200): all in the westward layer
    CHECK(profiles[westward.profile_index].dive_to_m == 200.0);
    // A profile crossing into the adverse layer is slower than one that stays out of it.
    const LegTime shallow = travel_time_glider(model, west, east, DiveProfile{0, 50}, 0, settings);
    const LegTime deep = travel_time_glider(model, west, east, DiveProfile{100, 200}, 0, settings);
    CHECK(shallow.time_s < deep.time_s);
    CHECK(eastward.time_s == shallow.time_s);

    SUBCASE("asked for the deepest profile within 25%, the planner trades a little time for amplitude") {
        TravelSettings deep_settings = settings;
        deep_settings.choice = ProfileChoice::deepest_within_margin;
        deep_settings.deep_margin_fraction = 0.25;
        const LegTime chosen = leg_travel_time(model, west, east, profiles, 0, deep_settings);
        REQUIRE(chosen.passable());
        CHECK(profiles[chosen.profile_index].amplitude_m() > 50.0);
        CHECK(chosen.time_s <= eastward.time_s * 1.25);
    }
}

TEST_CASE("dives are clipped to the seabed with the altitude margin") {
    const fixtures::AnalyticFlow shear = flow(fixtures::FlowKind::depth_shear, 0.3);
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0, 10, 20, 50, 100, 150, 200}, 0, 3600, 2, plane_field_of(shear));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    const TransverseMercator tm(48.25, -51.0, 6378137.0, 298.257223563, 1.0);
    const PlanePoint bank = tm.forward(GeoPoint{47.95, -50.4});  // centre of the 60 m bank (valid to 50 m)
    TravelSettings settings;
    settings.speed_m_s = 0.35;
    const PlanePoint a{bank.x_m - 5000, bank.y_m}, b{bank.x_m + 5000, bank.y_m};
    const PlanePoint a_open{a.x_m, 20000}, b_open{b.x_m, 20000};
    // Over the bank a 0-200 m dive stays above 45 m, in the eastward layer.
    const LegTime over_bank = travel_time_glider(model, a, b, DiveProfile{0, 200}, 0, settings);
    REQUIRE(over_bank.passable());
    const LegTime open_water = travel_time_glider(model, a_open, b_open, DiveProfile{0, 200}, 0, settings);
    REQUIRE(open_water.passable());
    CHECK(over_bank.time_s < open_water.time_s);
    // Oracle: within each of the two 5 km dives the depth goes 0 -> 200 m but
    // stops at 45 m; ground speed V + u(depth), u = 0.3 (1 - depth / 100).
    double oracle_s = 0.0;
    const double ds = 1.0;
    for (double s_m = 0.5 * ds; s_m < 10000.0; s_m += ds) {
        const double within = std::fmod(s_m, 5000.0) / 5000.0;
        const double depth = std::fmin(200.0 * within, 45.0);
        oracle_s += ds / (0.35 + 0.3 * (1 - depth / 100.0));
    }
    MESSAGE("clipped dive over the bank: " << over_bank.time_s << " s, oracle " << oracle_s << " s");
    CHECK(over_bank.time_s == doctest::Approx(oracle_s).epsilon(0.005));
    // A margin deeper than the water makes the bank not navigable.
    settings.altitude_margin_m = 60.0;
    const LegTime too_shallow = travel_time_glider(model, a, b, DiveProfile{0, 200}, 0, settings);
    CHECK(too_shallow.outcome == LegOutcome::not_navigable);
    CHECK(too_shallow.blocking_status == SampleStatus::below_seabed);
}

TEST_CASE("tidal current: the leg time follows the tide and the cost is FIFO") {
    // Tidal jet along y = 0, U = 0.2 m/s, M2, hourly steps over 48 h (the
    // 20 km leg takes about 18 h; departures span one tidal period).
    const fixtures::AnalyticFlow tide = flow(fixtures::FlowKind::tidal_jet, 0.2);
    const SyntheticTile s = make_synthetic_tile(41, 21, 1000.0, {0, 100}, 0, 3600, 49, plane_field_of(tide));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    TravelSettings settings;
    const PlanePoint a{-10000, 0}, b{10000, 0};
    const double period_s = 12.42 * 3600;

    // Oracle: dx/dt = V + U cos(2 kPi t / T) on the jet axis, fine RK4.
    const auto oracle = [&](double t0) {
        double x = 0, t = t0;
        const double dt = 5.0;
        const auto f = [&](double tt) { return 0.3 + 0.2 * std::cos(2 * kPi * tt / period_s); };
        while (x < 20000) {
            const double k1 = f(t), k2 = f(t + dt / 2), k4 = f(t + dt);
            const double dx = dt * (k1 + 4 * k2 + k4) / 6;
            if (x + dx >= 20000) return t + (20000 - x) / f(t) - t0;
            x += dx;
            t += dt;
        }
        return t - t0;
    };
    double worst_relative = 0.0, previous_arrival = -1e300, worst_fifo_violation_s = 0.0;
    for (double depart = 0; depart <= period_s; depart += 900) {
        const LegTime leg = travel_time_glider(model, a, b, DiveProfile{0, 100}, depart, settings);
        REQUIRE(leg.passable());
        CHECK_FALSE(leg.used_held_forecast);
        worst_relative = std::fmax(worst_relative, std::fabs(leg.time_s - oracle(depart)) / oracle(depart));
        const double arrival = depart + leg.time_s;
        worst_fifo_violation_s = std::fmax(worst_fifo_violation_s, previous_arrival - arrival);
        previous_arrival = arrival;
    }
    MESSAGE("worst relative error against the analytic tide: " << worst_relative
                                                                << ", worst FIFO violation " << worst_fifo_violation_s << " s");
    // Hourly linear interpolation of the M2 cosine errs by up to 6.4 mm/s
    // (dt^2/8 U w^2), quantisation by 0.98 mm/s; the midpoint integration at
    // 250 m / 900 s steps adds about 0.7% (0.1% at 100 m).
    CHECK(worst_relative < 0.015);
    // FIFO: leaving later never arrives more than 1 s earlier.
    CHECK(worst_fifo_violation_s <= 1.0);
    // With the tide (t = 0) is faster than against it (half a period later).
    CHECK(travel_time_glider(model, a, b, DiveProfile{0, 100}, 0, settings).time_s <
          travel_time_glider(model, a, b, DiveProfile{0, 100}, period_s / 2, settings).time_s);
}

TEST_CASE("a leg on land or beyond the tile is not navigable") {
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0, 100}, 0, 3600, 2,
                                                plane_field_of(flow(fixtures::FlowKind::uniform, 0.1)));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    TravelSettings settings;
    const TransverseMercator tm(48.25, -51.0, 6378137.0, 298.257223563, 1.0);
    const PlanePoint island = tm.forward(GeoPoint{48.55, -51.6});
    const LegTime land = travel_time_glider(model, PlanePoint{island.x_m - 20000, island.y_m},
                                            PlanePoint{island.x_m + 20000, island.y_m}, DiveProfile{0, 100}, 0, settings);
    CHECK(land.outcome == LegOutcome::not_navigable);
    CHECK(land.blocking_status == SampleStatus::land);
    const LegTime outside = travel_time_glider(model, PlanePoint{0, 0}, PlanePoint{300000, 0}, DiveProfile{0, 100}, 0, settings);
    CHECK(outside.outcome == LegOutcome::not_navigable);
    CHECK(outside.blocking_status == SampleStatus::outside_region);
}

namespace {

// A field as `inner` is, but saying it has seabed depths: every leg sample
// then looks the seabed up, as for a field of many levels.
class SeabedLookedUp final : public CurrentField {
public:
    explicit SeabedLookedUp(const CurrentField& inner) : inner_(inner) {}
    CurrentSample sample(double x, double y, double z, double t) const override { return inner_.sample(x, y, z, t); }
    double seabed_depth_m(double x, double y) const override { return inner_.seabed_depth_m(x, y); }
    bool varies_with_depth() const override { return inner_.varies_with_depth(); }
    bool has_seabed_depths() const override { return true; }

private:
    const CurrentField& inner_;
};

}  // namespace

TEST_CASE("a one-level tile's legs cost the same without the seabed looked up: past land, beyond the tile, in held time") {
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0}, 0, 3600, 2,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre, 0.2)));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    CHECK_FALSE(model.has_seabed_depths());
    const SeabedLookedUp looked_up(model);
    const PlanePoint island = TransverseMercator(48.25, -51.0, 6378137.0, 298.257223563, 1.0).forward(GeoPoint{48.55, -51.6});
    TravelSettings settings;
    settings.altitude_margin_m = 10.0;
    int passable = 0, land = 0, outside = 0;
    for (int k = 0; k < 400; ++k) {
        // Legs of up to 60 km from all over the tile and a little beyond it,
        // some starting after the forecast's last step.
        const double angle = 0.37 * k, length_m = 2000.0 + 150.0 * k;
        const PlanePoint anywhere{-120000.0 + 600.0 * k, -90000.0 + 449.0 * ((k * 7) % 400)};
        const PlanePoint near_island{island.x_m - length_m * std::cos(angle) / 2, island.y_m - length_m * std::sin(angle) / 2};
        const PlanePoint from = k % 4 == 0 ? near_island : anywhere;
        const PlanePoint to{from.x_m + length_m * std::cos(angle), from.y_m + length_m * std::sin(angle)};
        const double depart_s = 30.0 * k;
        const LegTime fast = travel_time_glider(model, from, to, DiveProfile{0, 100}, depart_s, settings);
        const LegTime slow = travel_time_glider(looked_up, from, to, DiveProfile{0, 100}, depart_s, settings);
        REQUIRE(fast.outcome == slow.outcome);
        CHECK(fast.blocking_status == slow.blocking_status);
        CHECK(fast.time_s == slow.time_s);
        CHECK(fast.used_held_forecast == slow.used_held_forecast);
        passable += fast.passable();
        land += fast.blocking_status == SampleStatus::land;
        outside += fast.blocking_status == SampleStatus::outside_region;
    }
    // (Each kind of leg is among them.)
    MESSAGE(passable << " passable, " << land << " past land, " << outside << " beyond the tile");
    CHECK(passable > 20);
    CHECK(land > 5);
    CHECK(outside > 5);
    // A tile of several levels has seabed depths.
    const SyntheticTile deep = make_synthetic_tile(10, 10, 2000.0, {0, 100}, 0, 3600, 2,
                                                   plane_field_of(flow(fixtures::FlowKind::uniform, 0.1)));
    CHECK(TileCurrentModel(deep.tile, InterpolationMethods{}).has_seabed_depths());
}

TEST_CASE("costing a leg over ten profiles makes no heap allocation") {
    const SyntheticTile s = make_synthetic_tile(60, 60, 2000.0, {0, 20, 50, 100, 150, 200}, 0, 3600, 6,
                                                plane_field_of(flow(fixtures::FlowKind::double_gyre, 0.3)));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    DiveProfileParameters parameters;
    parameters.climb_to_levels = 4;
    parameters.dive_to_levels = 4;
    parameters.max_climb_to_m = 150;
    DiveProfileSet profiles;
    REQUIRE(profiles.build(parameters) == Status::ok);
    CHECK(profiles.size() == 10);
    TravelSettings settings;
    const AllocationScope scope;
    double total = 0.0;
    for (int k = 0; k < 50; ++k) {
        const LegTime leg = leg_travel_time(model, PlanePoint{-20000.0 + 100 * k, 0}, PlanePoint{-18000.0 + 100 * k, 1500},
                                            profiles, 3600.0 * (k % 5), settings);
        total += leg.passable() ? leg.time_s : 0.0;
    }
    CHECK(scope.allocations() == 0);
    CHECK(total > 0.0);
}

TEST_CASE("bounded leg costing gives the unbounded answer, or over_time_limit exactly when that answer is slower") {
    // Oracle: every profile costed in full, then chosen (what leg_travel_time
    // did before it abandoned profiles early).
    const fixtures::AnalyticFlow shear = flow(fixtures::FlowKind::depth_shear, 0.3);
    const SyntheticTile s = make_synthetic_tile(110, 80, 2000.0, {0, 10, 20, 50, 100, 150, 200}, 0, 3600, 2, plane_field_of(shear));
    const TileCurrentModel model(s.tile, InterpolationMethods{});
    DiveProfileSet profiles;
    REQUIRE(profiles.build(DiveProfileParameters{}) == Status::ok);
    int kept = 0, abandoned = 0;
    for (const ProfileChoice choice : {ProfileChoice::fastest, ProfileChoice::deepest_within_margin}) {
        TravelSettings settings;
        settings.speed_m_s = 0.35;
        settings.choice = choice;
        settings.deep_margin_fraction = 0.2;
        for (int k = 0; k < 24; ++k) {
            const double angle = 2.0 * kPi * k / 24.0;
            const PlanePoint from{-40000, 0}, to{-40000 + 15000 * std::cos(angle), 15000 * std::sin(angle)};
            LegTime every[kMaxDiveProfiles];
            for (std::size_t i = 0; i < profiles.size(); ++i) {
                every[i] = travel_time_glider(model, from, to, profiles[i], 0, settings);
            }
            const LegTime oracle = choose_profile(every, profiles, settings);
            const LegTime unbounded = leg_travel_time(model, from, to, profiles, 0, settings);
            REQUIRE(unbounded.outcome == oracle.outcome);
            if (!oracle.passable()) continue;
            CHECK(unbounded.time_s == oracle.time_s);
            CHECK(unbounded.profile_index == oracle.profile_index);
            for (const double fraction : {0.5, 0.99, 1.0, 1.01, 2.0}) {
                const double limit_s = oracle.time_s * fraction;
                const LegTime bounded = leg_travel_time(model, from, to, profiles, 0, settings, limit_s);
                if (oracle.time_s <= limit_s) {
                    ++kept;
                    REQUIRE(bounded.passable());
                    CHECK(bounded.time_s == oracle.time_s);
                    CHECK(bounded.profile_index == oracle.profile_index);
                } else {
                    ++abandoned;
                    CHECK(bounded.outcome == LegOutcome::over_time_limit);
                }
            }
        }
    }
    CHECK(kept > 50);
    CHECK(abandoned > 50);
}
