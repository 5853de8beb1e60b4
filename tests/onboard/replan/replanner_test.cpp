#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "base/gliderdos_files.hpp"
#include "glidepath/assert.hpp"
#include "base/indexed_heap.hpp"
#include "search/region_margins.hpp"
#include "replan/replanner.hpp"
#include "onboard/synthetic_tile.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kT0 = 1704067200.0;  // 2024-01-01T00:00:00Z
const TransverseMercator kFrame(48.25, -51.0, 6378137.0, 298.257223563, 1.0);

GeoPoint geo(double x, double y) { return kFrame.inverse(PlanePoint{x, y}); }

// Targets every 30 km eastward along y = 0, planned at 0.3 m/s, the second
// with 50 000 s of slack (a plan that expected help from the current there).
std::string plan_text(const std::string& extra = "") {
    std::string text = "format glidepath-mission-plan-1\nspeed_m_s 0.3\nlattice_spacing_m 2000\nstencil_radius 2\n"
                       "max_vertices 20000\nmax_compute_s 0\n" + extra;
    for (int k = 1; k <= 3; ++k) {
        const GeoPoint g = geo(-60000.0 + 30000.0 * k, 0.0);
        char line[128];
        std::snprintf(line, sizeof line, "target %.7f %.7f %.0f\n", g.lat_deg, g.lon_deg,
                      kT0 + 30000.0 * k / 0.3 + (k >= 2 ? 50000.0 : 0.0));
        text += line;
    }
    return text;
}

std::string state_text(double t, double x, double y, double vx = 0.0, double vy = 0.0) {
    const GeoPoint g = geo(x, y);
    char text[256];
    std::snprintf(text, sizeof text, "time_utc_s %.0f\nlat_deg %.7f\nlon_deg %.7f\nm_water_vx %.3f\nm_water_vy %.3f\n", t,
                  g.lat_deg, g.lon_deg, vx, vy);
    return text;
}

struct Setup {
    MissionPlanFile plan;
    std::vector<std::uint8_t> memory;
    Replanner replanner;
    explicit Setup(const std::string& text) {
        REQUIRE(parse_mission_plan(text.data(), text.size(), plan).ok());
        memory.resize(Replanner::required_bytes(plan));
        REQUIRE(replanner.setup(memory.data(), memory.size(), plan) == Status::ok);
    }
    ReplanResult replan(const tile::Tile& t, const std::string& state) {
        SurfacingState s;
        REQUIRE(parse_surfacing_state(state.data(), state.size(), s).ok());
        return replanner.replan(t, plan, s);
    }
};

SyntheticTile still_water(double u = 0.0) {
    return make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 240,
                               [u](double, double, double, double) { return PlaneCurrent{u, 0.0, true}; });
}

}  // namespace

TEST_CASE("a replan from a fix off the planned track reaches the next target") {
    const SyntheticTile s = still_water();
    Setup setup(plan_text());
    const ReplanResult r = setup.replan(s.tile, state_text(kT0 + 20000, -45000, 8000));
    REQUIRE(r.status == ReplanStatus::planned);
    CHECK(r.target_index == 0);  // the first target, 30 km east of the start
    REQUIRE(r.waypoint_count >= 1);
    const PlanWaypoint& end = r.waypoints[r.waypoint_count - 1];
    CHECK(end.position.x_m == doctest::Approx(-30000).epsilon(1e-6));
    CHECK(std::fabs(end.position.y_m) < 1.0);
    // Straight across still water: the ideal ETA is distance / speed; as
    // flown, the glider is there when within the waypoint radius, after a
    // surfacing of 900 s every 4 h under way.
    const double distance_m = std::hypot(15000, 8000);
    CHECK(r.ideal_eta_utc_s - (kT0 + 20000) == doctest::Approx(distance_m / 0.3).epsilon(0.01));
    REQUIRE(r.eta_flown);
    const double under_way_s = (distance_m - 500.0) / 0.3;
    CHECK(r.eta_utc_s - (kT0 + 20000) == doctest::Approx(under_way_s + std::floor(under_way_s / 14400.0) * 900.0).epsilon(0.005));
}

TEST_CASE("a replan's work is bounded by the vertices its searches expand together, whatever the clock") {
    // A head current the glider measured (its DAC agrees): A*'s bound is
    // loose against it, and the search expands hundreds of vertices.
    const SyntheticTile s = still_water(-0.2);
    const std::string state = state_text(kT0 + 20000, -45000, 8000, -0.2, 0.0);
    Setup free_setup(plan_text("max_replan_expansions 0\n"));
    const ReplanResult free = free_setup.replan(s.tile, state);
    REQUIRE(free.status == ReplanStatus::planned);
    CHECK_FALSE(free.work_cut);
    REQUIRE(free.expansions > 100);
    // A bound under that: cut, the best partial route kept, and the
    // expansions never beyond the bound; the same bound gives the same cut.
    const std::string bound = "max_replan_expansions " + std::to_string(free.expansions / 3) + "\n";
    Setup cut_setup(plan_text(bound));
    const ReplanResult cut = cut_setup.replan(s.tile, state);
    CHECK(cut.work_cut);
    CHECK(cut.status == ReplanStatus::partial);
    CHECK(cut.expansions <= free.expansions / 3);
    CHECK(cut.waypoint_count >= 1);
    const ReplanResult again = cut_setup.replan(s.tile, state);
    CHECK(again.expansions == cut.expansions);
    // The default bound leaves this replan alone.
    Setup default_setup(plan_text());
    const ReplanResult by_default = default_setup.replan(s.tile, state);
    CHECK_FALSE(by_default.work_cut);
    CHECK(by_default.expansions == free.expansions);
}

