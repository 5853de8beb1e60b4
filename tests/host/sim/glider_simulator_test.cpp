#include <doctest/doctest.h>

#include <cmath>

#include "glidepath/units.hpp"
#include "flight/glider_flight.hpp"
#include "sim/glider_simulator.hpp"
#include "onboard/analytic_plane_fields.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

// A glider whose DAC is the exact dive average (no estimate errors).
GliderModel exact_glider() {
    GliderModel model;
    model.dr_speed_error_fraction = 0.0;
    model.compass_bias_deg = 0.0;
    model.surface_drift_in_dac_fraction = 0.0;
    return model;
}

}  // namespace

TEST_CASE("without current correction the glider drifts as the current says") {
    const PlaneFunctionField field(uniform_flow(0.0, 0.1));  // 0.1 m/s north
    GliderModel model = exact_glider();
    model.current_correction = false;
    const std::vector<GotoPlan> lists = {GotoPlan{{PlanePoint{500000, 0}}, 0, 100}};  // far east
    const SimulationOutcome out = simulate_glider(field, model, PlanePoint{0, 0}, 0.0, PlanePoint{500000, 0}, lists,
                                                  nullptr, 4 * 3600.0 - 60);
    REQUIRE_FALSE(out.track.empty());
    const TrackPoint& last = out.track.back();
    // Four hours of 0.1 m/s north: 1.44 km, less the little the far waypoint's bearing turns it back.
    CHECK(last.y_m == doctest::Approx(0.1 * last.t_utc_s).epsilon(0.05));
    CHECK(last.x_m == doctest::Approx(0.3 * last.t_utc_s).epsilon(0.01));
}

TEST_CASE("with current correction the track converges on the waypoint") {
    const PlaneFunctionField field(uniform_flow(0.0, 0.12));
    GliderModel model = exact_glider();
    const PlanePoint goal{60000, 0};
    const std::vector<GotoPlan> lists = {GotoPlan{{goal}, 0, 100}};
    const SimulationOutcome out = simulate_glider(field, model, PlanePoint{0, 0}, 0.0, goal, lists, nullptr, 5 * 86400.0);
    REQUIRE(out.arrived);
    CHECK(out.surfacings >= 3);
    // After the first surfacing the estimate equals the true DAC...
    REQUIRE(out.surfacing_log.size() >= 2);
    CHECK(out.surfacing_log[0].dac_v_m_s == doctest::Approx(0.12).epsilon(0.01));
    CHECK(std::fabs(out.surfacing_log[0].dac_u_m_s) < 0.005);
    // ...and with it the glider crabs: it arrives sooner, and along a
    // straighter track, than a glider that only points at the waypoint.
    GliderModel pointing = model;
    pointing.current_correction = false;
    const SimulationOutcome uncorrected = simulate_glider(field, pointing, PlanePoint{0, 0}, 0.0, goal, lists, nullptr, 5 * 86400.0);
    MESSAGE("arrival with correction " << out.arrival_utc_s << " s (track " << out.ground_track_m << " m); without: "
                                       << (uncorrected.arrived ? "arrived" : uncorrected.stop_reason) << " at "
                                       << uncorrected.arrival_utc_s << " s (track " << uncorrected.ground_track_m << " m)");
    // Without correction its dead reckoning leaves the cross current out:
    // it thinks it is at the goal while the current has set it north, and
    // from there on each surfacing's drift undoes each short approach
    // (switching by dead reckoning within the radius, short of the goal).
    if (uncorrected.arrived) {
        CHECK(out.arrival_utc_s < uncorrected.arrival_utc_s);
    } else {
        CHECK(uncorrected.surfacings > 2 * out.surfacings);
        CHECK(std::hypot(uncorrected.track.back().x_m - goal.x_m, uncorrected.track.back().y_m - goal.y_m) <
              model.waypoint_radius_m + 0.12 * (model.surface_drift_s + model.waypoint_radius_m / 0.18));
    }
    double max_offset = 0.0;
    for (const TrackPoint& p : out.track) max_offset = std::fmax(max_offset, std::fabs(p.y_m));
    // The first dive drifts (no estimate yet); afterwards the offset only shrinks toward the waypoint.
    CHECK(max_offset < 1.5 * 0.12 * (4 * 3600 + 900));
    // (the track keeps a point a minute: the last is up to a minute short of arrival)
    CHECK(std::hypot(out.track.back().x_m - goal.x_m, out.track.back().y_m - goal.y_m) <= model.goal_radius_m + 0.3 * 60);
    // Crabbing at V = 0.3 against 0.12 across: ground speed sqrt(0.09 - 0.0144) = 0.275 m/s.
    CHECK(out.arrival_utc_s < 60000 / 0.25);
}

