// The closed-loop study's verdict: its counts and medians from known rows,
// and a real pair's recorded (d) read from the study file.
#include "study/closed_loop_summary.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"
#include "study/study_spec.hpp"

using namespace glidepath;

namespace {

StudyRow sim_row(std::optional<double> a, std::optional<double> b, std::optional<double> c, std::optional<double> d) {
    StudyRow row;
    row.id = "s";
    row.command = "sim";
    row.status = "done";
    row.a_s = a;
    row.b_s = b;
    row.c_s = c;
    row.d_s = d;
    return row;
}

}  // namespace

TEST_CASE("closed-loop summary: arrivals where (d) arrives, days held, and (c) against the recorded (d)") {
    std::vector<StudyRow> rows;
    rows.push_back(sim_row(120.0, 110.0, 100.0, 100.0));         // (c) = (d)
    rows.push_back(sim_row(std::nullopt, 200.0, std::nullopt, 150.0));  // (c) misses where (d) arrives
    rows.back().c_longest_held_s = 2.0 * 86400.0;                 // held two days
    rows.push_back(sim_row(300.0, std::nullopt, 240.0, std::nullopt));  // (d) does not arrive
    rows[0].recorded_d_s = 80.0;   // (c) / recorded = 1.25
    rows[1].recorded_d_s = 150.0;  // not arrived: infinity
    rows[2].recorded_d_s = 240.0;  // 1.0
    StudyRow plan_row;
    plan_row.command = "plan";
    plan_row.status = "done";
    rows.push_back(plan_row);  // plan rows are not counted

    const ClosedLoopSummary s = summarise_closed_loop(rows);
    CHECK(s.cases == 3);
    CHECK(s.d_arrived == 2);
    CHECK(s.c_arrived_where_d == 1);
    CHECK(s.held_over_a_day_where_d == 1);
    REQUIRE(s.c_over_recorded_d.size() == 3);
    CHECK(s.c_over_recorded_d[0] == doctest::Approx(1.25));
    CHECK(std::isinf(s.c_over_recorded_d[1]));
    CHECK(s.median_c_over_recorded_d == doctest::Approx(1.25));  // of 1.0, 1.25, infinity

    const std::string md = closed_loop_markdown(s, rows);
    CHECK(md.find("| (c) arrives in >= 95% of the cases where (d) arrives | 1 of 2 | missed |") != std::string::npos);
    CHECK(md.find("| no case held over a day where (d) arrives | 1 held | missed |") != std::string::npos);
    CHECK(md.find("| real pairs: median (c) / (d as recorded) <= 1.15 | 1.250 over 3 cases ((c) arrives in 2) | missed |") !=
          std::string::npos);
    CHECK(md.find("| 0.002 | 48 |") != std::string::npos);  // the second case's recorded (d) in days, held in hours

    // Half not arrived: the median is not arrived, and so missed.
    rows[2].c_s = std::nullopt;
    const ClosedLoopSummary worse = summarise_closed_loop(rows);
    CHECK(std::isinf(worse.median_c_over_recorded_d));
    CHECK(closed_loop_markdown(worse, rows).find("| real pairs: median (c) / (d as recorded) <= 1.15 | not arrived over 3 cases") !=
          std::string::npos);

    // No recorded (d): no real-pair line.
    for (StudyRow& row : rows) row.recorded_d_s.reset();
    CHECK(closed_loop_markdown(summarise_closed_loop(rows), rows).find("real pairs") == std::string::npos);
}

TEST_CASE("closed-loop study file: a pair's recorded_d_days, and a bad one named") {
    const test::TemporaryFolder folder;
    for (const char* name : {"truth.tile", "forecast.tile", "mission.toml"}) std::ofstream(folder.path(name)) << "x";
    const auto study = [&](const std::string& recorded) {
        std::ofstream(folder.path("study.toml")) << "[study]\nkind = \"closed_loop\"\n[[closed_loop]]\nname = \"real\"\n"
                                                    "truth = \"truth.tile\"\nforecast = \"forecast.tile\"\n"
                                                    "mission = \"mission.toml\"\n"
                                                 << recorded;
        return read_study_file(folder.path("study.toml"));
    };
    const StudySpec spec = study("recorded_d_days = 14.5\n");
    REQUIRE(spec.pairs.size() == 1);
    REQUIRE(spec.pairs[0].recorded_d_s);
    CHECK(*spec.pairs[0].recorded_d_s == doctest::Approx(14.5 * 86400.0));
    CHECK_FALSE(study("").pairs[0].recorded_d_s);
    try {
        (void)study("recorded_d_days = -1\n");
        FAIL("a negative recorded (d) was accepted");
    } catch (const InputError& error) {
        CHECK(std::string(error.what()).find("recorded_d_days' must be a positive number of days") != std::string::npos);
    }
}