TEST_CASE("a fix behind schedule skips a target that can no longer be met") {
    const SyntheticTile s = still_water();
    Setup setup(plan_text("lateness_tolerance_s 3600\n"));
    // Target 1 was due at t0 + 100000 s; from here it takes 50000 s at best.
    // Target 2 (due t0 + 250000 s) is 150000 s away: it can still be met.
    const ReplanResult late = setup.replan(s.tile, state_text(kT0 + 90000, -45000, 0));
    REQUIRE(late.status == ReplanStatus::planned);
    CHECK(late.target_index == 1);
    const ReplanResult on_time = setup.replan(s.tile, state_text(kT0 + 10000, -45000, 0));
    CHECK(on_time.target_index == 0);
    // Passed targets are skipped too: east of target 1, aim at target 2.
    const ReplanResult passed = setup.replan(s.tile, state_text(kT0 + 10000, -25000, 0));
    CHECK(passed.target_index == 1);
}

TEST_CASE("with no reachable target the replanner fails safe") {
    // A head current stronger than the glider over the whole area (and the
    // glider measured it: a DAC of still water would correct it away).
    const SyntheticTile s = still_water(-0.5);
    Setup setup(plan_text());
    const ReplanResult r = setup.replan(s.tile, state_text(kT0 + 1000, -55000, 0, -0.5));
    CHECK(r.status == ReplanStatus::no_target_left);
    CHECK(r.waypoint_count == 0);
    // A fix outside the tile is a bad request.
    CHECK(setup.replan(s.tile, state_text(kT0 + 1000, 200000, 0)).status == ReplanStatus::bad_request);
}

TEST_CASE("the measured depth-averaged current moves the plan toward the truth") {
    // The forecast says still water; the truth (and the glider's DAC) has a
    // 0.15 m/s eastward current near the fix.
    const SyntheticTile forecast = still_water();
    Setup corrected_setup(plan_text("dac_length_scale_m 40000\ndac_time_scale_s 86400\n"));
    Setup plain_setup(plan_text("dac_correction 0\n"));
    const std::string state = state_text(kT0 + 1000, -55000, 0, 0.15, 0.0);
    const ReplanResult corrected = corrected_setup.replan(forecast.tile, state);
    const ReplanResult plain = plain_setup.replan(forecast.tile, state);
    REQUIRE(corrected.status == ReplanStatus::planned);
    REQUIRE(plain.status == ReplanStatus::planned);
    CHECK(corrected.dac_delta_u_m_s == doctest::Approx(0.15).epsilon(0.02));
    // The truth's ETA for the same 25 km: 25000 / 0.45 s.
    const double truth_s = 25000 / 0.45, corrected_s = corrected.eta_utc_s - (kT0 + 1000), plain_s = plain.eta_utc_s - (kT0 + 1000);
    MESSAGE("ETA to the next target: forecast only " << plain_s << " s, corrected " << corrected_s << " s, truth " << truth_s << " s");
    CHECK(corrected_s < plain_s);
    CHECK(std::fabs(corrected_s - truth_s) < std::fabs(plain_s - truth_s));
    // The same through the dives' correction field (one dive here: its
    // residual spread with the field's scales), and with no heap.
    Setup field_setup(plan_text("dac_field 1\ndac_field_length_m 40000\ndac_field_time_s 86400\n"));
    SurfacingState parsed;
    REQUIRE(parse_surfacing_state(state.data(), state.size(), parsed).ok());
    DacHistory history;
    const AllocationScope scope;
    const ReplanResult with_field = field_setup.replanner.replan(forecast.tile, field_setup.plan, parsed, history);
    CHECK(scope.allocations() == 0);
    REQUIRE(with_field.status == ReplanStatus::planned);
    CHECK(with_field.estimate.dive_residual_count == 1);
    const double field_s = with_field.eta_utc_s - (kT0 + 1000);
    MESSAGE("with the correction field " << field_s << " s");
    CHECK(field_s < plain_s);
    CHECK(std::fabs(field_s - truth_s) < std::fabs(plain_s - truth_s));
}