TEST_CASE("an along-track current stronger than the glider carries it to the waypoint at V + c") {
    // 0.5 m/s east, a 0.3 m/s glider bound 100 km east: the old aim point
    // (waypoint - DAC * distance / V) lay behind it and it steered west.
    const PlaneFunctionField field(uniform_flow(0.5, 0.0));
    GliderModel model = exact_glider();
    const PlanePoint goal{100000, 0};
    const std::vector<GotoPlan> lists = {GotoPlan{{goal}, 0, 100}};
    const SimulationOutcome out = simulate_glider(field, model, PlanePoint{0, 0}, 0.0, goal, lists, nullptr, 5 * 86400.0);
    REQUIRE(out.arrived);
    std::size_t heading_east = 0;
    for (const TrackPoint& p : out.track) heading_east += (std::fabs(p.heading_deg - 90.0) < 1.0) ? 1 : 0;
    CHECK(heading_east == out.track.size());  // compass 90: due east, the whole way
    // Time under way (the surfacings drift at the same 0.5 m/s but add no V).
    const double surface_s = static_cast<double>(out.surfacings) * model.surface_drift_s;
    const double under_way_s = out.arrival_utc_s - surface_s;
    const double made_good_under_way_m = (100000.0 - model.goal_radius_m) - 0.5 * surface_s;
    CHECK(made_good_under_way_m / under_way_s == doctest::Approx(0.8).epsilon(0.01));
}

TEST_CASE("the current triangle holds the bearing against a cross current weaker than the glider") {
    const double speed = 0.3;
    for (double cross : {-0.25, -0.1, 0.0, 0.15, 0.29}) {
        for (double along : {-0.2, 0.0, 0.4}) {
            // Bearing 30 degrees left of x; the current split along/across it.
            const double b = 30.0 * kDegToRad;
            const PlanePoint bearing{std::cos(b), std::sin(b)}, normal{-std::sin(b), std::cos(b)};
            const PlanePoint current{along * bearing.x_m + cross * normal.x_m, along * bearing.y_m + cross * normal.y_m};
            const PlanePoint h = steering_heading(PlanePoint{50000 * bearing.x_m, 50000 * bearing.y_m}, speed, current);
            CAPTURE(cross);
            CAPTURE(along);
            CHECK(std::hypot(h.x_m, h.y_m) == doctest::Approx(1.0));
            const double gx = speed * h.x_m + current.x_m, gy = speed * h.y_m + current.y_m;
            CHECK(std::fabs(gx * normal.x_m + gy * normal.y_m) < 1e-12);  // no cross-track ground velocity
            CHECK(gx * bearing.x_m + gy * bearing.y_m ==
                  doctest::Approx(along + std::sqrt(speed * speed - cross * cross)));
        }
    }
    // Stronger than the glider across the track: it heads at right angles to
    // the current, toward the target's side, and is carried.
    const PlanePoint h = steering_heading(PlanePoint{10000, 0}, speed, PlanePoint{0.0, 0.6});
    CHECK(h.x_m == doctest::Approx(1.0));
    CHECK(h.y_m == doctest::Approx(0.0));
    const PlanePoint oblique = steering_heading(PlanePoint{10000, 10000}, speed, PlanePoint{0.6, -0.6});
    CHECK(oblique.x_m == doctest::Approx(std::sqrt(0.5)));
    CHECK(oblique.y_m == doctest::Approx(std::sqrt(0.5)));
}

