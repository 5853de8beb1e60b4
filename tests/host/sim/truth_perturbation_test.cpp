// Perturbed truths (sim --perturb-truth): the spec round-trips, bad specs
// name the key, and the perturbed tile holds scale * forecast(x - d, t - shift)
// + bias + eddy on the forecast's own grid.
#include <doctest/doctest.h>

#include <cmath>

#include "common/input_error.hpp"
#include "fixture_paths.hpp"
#include "ingest/tile_file.hpp"
#include "sim/truth_perturbation.hpp"
#include "ocean/tile_current_model.hpp"

using namespace glidepath;

TEST_CASE("a truth perturbation spec round-trips and bad ones name the key") {
    const TruthPerturbation p = parse_truth_perturbation("shift_h=3;scale=1.3;bias=0.05,-0.02;displace_km=0,8;eddy=0.5,-5,0.25,20", "t");
    CHECK(p.time_shift_s == 3 * 3600.0);
    CHECK(p.displace_y_m == 8000.0);
    CHECK(p.eddy_right_m == -5000.0);
    const TruthPerturbation back = parse_truth_perturbation(p.spec(), "t");
    CHECK(back.spec() == p.spec());
    CHECK_THROWS_WITH_AS(parse_truth_perturbation("scale=-1", "--perturb-truth"), doctest::Contains("scale"), InputError);
    CHECK_THROWS_WITH_AS(parse_truth_perturbation("wobble=1", "--perturb-truth"), doctest::Contains("unknown key 'wobble'"), InputError);
    CHECK_THROWS_AS(parse_truth_perturbation("bias=0.1", "--perturb-truth"), InputError);
    CHECK_THROWS_AS(parse_truth_perturbation("", "--perturb-truth"), InputError);
}

TEST_CASE("a perturbed tile is the forecast scaled, biased and with its eddy") {
    const LoadedTile base = load_tile_file(test::fixture_tile("uniform_4km"));
    const tile::TileHeader& h = base.tile.header;
    const PlanePoint start{h.origin_x_m + 0.2 * (h.nx - 1) * h.spacing_m, 0.0}, goal{h.origin_x_m + 0.8 * (h.nx - 1) * h.spacing_m, 0.0};
    const TruthPerturbation p = parse_truth_perturbation("scale=2;bias=0.1,-0.05;eddy=0.5,0,0.2,20;shift_h=5;displace_km=3,0", "t");
    const LoadedTile truth = perturb_tile(base, p, start, goal);
    const TileCurrentModel forecast(base.tile, InterpolationMethods{}), perturbed(truth.tile, InterpolationMethods{});
    const double mid_x = 0.5 * (start.x_m + goal.x_m);
    const double t = static_cast<double>(base.tile.times_utc_s[h.nt / 2]);
    // At the eddy's radius (20 km to the right of the start-goal line, on
    // the grid): the eddy adds 0.2 m/s along x (counter-clockwise, south of centre).
    for (const PlanePoint at : {PlanePoint{mid_x + 40000.0, 40000.0}, PlanePoint{mid_x, -20000.0}}) {
        const CurrentSample f = forecast.sample(at.x_m, at.y_m, 0.0, t), g = perturbed.sample(at.x_m, at.y_m, 0.0, t);
        REQUIRE(has_current(f.status));
        REQUIRE(has_current(g.status));
        const PlanePoint eddy = eddy_velocity(p, start, goal, at);
        CHECK(g.u_m_s == doctest::Approx(2.0 * f.u_m_s + 0.1 + eddy.x_m).epsilon(0.01));
        CHECK(g.v_m_s == doctest::Approx(2.0 * f.v_m_s - 0.05 + eddy.y_m).epsilon(0.01));
    }
    const PlanePoint on_radius = eddy_velocity(p, start, goal, PlanePoint{mid_x, -20000.0});
    CHECK(std::hypot(on_radius.x_m, on_radius.y_m) == doctest::Approx(0.2));
    CHECK(on_radius.x_m > 0.0);
}