TEST_CASE("replanning makes no heap allocation") {
    const SyntheticTile s = still_water(0.05);
    Setup setup(plan_text());
    SurfacingState state;
    const std::string text = state_text(kT0 + 20000, -45000, 5000, 0.1, 0.02);
    REQUIRE(parse_surfacing_state(text.data(), text.size(), state).ok());
    const AllocationScope scope;
    const ReplanResult r = setup.replanner.replan(s.tile, setup.plan, state);
    GotoWaypoint points[64];
    for (std::size_t k = 0; k < r.waypoint_count; ++k) points[k].position = kFrame.inverse(r.waypoints[k].position);
    char goto_text[8192], yo_text[2048];
    const std::size_t goto_size = format_goto_list(points, r.waypoint_count, 500, "test", goto_text, sizeof goto_text);
    const std::size_t yo_size = format_yo(r.climb_to_m, r.dive_to_m, 5, "test", yo_text, sizeof yo_text);
    CHECK(scope.allocations() == 0);
    CHECK(r.status == ReplanStatus::planned);
    CHECK(goto_size > 0);
    CHECK(yo_size > 0);
    CHECK(std::strstr(goto_text, "num_waypoints(nodim)") != nullptr);
    // The list's switching radius reads back (the replanner flies the list
    // being flown with it); a list without one reads as 0.
    CHECK(parse_goto_list_when_wpt_dist(goto_text, goto_size) == 500.0);
    const std::size_t wide_size = format_goto_list(points, r.waypoint_count, 2000, "test", goto_text, sizeof goto_text);
    CHECK(parse_goto_list_when_wpt_dist(goto_text, wide_size) == 2000.0);
    const char none[] = "behavior_name=goto_list\n<start:waypoints>\n-5300.0 5400.0\n<end:waypoints>\n";
    CHECK(parse_goto_list_when_wpt_dist(none, sizeof none - 1) == 0.0);
}

TEST_CASE("garbled state lines and mission plans are refused with the line") {
    SurfacingState s;
    const std::string missing = "time_utc_s 1\nlat_deg 48\nlon_deg -51\nm_water_vx 0\n";
    CHECK_FALSE(parse_surfacing_state(missing.data(), missing.size(), s).ok());
    const std::string garbled = "time_utc_s 1\nlat_deg 4x8\n";
    const ParseError e = parse_surfacing_state(garbled.data(), garbled.size(), s);
    CHECK(e.line == 2);
    const std::string twice = "time_utc_s 1\ntime_utc_s 2\n";
    CHECK(std::strcmp(parse_surfacing_state(twice.data(), twice.size(), s).what, "key given twice") == 0);
    const std::string out_of_range = "time_utc_s 1\nlat_deg 95\nlon_deg 0\nm_water_vx 0\nm_water_vy 0\n";
    CHECK_FALSE(parse_surfacing_state(out_of_range.data(), out_of_range.size(), s).ok());
    MissionPlanFile p;
    const std::string unknown = "format glidepath-mission-plan-1\nspeed 0.3\n";
    CHECK(parse_mission_plan(unknown.data(), unknown.size(), p).line == 2);
    const std::string no_format = "speed_m_s 0.3\n";
    CHECK_FALSE(parse_mission_plan(no_format.data(), no_format.size(), p).ok());
    const std::string no_targets = "format glidepath-mission-plan-1\n";
    CHECK_FALSE(parse_mission_plan(no_targets.data(), no_targets.size(), p).ok());
    const std::string good = plan_text();
    CHECK(parse_mission_plan(good.data(), good.size(), p).ok());
    CHECK(p.target_count == 3);
}

TEST_CASE("a mission plan's correction field keys: on by default, written, read back, bounds refused") {
    const std::string base = plan_text();
    MissionPlanFile p;
    REQUIRE(parse_mission_plan(base.data(), base.size(), p).ok());
    CHECK(p.dac_field);
    CHECK(p.dac_field_length_m == 10000.0);
    const std::string off = base + "dac_field 0\n";
    MissionPlanFile o;
    REQUIRE(parse_mission_plan(off.data(), off.size(), o).ok());
    CHECK_FALSE(o.dac_field);
    CHECK_FALSE(estimate_settings(o).dive_residuals);
    const std::string on = base + "dac_field 1\ndac_field_length_m 12000\ndac_field_time_s 86400\ndac_field_signal_m_s 0.2\n";
    REQUIRE(parse_mission_plan(on.data(), on.size(), p).ok());
    CHECK(p.dac_field);
    char text[8192];
    const std::size_t size = format_mission_plan(p, text, sizeof text);
    REQUIRE(size > 0);
    MissionPlanFile q;
    REQUIRE(parse_mission_plan(text, size, q).ok());
    CHECK(q.dac_field);
    CHECK(q.dac_field_length_m == 12000.0);
    CHECK(q.dac_field_time_s == 86400.0);
    CHECK(q.dac_field_signal_m_s == doctest::Approx(0.2));
    const ResidualFieldScales scales = residual_field_scales(q);
    CHECK(scales.length_m == 12000.0);
    CHECK(scales.noise_m_s == q.dac_noise_m_s);
    CHECK(estimate_settings(q).dive_residuals);
    for (const char* bad : {"dac_field 2\n", "dac_field_length_m 10\n", "dac_field_time_s 0\n", "dac_field_signal_m_s 5\n"}) {
        const std::string t = base + bad;
        CAPTURE(std::string(bad));
        CHECK_FALSE(parse_mission_plan(t.data(), t.size(), q).ok());
    }
}

