#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "onboard/analytic_plane_fields.hpp"
#include "replan/commanded_displacement.hpp"
#include "flight/dive_profiles.hpp"
#include "search/planner.hpp"
#include "search/planning_space.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Still water over 100 x 100 km, land where x > 30 km.
struct Space {
    Space() : memory(PlanningSpace::required_bytes(4 * 40000)) {
        REQUIRE(space.setup(memory.data(), memory.size(), 4 * 40000) == Status::ok);
        profiles.set_single(DiveProfile{0, 100});
        PlanRequest r;
        r.start = PlanePoint{-40000.0, 0.0};
        r.goal = PlanePoint{20000.0, 0.0};
        r.region_min = PlanePoint{-50000.0, -50000.0};
        r.region_max = PlanePoint{50000.0, 50000.0};
        r.lattice_spacing_m = 2000.0;
        r.stencil_radius = 2;
        r.min_dive_depth_m = 10.0;
        r.profiles = &profiles;
        r.travel.speed_m_s = 0.3;
        REQUIRE(space.build(field, r) == SpaceStatus::ready);
    }
    PlaneFunctionField field{uniform_flow(0.0, 0.0), [](double x, double) { return x < 30000.0; }};
    DiveProfileSet profiles;
    std::vector<std::uint8_t> memory;
    PlanningSpace space;
};

}  // namespace

TEST_CASE("a displacement step moves each commanded point by half its miss, against it") {
    const Space s;
    const PlanePoint planned[] = {{-20000.0, 0.0}, {0.0, 0.0}, {20000.0, 0.0}};
    // The glider switched past each 1 km north of it (the current its
    // estimate left out), and past the second 400 m east as well.
    const PlanePoint passed_at[] = {{-20000.0, 1000.0}, {400.0, 1000.0}, {20000.0, 1000.0}};
    PlanePoint commanded[] = {planned[0], planned[1], planned[2]};
    const DisplacementStep step = displace_step(s.space, planned, passed_at, 3, true, commanded);
    CHECK(step.moved);
    CHECK_FALSE(step.done());
    CHECK(step.worst_miss_m == doctest::Approx(std::hypot(400.0, 1000.0)));
    CHECK(commanded[0].x_m == doctest::Approx(-20000.0));
    CHECK(commanded[0].y_m == doctest::Approx(-500.0));  // south: against the set
    CHECK(commanded[1].x_m == doctest::Approx(-200.0));
    CHECK(commanded[1].y_m == doctest::Approx(-500.0));
    // A second step with the same misses adds to the displacement.
    (void)displace_step(s.space, planned, passed_at, 3, true, commanded);
    CHECK(commanded[0].y_m == doctest::Approx(-1000.0));
}

TEST_CASE("a displacement step is done when every miss is under the converged distance") {
    const Space s;
    const PlanePoint planned[] = {{0.0, 0.0}};
    const PlanePoint passed_at[] = {{0.0, 0.5 * kDisplacementConvergedM}};
    PlanePoint commanded[] = {planned[0]};
    CHECK(displace_step(s.space, planned, passed_at, 1, true, commanded).done());
}

TEST_CASE("a displacement step never moves a point further than the largest displacement") {
    const Space s;
    const PlanePoint planned[] = {{0.0, 0.0}};
    const PlanePoint passed_at[] = {{0.0, 3.0 * kMaxDisplacementM}};
    PlanePoint commanded[] = {{0.0, -0.9 * kMaxDisplacementM}};
    (void)displace_step(s.space, planned, passed_at, 1, true, commanded);
    CHECK(commanded[0].x_m == doctest::Approx(0.0));
    CHECK(commanded[0].y_m == doctest::Approx(-kMaxDisplacementM));
}

TEST_CASE("a displacement step does not move a point across land, nor past one the glider never reached") {
    const Space s;
    // The third point's miss would move it onto the land east of 30 km.
    const PlanePoint planned[] = {{-20000.0, 0.0}, {0.0, 0.0}, {29000.0, 0.0}};
    const PlanePoint miss_west[] = {{-20000.0, 0.0}, {0.0, 0.0}, {25000.0, 0.0}};
    PlanePoint commanded[] = {planned[0], planned[1], planned[2]};
    const DisplacementStep blocked = displace_step(s.space, planned, miss_west, 3, true, commanded);
    CHECK(blocked.worst_miss_m == doctest::Approx(4000.0));
    CHECK_FALSE(blocked.moved);
    CHECK(commanded[2].x_m == 29000.0);
    // Never switched past the second: a flight that did not arrive ends the
    // step there (no miss to correct beyond it); one that arrived (at the
    // goal before its reckoning got there) skips it.
    const PlanePoint short_of[] = {{-20000.0, 1000.0}, {kNaN, kNaN}, {29000.0, 1000.0}};
    PlanePoint ended[] = {planned[0], planned[1], planned[2]};
    (void)displace_step(s.space, planned, short_of, 3, false, ended);
    CHECK(ended[0].y_m == doctest::Approx(-500.0));
    CHECK(ended[2].y_m == 0.0);
    PlanePoint arrived[] = {planned[0], planned[1], planned[2]};
    (void)displace_step(s.space, planned, short_of, 3, true, arrived);
    CHECK(arrived[1].y_m == 0.0);
    CHECK(arrived[2].y_m == doctest::Approx(-500.0));
}