TEST_CASE("the DAC estimate carries the stated speed, compass and surface-drift errors") {
    // Still water: every bit of the DAC is error.
    const PlaneFunctionField still(uniform_flow(0.0, 0.0));
    GliderModel model;  // the default errors: 5% speed, 2 degrees, 20% of the drift
    model.surface_drift_s = 0.0;
    const std::vector<GotoPlan> lists = {GotoPlan{{PlanePoint{500000, 0}}, 0, 100}};  // far east
    const SimulationOutcome out = simulate_glider(still, model, PlanePoint{0, 0}, 0.0, PlanePoint{500000, 0}, lists,
                                                  nullptr, model.surface_interval_s + 600);
    REQUIRE_FALSE(out.surfacing_log.empty());
    // Dead reckoning at 1.05 V east, truly V at 2 degrees left of it.
    const double v = model.speed_m_s, bias = model.compass_bias_deg * kDegToRad;
    CHECK(out.surfacing_log[0].dac_u_m_s == doctest::Approx(v * std::cos(bias) - 1.05 * v).epsilon(0.02));
    CHECK(out.surfacing_log[0].dac_v_m_s == doctest::Approx(v * std::sin(bias)).epsilon(0.05));
    // Drift at the surface: a fifth of 900 s at 0.1 m/s north counted over
    // the four-hour dive adds 18 m / 14400 s to the northward DAC.
    const PlaneFunctionField north(uniform_flow(0.0, 0.1));
    GliderModel drifting = exact_glider();
    drifting.surface_drift_in_dac_fraction = 0.2;
    const SimulationOutcome drifted = simulate_glider(north, drifting, PlanePoint{0, 0}, 0.0, PlanePoint{500000, 0}, lists,
                                                      nullptr, drifting.surface_interval_s + 600);
    REQUIRE_FALSE(drifted.surfacing_log.empty());
    CHECK(drifted.surfacing_log[0].dac_v_m_s ==
          doctest::Approx(0.1 + 0.1 * 0.2 * drifting.surface_drift_s / drifting.surface_interval_s).epsilon(0.002));
}

TEST_CASE("the vehicle model and the harness, two implementations of one rule, fly the same with the same estimate errors") {
    // A time-periodic double gyre 200 x 100 km, 0.25 m/s, and a list of
    // waypoints across it: the glider's estimate lags a current that turns.
    const PlaneFunctionField field(double_gyre_flow(0.25, 0.0, 0.0, 100000.0, 0.25, 12.42 * 3600.0));
    const std::vector<PlanePoint> points = {{40000, 30000}, {90000, 60000}, {140000, 40000}, {180000, 70000}};
    const PlanePoint start{10000, 10000}, goal = points.back();
    const std::vector<GotoPlan> lists = {GotoPlan{points, 0.0, 100.0}};
    const FlightList flight_list{points.data(), points.size(), 0.0, 100.0};
    for (const bool with_errors : {false, true}) {
        for (const bool correction : {true, false}) {
            CAPTURE(with_errors);
            CAPTURE(correction);
            GliderModel harness = with_errors ? GliderModel{} : exact_glider();
            harness.current_correction = correction;
            VehicleModel model;
            model.speed_m_s = harness.speed_m_s;
            model.vertical_speed_m_s = harness.vertical_speed_m_s;
            model.surface_interval_s = harness.surface_interval_s;
            model.surface_time_s = harness.surface_drift_s;
            model.waypoint_radius_m = harness.waypoint_radius_m;
            model.step_s = harness.dt_s;
            model.current_correction = correction;
            model.dr_speed_error_fraction = harness.dr_speed_error_fraction;
            model.compass_bias_rad = harness.compass_bias_deg * kDegToRad;
            model.surface_drift_in_dac_fraction = harness.surface_drift_in_dac_fraction;
            const SimulationOutcome flown = simulate_glider(field, harness, start, 0.0, goal, lists, nullptr, 20 * 86400.0);
            const FlightPrediction predicted = predict_flight(field, model, start, 0.0, goal, &flight_list, 1, 20 * 86400.0);
            // Both arrive or both do not (off, it may hover short of the goal, as a real one can).
            REQUIRE(flown.arrived == predicted.arrived());
            if (!flown.arrived) {
                CHECK(flown.surfacings == doctest::Approx(static_cast<double>(predicted.surfacings)).epsilon(0.02));
                continue;
            }
            MESSAGE("errors " << with_errors << ", correction " << correction << ": harness " << flown.arrival_utc_s
                              << " s, vehicle model " << predicted.arrival_utc_s << " s, " << flown.surfacings << " / "
                              << predicted.surfacings << " surfacings");
            CHECK(predicted.arrival_utc_s == doctest::Approx(flown.arrival_utc_s).epsilon(0.005));
            CHECK(predicted.surfacings == flown.surfacings);
        }
    }
}