TEST_CASE("a mission plan carries the glider's estimate errors to the replanner: written, read back, bounds refused") {
    const std::string base = plan_text();
    MissionPlanFile p;
    REQUIRE(parse_mission_plan(base.data(), base.size(), p).ok());
    CHECK(p.estimate_errors.dr_speed_error_fraction == EstimateErrors{}.dr_speed_error_fraction);  // absent: the defaults
    p.estimate_errors = EstimateErrors{0.039, 1.38, 0.04};  // modena's, measured (docs/glider-data.md)
    char text[8192];
    const std::size_t size = format_mission_plan(p, text, sizeof text);
    REQUIRE(size > 0);
    MissionPlanFile q;
    REQUIRE(parse_mission_plan(text, size, q).ok());
    CHECK(q.estimate_errors.dr_speed_error_fraction == doctest::Approx(0.039).epsilon(1e-9));
    CHECK(q.estimate_errors.compass_bias_deg == doctest::Approx(1.38).epsilon(1e-9));
    CHECK(q.estimate_errors.surface_drift_in_dac_fraction == doctest::Approx(0.04).epsilon(1e-9));
    for (const char* bad : {"compass_bias_deg 90\n", "dr_speed_error_fraction -0.1\n", "surface_drift_in_dac_fraction 2\n"}) {
        const std::string t = base + bad;
        const ParseError e = parse_mission_plan(t.data(), t.size(), q);
        CAPTURE(std::string(bad));
        CHECK_FALSE(e.ok());
    }
}

TEST_CASE("a mission plan's coastline: written and read back, counted without storage, its bad lines refused with the line") {
    const std::string base = plan_text();
    MissionPlanFile p;
    REQUIRE(parse_mission_plan(base.data(), base.size(), p).ok());
    p.coastline_clearance_m = 800;
    p.coastline_tolerance_m = 40;
    std::snprintf(p.coastline_source, sizeof p.coastline_source, "GSHHG-2.3.7-f");
    GeoPoint points[8] = {{43.9, -60.1}, {43.91, -60.0}, {43.92, -59.9}, {43.93, -59.8}, {43.94, -59.7},
                          {43.95, -59.6}, {44.0, -59.0}, {44.1, -59.1}};
    std::uint32_t starts[3] = {0, 6, 8};
    const GeoPolylines written{points, 8, starts, 2, 8, 2};
    char text[8192];
    const std::size_t size = format_mission_plan(p, text, sizeof text, &written);
    REQUIRE(size > 0);
    GeoPoint back[8];
    std::uint32_t back_starts[3];
    GeoPolylines read{back, 8, back_starts, 2};
    MissionPlanFile q;
    REQUIRE(parse_mission_plan(text, size, q, &read).ok());
    CHECK(q.coastline_clearance_m == 800);
    CHECK(q.coastline_tolerance_m == 40);
    CHECK(std::strcmp(q.coastline_source, "GSHHG-2.3.7-f") == 0);
    REQUIRE(read.line_count == 2);
    REQUIRE(read.point_count == 8);
    CHECK(back_starts[0] == 0);
    CHECK(back_starts[1] == 6);  // six points over two text lines of at most five
    CHECK(back_starts[2] == 8);
    for (int k = 0; k < 8; ++k) {
        CHECK(back[k].lat_deg == doctest::Approx(points[k].lat_deg).epsilon(1e-9));
        CHECK(back[k].lon_deg == doctest::Approx(points[k].lon_deg).epsilon(1e-9));
    }
    // Without storage the lines are only counted.
    REQUIRE(parse_mission_plan(text, size, q).ok());
    CHECK(q.coastline_points == 8);
    CHECK(q.coastline_lines == 2);
    // Too many for the storage given: refused, naming it.
    GeoPoint small[4];
    GeoPolylines too_small{small, 4, back_starts, 2};
    const ParseError full = parse_mission_plan(text, size, q, &too_small);
    CHECK(std::strcmp(full.what, "more coastline points than the replanner holds") == 0);
    // Points before a line, an odd count, a latitude beyond 90.
    const struct { const char* line; const char* what; } bad[] = {
        {"coastline 43.9 -60.1\n", "coastline points before any coastline_line"},
        {"coastline_line\ncoastline 43.9 -60.1 44.0\n", "coastline needs LAT LON pairs (numbers, |LAT| <= 90)"},
        {"coastline_line\ncoastline 93.9 -60.1\n", "coastline needs LAT LON pairs (numbers, |LAT| <= 90)"},
        {"coastline_line 3\n", "coastline_line takes no values"},
        {"restricted 48.1 -51.0\n", "restricted points before any restricted_area"},
        {"restricted_area\nrestricted 48.1 -51.0 48.2\n", "restricted needs LAT LON pairs (numbers, |LAT| <= 90)"},
        {"restricted_area x\n", "restricted_area takes no values"},
        {"restricted_area\nrestricted_area\nrestricted_area\n", "more restricted areas than the replanner holds"},
    };
    for (const auto& b : bad) {
        const std::string t = base + b.line;
        GeoPoint area_points[8];
        std::uint32_t area_starts[3];
        GeoPolylines areas{area_points, 8, area_starts, 2};
        const ParseError e = parse_mission_plan(t.data(), t.size(), q, &read, &areas);
        INFO(b.line);
        REQUIRE_FALSE(e.ok());
        CHECK(std::strcmp(e.what, b.what) == 0);
        CHECK(e.line > 1);
    }
}

namespace {

int g_recorded_asserts = 0;
void record_assert(const char*, int, const char*) { ++g_recorded_asserts; }

}  // namespace

