// The vehicle model (onboard/glider_flight): dead reckoning underwater, the
// flights with estimate errors, and which flight is the better one.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "flight/glider_flight.hpp"
#include "onboard/analytic_plane_fields.hpp"

using namespace glidepath;
using namespace glidepath::test;

TEST_CASE("underwater the vehicle model navigates by dead reckoning: it switches where it thinks the waypoint is") {
    // 0.1 m/s north across a 20 km leg east, correction off, one long dive:
    // it points east from where it believes it is (the current left out),
    // switches after 19.5 km through the water, and is then c T north of it.
    const PlaneFunctionField field(uniform_flow(0.0, 0.1));
    const PlanePoint points[] = {{20000, 0}};
    const FlightList list{points, 1, 0.0, 100.0};
    VehicleModel model;
    model.current_correction = false;
    model.surface_interval_s = 86400.0;
    double passed_s = 0.0;
    PlanePoint passed_at;
    (void)predict_flight(field, model, PlanePoint{0, 0}, 0.0, PlanePoint{60000, 0}, &list, 1, 86400.0, &passed_s, &passed_at);
    const double through_water_s = (20000.0 - model.waypoint_radius_m) / model.speed_m_s;
    CHECK(passed_s == doctest::Approx(through_water_s).epsilon(0.002));
    CHECK(passed_at.x_m == doctest::Approx(20000.0 - model.waypoint_radius_m).epsilon(0.002));
    CHECK(passed_at.y_m == doctest::Approx(0.1 * through_water_s).epsilon(0.002));
    // With correction on and the current as its estimate, its dead reckoning
    // is exact: it crabs, and passes where it thinks it does.
    model.current_correction = true;
    model.initial_estimate_m_s = PlanePoint{0.0, 0.1};
    (void)predict_flight(field, model, PlanePoint{0, 0}, 0.0, PlanePoint{60000, 0}, &list, 1, 86400.0, &passed_s, &passed_at);
    CHECK(std::fabs(passed_at.y_m) < 1.0);
    CHECK(passed_at.x_m == doctest::Approx(20000.0 - model.waypoint_radius_m).epsilon(0.002));
}

TEST_CASE("estimate errors: none changes nothing, and a speed error sets the glider off along its heading") {
    const PlaneFunctionField field(uniform_flow(0.05, 0.1));
    const PlanePoint points[] = {{30000, 10000}, {60000, 0}};
    const FlightList list{points, 2, 0.0, 100.0};
    const VehicleModel model;
    const FlightPrediction exact = predict_flight(field, model, PlanePoint{0, 0}, 0.0, points[1], &list, 1, 10 * 86400.0);
    REQUIRE(exact.arrived());
    const FlightSpread none = predict_flight_spread(field, model, EstimateErrors{0.0, 0.0, 0.0}, PlanePoint{0, 0}, 0.0,
                                                    points[1], &list, 1, 10 * 86400.0);
    CHECK(none.exact.arrival_utc_s == exact.arrival_utc_s);
    CHECK(none.error_flights_arrived == 2);
    CHECK(none.error_arrival_utc_s[0] == exact.arrival_utc_s);
    CHECK(none.latest_arrival_utc_s == exact.arrival_utc_s);
    // Believing itself 5% faster, it thinks it has arrived 5% early and
    // needs another approach; 5% slower, it overshoots in its reckoning.
    const FlightSpread spread = predict_flight_spread(field, model, EstimateErrors{0.05, 0.0, 0.0}, PlanePoint{0, 0}, 0.0,
                                                      points[1], &list, 1, 10 * 86400.0);
    REQUIRE(spread.arrives_robustly());
    CHECK(spread.error_arrival_utc_s[0] != exact.arrival_utc_s);
    CHECK(spread.latest_arrival_utc_s >= exact.arrival_utc_s);
    CHECK(spread.latest_arrival_utc_s == std::fmax(spread.error_arrival_utc_s[0], spread.error_arrival_utc_s[1]));
}

TEST_CASE("the better flight: arriving, then arriving with the errors, then the sooner latest arrival beyond a margin") {
    const auto flight = [](bool arrived, double exact_s, std::size_t error_arrived, double latest_s) {
        FlightSpread s;
        s.exact.end = arrived ? FlightEnd::arrived : FlightEnd::out_of_time;
        s.exact.arrival_utc_s = exact_s;
        s.error_flights_arrived = error_arrived;
        s.latest_arrival_utc_s = latest_s;
        return s;
    };
    CHECK(flies_better(flight(true, 900, 0, 900), flight(false, 0, 0, 0)));
    CHECK_FALSE(flies_better(flight(false, 0, 2, 0), flight(true, 900, 0, 900)));
    CHECK(flies_better(flight(true, 1000, 2, 1100), flight(true, 900, 1, 950)));  // robust beats faster
    CHECK(flies_better(flight(true, 1000, 2, 1100), flight(true, 900, 2, 1200)));  // the sooner latest arrival
    CHECK(flies_better(flight(true, 900, 2, 1100), flight(true, 1000, 2, 1100)));  // then the sooner exact one
    // With a margin the incumbent (second) stays unless clearly beaten.
    CHECK_FALSE(flies_better(flight(true, 900, 2, 1100), flight(true, 1000, 2, 1150), 100.0));
    CHECK(flies_better(flight(true, 900, 2, 1000), flight(true, 1000, 2, 1150), 100.0));
}

