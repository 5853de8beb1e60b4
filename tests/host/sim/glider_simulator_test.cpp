#include <doctest/doctest.h>

#include <cmath>

#include "sim/glider_simulator.hpp"
#include "onboard/analytic_plane_fields.hpp"

using namespace glidepath;
using namespace glidepath::test;

TEST_CASE("without current correction the glider drifts as the current says") {
    const PlaneFunctionField field(uniform_flow(0.0, 0.1));  // 0.1 m/s north
    GliderModel model;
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
    GliderModel model;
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
    REQUIRE(uncorrected.arrived);
    MESSAGE("arrival with correction " << out.arrival_utc_s << " s (track " << out.ground_track_m << " m), without "
                                       << uncorrected.arrival_utc_s << " s (track " << uncorrected.ground_track_m << " m)");
    CHECK(out.arrival_utc_s < uncorrected.arrival_utc_s);
    double max_offset = 0.0;
    for (const TrackPoint& p : out.track) max_offset = std::fmax(max_offset, std::fabs(p.y_m));
    // The first dive drifts (no estimate yet); afterwards the offset only shrinks toward the waypoint.
    CHECK(max_offset < 1.5 * 0.12 * (4 * 3600 + 900));
    CHECK(std::hypot(out.track.back().x_m - goal.x_m, out.track.back().y_m - goal.y_m) <= model.goal_radius_m + 10);
    // Crabbing at V = 0.3 against 0.12 across: ground speed sqrt(0.09 - 0.0144) = 0.275 m/s.
    CHECK(out.arrival_utc_s < 60000 / 0.25);
}