TEST_CASE("a broken invariant is reported through the assert hook and ends the replan cleanly") {
    const SyntheticTile s = still_water(0.05);
    Setup setup(plan_text());
    const AssertHandler previous = set_assert_handler(record_assert);
    g_recorded_asserts = 0;
    const std::uint32_t failures_before = assert_failure_count();
    // A plan with no targets cannot come from the parser; built by hand it
    // is a bug in the caller, not bad input.
    setup.plan.target_count = 0;
    const ReplanResult r = setup.replan(s.tile, state_text(kT0 + 20000, -45000, 5000));
    CHECK(r.status == ReplanStatus::internal_error);
    CHECK(r.waypoint_count == 0);
    CHECK(g_recorded_asserts == 1);
    CHECK(assert_failure_count() == failures_before + 1);
    // Too many waypoints for the result's list, likewise.
    setup.plan.target_count = 3;
    setup.plan.max_waypoints = 65;
    CHECK(setup.replan(s.tile, state_text(kT0 + 20000, -45000, 5000)).status == ReplanStatus::internal_error);
    CHECK(g_recorded_asserts == 2);
    set_assert_handler(previous);
    // And with a valid plan again, the same replanner plans.
    setup.plan.max_waypoints = 8;
    CHECK(setup.replan(s.tile, state_text(kT0 + 20000, -45000, 5000)).status == ReplanStatus::planned);
}

TEST_CASE("the heap refuses a vertex beyond its range through the assert hook") {
    std::uint32_t heap_storage[4] = {}, positions[4] = {};
    const double keys[4] = {3, 1, 2, 0};
    IndexedHeap heap;
    heap.setup(heap_storage, positions, 4);
    const AssertHandler previous = set_assert_handler(record_assert);
    g_recorded_asserts = 0;
    CHECK_FALSE(heap.reset(keys, 5));  // more vertices than storage
    REQUIRE(heap.reset(keys, 3));
    CHECK(heap.push_or_decrease(2));
    CHECK_FALSE(heap.push_or_decrease(3));  // outside the reset range
    CHECK(g_recorded_asserts == 2);
    set_assert_handler(previous);
    CHECK(heap.pop() == 2);
    CHECK(heap.empty());
}

TEST_CASE("state and plan numbers are decimal, with an exponent; hexadecimal, inf and nan are refused") {
    SurfacingState state;
    const std::string decimal = "time_utc_s 1.7040672e9\nlat_deg 48.1\nlon_deg -51.3\nm_water_vx 5e-2\nm_water_vy -0.01\n";
    REQUIRE(parse_surfacing_state(decimal.data(), decimal.size(), state).ok());
    CHECK(state.time_utc_s == 1704067200.0);
    CHECK(state.water_vx_m_s == 0.05);
    for (const char* bad : {"0x6596", "inf", "nan", "1,5"}) {
        const std::string text = std::string("time_utc_s ") + bad + "\nlat_deg 48.1\nlon_deg -51.3\nm_water_vx 0\nm_water_vy 0\n";
        const ParseError error = parse_surfacing_state(text.data(), text.size(), state);
        CAPTURE(bad);
        CHECK_FALSE(error.ok());
        CHECK(error.line == 1);
    }
    MissionPlanFile plan;
    const std::string hex_plan = "format glidepath-mission-plan-1\nspeed_m_s 0x1p-2\ntarget 48 -51 1704067200\n";
    CHECK_FALSE(parse_mission_plan(hex_plan.data(), hex_plan.size(), plan).ok());
}

TEST_CASE("a fix past the forecast's end replans with its last currents held, within forecast_hold_s") {
    // Six hourly steps of a 0.1 m/s eastward current; the fix is two days later.
    const SyntheticTile s = make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 6,
                                                [](double, double, double, double) { return PlaneCurrent{0.1, 0.0, true}; });
    const double now = kT0 + 2 * 86400.0;
    Setup setup(plan_text("lateness_tolerance_s 1e7\nforecast_hold_s 864000\n"));
    const ReplanResult held = setup.replan(s.tile, state_text(now, -45000, 0, 0.1, 0.0));
    REQUIRE(held.status == ReplanStatus::planned);
    CHECK(held.target_index == 0);
    // Held, the current still helps: 15 km at 0.3 + 0.1 m/s.
    CHECK(held.ideal_eta_utc_s - now == doctest::Approx(15000.0 / 0.4).epsilon(0.02));
    CHECK(held.eta_flown);
    // No hold (the default): no departure inside the usable forecast (the
    // binary refuses such a tile as stale).
    Setup short_hold(plan_text("lateness_tolerance_s 1e7\n"));  // the default: no hold
    CHECK(short_hold.replan(s.tile, state_text(now, -45000, 0, 0.1, 0.0)).status == ReplanStatus::bad_request);
}