TEST_CASE("a list that switches wider passes on from a waypoint the current swept it past, where the mission's radius circles") {
    // 0.4 m/s east, faster than the glider. The first dive, with no
    // estimate yet, heads at a waypoint 6 km away; the current carries the
    // glider past it before its dead reckoning gets within 500 m, and from
    // downstream it cannot steer back. Switching within 2 km, its dead
    // reckoning passes the point in that dive and it goes on to the goal.
    const PlaneFunctionField field(uniform_flow(0.4, 0.0));
    const PlanePoint points[] = {{6000, 1500}, {40000, 8000}};
    const PlanePoint goal = points[1];
    VehicleModel model;  // 500 m radius, 4 h dives, correction on
    FlightList list{points, 2, 0.0, 100.0};
    const FlightPrediction narrow = predict_flight(field, model, PlanePoint{0, 0}, 0.0, goal, &list, 1, 10 * 86400.0);
    CHECK_FALSE(narrow.arrived());
    list.waypoint_radius_m = 2000.0;
    double passed_s[2] = {0.0, 0.0};
    const FlightPrediction wide = predict_flight(field, model, PlanePoint{0, 0}, 0.0, goal, &list, 1, 10 * 86400.0, passed_s);
    REQUIRE(wide.arrived());
    // Its dead reckoning came within 2 km of the point in the first dive.
    CHECK(passed_s[0] < model.surface_interval_s);
    CHECK(passed_s[0] == doctest::Approx((std::hypot(6000.0, 1500.0) - 2000.0) / model.speed_m_s).epsilon(0.01));
    // The goal is still reached within the vehicle's own radius, or twice it
    // where its dead reckoning ends the list there.
    CHECK(wide.arrival_utc_s < 2 * 86400.0);
}

TEST_CASE("a goal radius of its own: a subordinate target counts as passed within the list's radius") {
    // 0.02 m/s north across a 20 km leg east, correction off, one long
    // dive: its dead reckoning ends the list 2 km short (the list's radius)
    // while it truly is 1.2 km north of its track, 2.3 km from the target.
    // Within twice the vehicle's 500 m that is no arrival; within twice a
    // 2 km goal radius it is.
    const PlaneFunctionField field(uniform_flow(0.0, 0.02));
    const PlanePoint target{20000, 0};
    const FlightList list{&target, 1, 0.0, 100.0, 2000.0};
    VehicleModel model;
    model.current_correction = false;
    model.surface_interval_s = 86400.0;
    const double reckoned_s = (20000.0 - 2000.0) / model.speed_m_s;
    const FlightPrediction strict = predict_flight(field, model, PlanePoint{0, 0}, 0.0, target, &list, 1, reckoned_s + 600.0);
    CHECK_FALSE(strict.arrived());
    model.goal_radius_m = 2000.0;
    const FlightPrediction loose = predict_flight(field, model, PlanePoint{0, 0}, 0.0, target, &list, 1, reckoned_s + 600.0);
    REQUIRE(loose.arrived());
    CHECK(loose.arrival_utc_s == doctest::Approx(reckoned_s).epsilon(0.002));
}

TEST_CASE("the watch on progress: a flight against a current it cannot beat ends held after the window, others as before") {
    // 0.35 m/s west against a 0.3 m/s glider heading east: it loses ground.
    const PlaneFunctionField against(uniform_flow(-0.35, 0.0));
    const PlanePoint points[] = {{40000, 0}};
    const FlightList list{points, 1, 0.0, 100.0};
    VehicleModel model;
    model.held_window_s = 2.0 * 86400.0;
    const FlightPrediction held = predict_flight(against, model, PlanePoint{0, 0}, 0.0, PlanePoint{40000, 0}, &list, 1, 30 * 86400.0);
    CHECK(held.end == FlightEnd::held);
    CHECK(std::string(flight_end_name(held.end)) == "held");
    // Ended at the first check after the window (a step or a surfacing late),
    // not at the 30-day limit.
    CHECK(held.under_way_s < 2.0 * 86400.0 + 3600.0);
    model.held_window_s = 0.0;
    CHECK(predict_flight(against, model, PlanePoint{0, 0}, 0.0, PlanePoint{40000, 0}, &list, 1, 30 * 86400.0).end ==
          FlightEnd::out_of_time);
    // Slow but steady (0.25 m/s against, 5 cm/s made good: more than a tenth
    // of 0.3 m/s) is not held, and arrives when it did without the watch.
    const PlaneFunctionField slow(uniform_flow(-0.25, 0.0));
    const FlightPrediction unwatched = predict_flight(slow, model, PlanePoint{0, 0}, 0.0, PlanePoint{40000, 0}, &list, 1, 30 * 86400.0);
    model.held_window_s = 2.0 * 86400.0;
    const FlightPrediction watched = predict_flight(slow, model, PlanePoint{0, 0}, 0.0, PlanePoint{40000, 0}, &list, 1, 30 * 86400.0);
    REQUIRE(unwatched.arrived());
    CHECK(watched.arrived());
    CHECK(watched.arrival_utc_s == unwatched.arrival_utc_s);
    // Just under the threshold: 0.28 m/s against makes good 2 cm/s under
    // water and loses ground at each surfacing, less than a tenth of 0.3 m/s.
    const PlaneFunctionField nearly(uniform_flow(-0.28, 0.0));
    CHECK(predict_flight(nearly, model, PlanePoint{0, 0}, 0.0, PlanePoint{40000, 0}, &list, 1, 30 * 86400.0).end ==
          FlightEnd::held);
}
