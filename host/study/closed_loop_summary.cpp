#include "study/closed_loop_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace glidepath {

double median_of(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

ClosedLoopSummary summarise_closed_loop(const std::vector<StudyRow>& rows) {
    ClosedLoopSummary s;
    for (const StudyRow& row : rows) {
        if (row.command != "sim" || row.status != "done") continue;
        ++s.cases;
        if (row.c_s) ++s.c_arrived;
        if (row.c_s && (!row.b_s || *row.c_s <= 1.02 * *row.b_s)) ++s.c_within_b_2pct;
        if (row.c_s && (!row.b_s || *row.c_s < *row.b_s)) ++s.c_earlier_than_b;
        if (row.c_s && row.b_s) s.c_over_b.push_back(*row.c_s / *row.b_s);
        if (row.c_s && row.a_s) s.c_over_a.push_back(*row.c_s / *row.a_s);
        if (row.c_s && row.d_s) s.d_over_c.push_back(*row.d_s / *row.c_s);
        if (row.a_s && row.d_s && *row.a_s >= 1.02 * *row.d_s) {
            ++s.gap_cases;
            // (c) not arriving recovers nothing (and less: counted as 0 would hide it).
            s.gap_recovered.push_back(row.c_s ? (*row.a_s - *row.c_s) / (*row.a_s - *row.d_s) : -1.0);
        }
        if (row.d_s) {
            ++s.d_arrived;
            if (row.c_s) ++s.c_arrived_where_d;
            if (row.c_longest_held_s > 86400.0) ++s.held_over_a_day_where_d;
        }
        if (row.recorded_d_s) {
            s.c_over_recorded_d.push_back(row.c_s ? *row.c_s / *row.recorded_d_s : std::numeric_limits<double>::infinity());
        }
        if (row.d_s) {
            double best = *row.d_s;
            for (const auto& t : {row.a_s, row.b_s, row.c_s}) {
                if (t) best = std::min(best, *t);
            }
            if (*row.d_s <= 1.02 * best) ++s.d_within_best_2pct;
        }
    }
    s.median_gap_recovered = median_of(s.gap_recovered);
    s.median_c_over_recorded_d = median_of(s.c_over_recorded_d);
    return s;
}

namespace {

std::string days(const std::optional<double>& seconds) {
    if (!seconds) return "not arrived";
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", *seconds / 86400.0);
    return text;
}

std::string ratio(const std::optional<double>& top, const std::optional<double>& under) {
    if (!top || !under) return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", *top / *under);
    return text;
}

std::string hours(double seconds) {
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", seconds / 3600.0);
    return text;
}

}  // namespace

std::string closed_loop_markdown(const ClosedLoopSummary& s, const std::vector<StudyRow>& rows) {
    std::string out = "# Closed-loop study\n\n";
    char line[512];
    const auto verdict = [](bool met) { return met ? "met" : "missed"; };
    std::snprintf(line, sizeof line,
                  "| target | figure | |\n|---|---|---|\n"
                  "| (c) arrives in every case | %zu of %zu | %s |\n"
                  "| (c) <= (b) + 2%% in every case | %zu of %zu | %s |\n"
                  "| (c) earlier than (b) in at least 80%% | %zu of %zu (%.0f%%) | %s |\n"
                  "| median (a - c) / (a - d) >= 0.7 where a >= 1.02 d | %.2f over %zu cases | %s |\n"
                  "| (d) <= best of (a), (b), (c) + 2%% | %zu of %zu | %s |\n",
                  s.c_arrived, s.cases, verdict(s.c_arrived == s.cases), s.c_within_b_2pct, s.cases,
                  verdict(s.c_within_b_2pct == s.cases), s.c_earlier_than_b, s.cases,
                  s.cases ? 100.0 * s.c_earlier_than_b / s.cases : 0.0, verdict(s.c_earlier_than_b >= 0.8 * s.cases),
                  s.median_gap_recovered, s.gap_cases, verdict(s.gap_cases == 0 || s.median_gap_recovered >= 0.7),
                  s.d_within_best_2pct, s.cases, verdict(s.d_within_best_2pct == s.cases));
    out += line;
    std::snprintf(line, sizeof line,
                  "| (c) arrives in >= 95%% of the cases where (d) arrives | %zu of %zu | %s |\n"
                  "| no case held over a day where (d) arrives | %zu held | %s |\n",
                  s.c_arrived_where_d, s.d_arrived, verdict(s.c_arrived_where_d >= 0.95 * s.d_arrived),
                  s.held_over_a_day_where_d, verdict(s.held_over_a_day_where_d == 0));
    out += line;
    if (!s.c_over_recorded_d.empty()) {
        const std::size_t arrived = static_cast<std::size_t>(std::count_if(
            s.c_over_recorded_d.begin(), s.c_over_recorded_d.end(), [](double r) { return std::isfinite(r); }));
        char median[32] = "not arrived";
        if (std::isfinite(s.median_c_over_recorded_d)) std::snprintf(median, sizeof median, "%.3f", s.median_c_over_recorded_d);
        std::snprintf(line, sizeof line,
                      "| real pairs: median (c) / (d as recorded) <= 1.15 | %s over %zu cases ((c) arrives in %zu) | %s |\n",
                      median, s.c_over_recorded_d.size(), arrived, verdict(s.median_c_over_recorded_d <= 1.15));
        out += line;
    }
    out += "\n";
    std::snprintf(line, sizeof line, "Medians: (c)/(b) %.3f, (c)/(a) %.3f, (d)/(c) %.3f.\n\n", median_of(s.c_over_b),
                  median_of(s.c_over_a), median_of(s.d_over_c));
    out += line;
    out += "| case | pair | (a) d | (b) d | (c) d | (d) d | (c)/(b) | (c)/(a) | (d)/(c) | (d) recorded d | (c) held h |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const StudyRow& row : rows) {
        if (row.command != "sim") continue;
        out += "| " + row.id + " | " + row.member + " | " + days(row.a_s) + " | " + days(row.b_s) + " | " + days(row.c_s) +
               " | " + days(row.d_s) + " | " + ratio(row.c_s, row.b_s) + " | " + ratio(row.c_s, row.a_s) + " | " +
               ratio(row.d_s, row.c_s) + " | " + (row.recorded_d_s ? days(row.recorded_d_s) : "-") + " | " +
               hours(row.c_longest_held_s) + " |\n";
    }
    return out;
}

}  // namespace glidepath