TEST_CASE("with commanded_waypoints, the goto points are displaced so that the glider's own steering meets the route") {
    // 0.1 m/s north everywhere, but the glider's last DAC says no current,
    // and it surfaces only once a day: for the dive to its target it steers
    // and dead-reckons without the current and would be set north of it.
    // Commanded points south of the route compensate, and the flight
    // predicted through them arrives sooner.
    const SyntheticTile s = make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 240,
                                                [](double, double, double, double) { return PlaneCurrent{0.0, 0.1, true}; });
    const std::string state = state_text(kT0 + 20000, -45000, 0, 0.0, 0.0);
    Setup route_points(plan_text("dac_correction 0\nsurface_interval_s 86400\n"));
    const ReplanResult plain = route_points.replan(s.tile, state);
    Setup displaced(plan_text("dac_correction 0\nsurface_interval_s 86400\ncommanded_waypoints 1\n"));
    const ReplanResult moved = displaced.replan(s.tile, state);
    REQUIRE(plain.eta_flown);
    REQUIRE(moved.eta_flown);
    CHECK(plain.displaced_count == 0);
    for (std::size_t k = 0; k < plain.waypoint_count; ++k) {
        CHECK(plain.commanded[k].x_m == plain.waypoints[k].position.x_m);
        CHECK(plain.commanded[k].y_m == plain.waypoints[k].position.y_m);
    }
    REQUIRE(moved.displaced_count > 0);
    MESSAGE("ETA with the route's points " << (plain.eta_utc_s - kT0) << " s, with commanded points " << (moved.eta_utc_s - kT0)
                                           << " s; last commanded point y " << moved.commanded[moved.waypoint_count - 1].y_m << " m");
    CHECK(moved.eta_utc_s < plain.eta_utc_s);
    bool south = false;
    for (std::size_t k = 0; k < moved.waypoint_count; ++k) south = south || moved.commanded[k].y_m < moved.waypoints[k].position.y_m - 100.0;
    CHECK(south);  // against the current the estimate leaves out
}

namespace {

// A band of southward current (v_m_s < 0) faster than the glider, centred
// on x = 20 km, half_width_m either side; still water elsewhere.
SyntheticTile southward_band(double v_m_s, double half_width_m) {
    return make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 240,
                               [=](double x, double, double, double) {
                                   return PlaneCurrent{0.0, std::fabs(x - 20000.0) < half_width_m ? v_m_s : 0.0, true};
                               });
}

// One target, in the band's middle at y = 0, with time to spare.
std::string band_plan_text() {
    const GeoPoint g = geo(20000.0, 0.0);
    char target[128];
    std::snprintf(target, sizeof target, "target %.7f %.7f %.0f\n", g.lat_deg, g.lon_deg, kT0 + 400000.0);
    return std::string("format glidepath-mission-plan-1\nspeed_m_s 0.3\nlattice_spacing_m 2000\nstencil_radius 2\n"
                       "max_vertices 20000\nmax_compute_s 0\n") + target;
}

}  // namespace

TEST_CASE("a target in a current faster than the glider is approached from upstream when no route flies") {
    // 0.45 m/s south in a band 8 km wide; the glider comes from still water
    // 50 km west with a DAC of nothing. Its estimate lags the band, so on
    // the search's route and on the target alone it is set past the target
    // and cannot stem the current back: neither arrives. Via the point
    // kUpstreamLeadS upstream of the target it does (from this far, only
    // with a lead of 6 h: the glider crosses 4 km of the band first).
    const SyntheticTile s = southward_band(-0.45, 4000.0);
    Setup setup(band_plan_text());
    const ReplanResult r = setup.replan(s.tile, state_text(kT0, -30000, 0));
    REQUIRE(r.status == ReplanStatus::planned);
    CHECK(r.eta_flown);
    REQUIRE(r.waypoint_count == 2);
    const double v_m_s = -230.0 / 512.0;  // -0.45 as the tile quantises it
    bool upstream = false;
    for (const double lead_s : kUpstreamLeadS) {
        upstream = upstream || (std::fabs(r.commanded[0].x_m - 20000.0) < 1.0 && std::fabs(r.commanded[0].y_m + lead_s * v_m_s) < 1.0);
    }
    MESSAGE("aim " << r.commanded[0].x_m << ", " << r.commanded[0].y_m << " m passed within " << r.list_when_wpt_dist_m << " m; ETA " << (r.eta_utc_s - kT0) / 3600.0
                   << " h, ideal " << (r.ideal_eta_utc_s - kT0) / 3600.0 << " h");
    CHECK(upstream);  // straight up the current from the target
    CHECK(r.commanded[0].y_m > 4.0 * 3600.0 * -v_m_s + 1.0);  // beyond the shorter leads
    CHECK(r.commanded[1].x_m == doctest::Approx(20000.0).epsilon(1e-6));
    CHECK(std::fabs(r.commanded[1].y_m) < 1.0);
    CHECK(r.eta_utc_s > r.ideal_eta_utc_s);  // the glider's own steering, not the search's ideal
}

TEST_CASE("where nothing is flown to the target, the list being flown is kept") {
    // The band 16 km wide: no route, no single point and no upstream
    // approach arrives with the glider's own steering.
    const SyntheticTile s = southward_band(-0.45, 8000.0);
    Setup setup(band_plan_text());
    const std::string state = state_text(kT0, -5000, 0);
    const ReplanResult fresh = setup.replan(s.tile, state);
    REQUIRE(fresh.status == ReplanStatus::planned);  // no list given: the ideal route, and its ETA says so
    CHECK_FALSE(fresh.eta_flown);
    CHECK(fresh.eta_utc_s == fresh.ideal_eta_utc_s);
    // Given the list being flown (the target itself), the glider keeps it:
    // a new list would only be another guess, and its Iridium call is saved.
    SurfacingState surfacing;
    REQUIRE(parse_surfacing_state(state.data(), state.size(), surfacing).ok());
    const PlanePoint flying[] = {{20000.0, 0.0}};
    const CurrentGotoList current{flying, 1, 0.0, 100.0, 0.0};
    DacHistory history;
    const ReplanResult kept = setup.replanner.replan(s.tile, setup.plan, surfacing, history, &current);
    CHECK(kept.status == ReplanStatus::kept);
    CHECK_FALSE(kept.eta_flown);
}

