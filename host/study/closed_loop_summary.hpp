// The closed-loop study's verdict on the onboard replanner, from the four
// scenarios of every case ((a) straight line, (b) the plan flown, (c) the
// plan with onboard replanning, (d) the truth's plan): the counts and ratios
// the replanner is judged by (docs/studies.md), and the table written as
// DIR/closed_loop.md.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "study/study_results.hpp"

namespace glidepath {

struct ClosedLoopSummary {
    std::size_t cases = 0;                   // sim cases with a result
    std::size_t c_arrived = 0;               // (c) arrived
    std::size_t c_within_b_2pct = 0;         // c <= 1.02 b (b not arrived counts as met when c arrived)
    std::size_t c_earlier_than_b = 0;        // c < b
    std::size_t gap_cases = 0;               // a >= 1.02 d: a gap for replanning to recover
    double median_gap_recovered = 0.0;       // median over those of (a - c) / (a - d)
    std::size_t d_within_best_2pct = 0;      // d <= 1.02 min(a, b, c)
    std::vector<double> c_over_b, c_over_a, d_over_c;  // every case where both arrived
    std::vector<double> gap_recovered;       // per gap case
    std::size_t d_arrived = 0;               // (d) arrived
    std::size_t c_arrived_where_d = 0;       // (c) arrived where (d) did
    std::size_t held_over_a_day_where_d = 0; // (c) held over 24 h where (d) arrived
    // Real pairs (a recorded (d)): (c) / recorded (d), infinity where (c)
    // did not arrive, and its median (infinity when half did not arrive).
    std::vector<double> c_over_recorded_d;
    double median_c_over_recorded_d = 0.0;
};

ClosedLoopSummary summarise_closed_loop(const std::vector<StudyRow>& rows);

// Markdown: the targets met and missed, then one row per case.
std::string closed_loop_markdown(const ClosedLoopSummary& summary, const std::vector<StudyRow>& rows);

// The median of `values` (0 when empty).
double median_of(std::vector<double> values);

}  // namespace glidepath