TEST_CASE("the harness's glider navigates by dead reckoning: it switches where it thinks the waypoint is") {
    // 0.1 m/s north across a 20 km leg east, correction off, one long dive:
    // it points east from where it believes it is (the current left out),
    // ends the list after 19.5 km through the water, and is then c T north.
    const PlaneFunctionField field(uniform_flow(0.0, 0.1));
    const std::vector<PlanePoint> points = {{20000, 0}};
    GliderModel harness = exact_glider();
    harness.current_correction = false;
    harness.surface_interval_s = 86400.0;
    const SimulationOutcome flown = simulate_glider(field, harness, PlanePoint{0, 0}, 0.0, PlanePoint{60000, 0},
                                                    {GotoPlan{points, 0.0, 100.0}}, nullptr, 86400.0);
    REQUIRE_FALSE(flown.surfacing_log.empty());
    const double through_water_s = (20000.0 - harness.waypoint_radius_m) / harness.speed_m_s;
    CHECK(flown.surfacing_log[0].t_utc_s == doctest::Approx(through_water_s).epsilon(0.002));
    CHECK(flown.surfacing_log[0].x_m == doctest::Approx(20000.0 - harness.waypoint_radius_m).epsilon(0.002));
    CHECK(flown.surfacing_log[0].y_m == doctest::Approx(0.1 * through_water_s).epsilon(0.002));
}

TEST_CASE("the harness's lists switch at their own list_when_wpt_dist, as the vehicle model's do") {
    // The vehicle model's case (glider_flight_test): 0.4 m/s east sweeps the
    // glider past a waypoint 6 km away in its first dive. With the mission's
    // 500 m both implementations circle; with the list's 2 km both pass on
    // and arrive, at the same time to the step.
    const PlaneFunctionField field(uniform_flow(0.4, 0.0));
    const std::vector<PlanePoint> points = {{6000, 1500}, {40000, 8000}};
    const PlanePoint goal = points[1];
    const GliderModel harness = exact_glider();
    const SimulationOutcome narrow =
        simulate_glider(field, harness, PlanePoint{0, 0}, 0.0, goal, {GotoPlan{points, 0.0, 100.0}}, nullptr, 10 * 86400.0);
    CHECK_FALSE(narrow.arrived);
    const SimulationOutcome wide = simulate_glider(field, harness, PlanePoint{0, 0}, 0.0, goal,
                                                   {GotoPlan{points, 0.0, 100.0, 2000.0}}, nullptr, 10 * 86400.0);
    REQUIRE(wide.arrived);
    VehicleModel model;
    model.waypoint_radius_m = harness.waypoint_radius_m;
    const FlightList list{points.data(), points.size(), 0.0, 100.0, 2000.0};
    const FlightPrediction predicted = predict_flight(field, model, PlanePoint{0, 0}, 0.0, goal, &list, 1, 10 * 86400.0);
    REQUIRE(predicted.arrived());
    CHECK(predicted.arrival_utc_s == doctest::Approx(wide.arrival_utc_s).epsilon(1e-9));
}