TEST_CASE("a route no clearly earlier than the list being flown does not replace it") {
    // Still water: the straight line to the first target is the route; the
    // same line as the current list flies as soon.
    const SyntheticTile s = still_water();
    Setup setup(plan_text());
    const std::string state = state_text(kT0, -45000, 0);
    SurfacingState surfacing;
    REQUIRE(parse_surfacing_state(state.data(), state.size(), surfacing).ok());
    const PlanePoint flying[] = {{-30000.0, 0.0}};
    const CurrentGotoList current{flying, 1, 0.0, 100.0, 0.0};
    DacHistory history;
    const ReplanResult r = setup.replanner.replan(s.tile, setup.plan, surfacing, history, &current);
    CHECK(r.status == ReplanStatus::kept);
    CHECK(r.eta_flown);
    CHECK(r.kept_eta_utc_s > 0.0);
    CHECK(r.eta_utc_s == r.kept_eta_utc_s);
    // A list that goes round by a point not yet passed (the target is
    // further from the fix than from it) is replaced: 25 km against 15.
    const PlanePoint detour[] = {{-40000.0, 10000.0}, {-30000.0, 0.0}};
    const CurrentGotoList roundabout{detour, 2, 0.0, 100.0, 0.0};
    DacHistory history2;
    const ReplanResult replaced = setup.replanner.replan(s.tile, setup.plan, surfacing, history2, &roundabout);
    CHECK(replaced.status == ReplanStatus::planned);
    CHECK(replaced.eta_utc_s < replaced.kept_eta_utc_s);
}

TEST_CASE("where the last target is impassable within the plan's margin, the area is grown before giving up") {
    // Still water with a wall of land 4 km thick across the way to the last
    // target (x = 30 km), reaching 12 km either side of the track. The plan's
    // 4 km margin holds no way round; grown (grown_region_margin: 4x the
    // margin, here 16 km) it does.
    const SyntheticTile s = make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 240,
                                                [](double x, double y, double, double) {
                                                    const bool wall = std::fabs(x - 20000.0) <= 2000.0 && std::fabs(y) <= 12000.0;
                                                    return PlaneCurrent{0.0, 0.0, !wall};
                                                });
    Setup setup(plan_text("region_margin_m 4000\n"));
    const ReplanResult r = setup.replan(s.tile, state_text(kT0 + 100000, 8000, 0));
    REQUIRE(r.status == ReplanStatus::planned);
    CHECK(r.target_index == 2);
    CHECK(r.region_margin_m == doctest::Approx(grown_region_margin(4000.0, 22000.0, 0)));
    CHECK(r.region_margin_m == doctest::Approx(16000.0));
    CHECK(r.eta_flown);
    double widest_m = 0.0;
    for (std::size_t k = 0; k < r.waypoint_count; ++k) widest_m = std::fmax(widest_m, std::fabs(r.waypoints[k].position.y_m));
    CHECK(widest_m > 12000.0);  // round the end of the wall
    const PlanWaypoint& end = r.waypoints[r.waypoint_count - 1];
    CHECK(end.position.x_m == doctest::Approx(30000).epsilon(1e-6));
    // A wall across the whole tile: nothing is reached, however grown.
    const SyntheticTile closed = make_synthetic_tile(90, 50, 2000.0, {0, 50, 100, 200}, static_cast<std::int64_t>(kT0), 3600, 240,
                                                     [](double x, double, double, double) {
                                                         return PlaneCurrent{0.0, 0.0, std::fabs(x - 20000.0) > 2000.0};
                                                     });
    CHECK(setup.replan(closed.tile, state_text(kT0 + 100000, 8000, 0)).status == ReplanStatus::no_target_left);
}

namespace {

// Seven 5-hour dives along y = 0 from x0_m, 500 m each: held a day. Their
// eastward DACs: older_dac_m_s, the last two newest_dac_m_s (0.05 then
// 0.25 m/s westward: a current come lately, which the estimate's bias
// does not take up whole).
DacHistory held_dives(double x0_m, double older_dac_m_s = -0.2, double newest_dac_m_s = -0.2) {
    DacHistory history;
    constexpr double kDiveS = 5.0 * 3600.0;
    for (int k = 0; k < 7; ++k) {
        DiveRecord d;
        d.start_utc_s = kT0 + k * kDiveS;
        d.end_utc_s = d.start_utc_s + kDiveS - 900.0;
        const GeoPoint a = geo(x0_m + 500.0 * k, 0.0), b = geo(x0_m + 500.0 * (k + 1), 0.0);
        d.start_lat_deg = a.lat_deg, d.start_lon_deg = a.lon_deg, d.end_lat_deg = b.lat_deg, d.end_lon_deg = b.lon_deg;
        d.dac_east_m_s = k >= 5 ? newest_dac_m_s : older_dac_m_s;
        d.track_known = true;
        history.add(d, 24);
    }
    return history;
}

SurfacingState parsed(const std::string& text) {
    SurfacingState s;
    REQUIRE(parse_surfacing_state(text.data(), text.size(), s).ok());
    return s;
}

}  // namespace

TEST_CASE("held for a day short of a subordinate target, a replan so set goes on to the next one; by default it only says so") {
    const SyntheticTile forecast = still_water();
    Setup setup(plan_text("held_response 1\n"));
    const SurfacingState s = parsed(state_text(kT0 + 7 * 5.0 * 3600.0, -54500.0, 0.0, -0.2, 0.0));
    DacHistory history = held_dives(-58000.0);
    const ReplanResult r = setup.replanner.replan(forecast.tile, setup.plan, s, history);
    REQUIRE(r.progress.known);
    CHECK(r.progress.held);
    // Back to the newest fix a day old: dive 3's start (t0 + 10 h, 25 h back), at -57 km.
    CHECK(r.progress.window_s == doctest::Approx(25.0 * 3600.0));
    CHECK(r.progress.progress_m == doctest::Approx(2500.0).epsilon(0.01));
    CHECK(r.held_action == HeldAction::next_target);
    // (The first target, due at t0 + 100 000 s, can no longer be met: the
    // second is the one held short of; the third the next.)
    CHECK(r.target_index == 2);
    CHECK(r.status == ReplanStatus::planned);
    CHECK(r.eta_flown);
    // The same surfacing with no history: no watch, the first target.
    DacHistory fresh;
    const ReplanResult unheld = setup.replanner.replan(forecast.tile, setup.plan, s, fresh);
    CHECK_FALSE(unheld.progress.known);
    CHECK(unheld.held_action == HeldAction::none);
    CHECK(unheld.target_index == 1);
    // By default the hold is only watched and said: the usual replan.
    Setup by_default(plan_text());
    DacHistory default_history = held_dives(-58000.0);
    const ReplanResult usual = by_default.replanner.replan(forecast.tile, by_default.plan, s, default_history);
    CHECK(usual.progress.held);
    CHECK(usual.held_action == HeldAction::not_asked);
    CHECK(usual.target_index == 1);
}

TEST_CASE("held for a day short of the last target, a replan set to trust the DACs routes with them along the way") {
    const SyntheticTile forecast = still_water();
    // The same hold 60 km on: the last target (x = 30 km) is the one left.
    const SurfacingState s = parsed(state_text(kT0 + 7 * 5.0 * 3600.0, 5500.0, 0.0, -0.25, 0.0));
    Setup trusting(plan_text("held_response 2\n"));
    DacHistory history = held_dives(2000.0, -0.05, -0.25);
    const ReplanResult held = trusting.replanner.replan(forecast.tile, trusting.plan, s, history);
    CHECK(held.progress.held);
    REQUIRE(held.held_action == HeldAction::trusted_dacs);
    CHECK(held.target_index == 2);
    CHECK(held.eta_flown);
    // Set only to go on to the next target, with none left: the usual replan stands, and says so.
    Setup plain(plan_text("held_response 1\n"));
    DacHistory plain_history = held_dives(2000.0, -0.05, -0.25);
    const ReplanResult usual = plain.replanner.replan(forecast.tile, plain.plan, s, plain_history);
    CHECK(usual.progress.held);
    CHECK(usual.held_action == HeldAction::nothing_better);
    REQUIRE(usual.eta_flown);
    // Trusted along the way, the head current is predicted to last.
    MESSAGE("ETA to the last target, 24.5 km on: trusting the DACs " << (held.eta_utc_s - s.time_utc_s) / 3600.0
                                                                  << " h, as usual " << (usual.eta_utc_s - s.time_utc_s) / 3600.0 << " h");
    CHECK(held.eta_utc_s > usual.eta_utc_s + 6 * 3600.0);
}

TEST_CASE("where nothing is flown to the target but the watch finds the glider held, the new route replaces the list") {
    // The band of the test above, 16 km wide: nothing the glider's own
    // steering flies arrives. Seven dives of 5 h in the still water west of
    // it made 500 m each toward the target: held. The list being flown has
    // not got the glider nearer in a day, so the new route is the better
    // guess, and is sent.
    const SyntheticTile s = southward_band(-0.45, 8000.0);
    Setup setup(band_plan_text());
    DacHistory history = held_dives(-8500.0, 0.0, 0.0);
    constexpr double kDiveS = 5.0 * 3600.0;
    const SurfacingState surfacing = parsed(state_text(kT0 + 7 * kDiveS, -5000.0, 0.0));
    const PlanePoint flying[] = {{20000.0, 0.0}};
    const CurrentGotoList current{flying, 1, 0.0, 100.0, 0.0};
    const ReplanResult r = setup.replanner.replan(s.tile, setup.plan, surfacing, history, &current);
    REQUIRE(r.progress.known);
    CHECK(r.progress.held);
    CHECK(r.status == ReplanStatus::planned);
    CHECK_FALSE(r.eta_flown);
    CHECK(r.waypoint_count >= 1);
    CHECK(r.eta_utc_s == r.ideal_eta_utc_s);
    // The same surfacing with no history, so not known to be held: kept.
    DacHistory fresh;
    const ReplanResult unwatched = setup.replanner.replan(s.tile, setup.plan, surfacing, fresh, &current);
    CHECK_FALSE(unwatched.progress.known);
    CHECK(unwatched.status == ReplanStatus::kept);
}
