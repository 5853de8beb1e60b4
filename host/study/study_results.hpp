// Collecting a study (`glidepath study collect DIR`, and after every run):
// one row per case from its plan.json or sim.json, written as
// results.csv and results.json, a plot (results.svg) a pilot reads at a
// glance, and for ensemble studies with cross-evaluation the robust choice:
// every plan (made with one member) flown by the vehicle model through
// every member, and for each mission the departure and plan whose
// percentile arrival across members is earliest, its goto and yo files
// copied to choice/ (choice/MISSION/ when the study has several missions).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/study_engine.hpp"

namespace glidepath {

struct StudyRow {
    std::string id, command, member, departure;  // departure: ISO 8601, or the mission's
    std::string mission;                         // the mission file's name
    double speed_m_s = 0.0;
    std::string status;  // done, failed (exit code and log), not run
    std::string log;     // the case's log file
    // plan cases
    std::optional<double> travel_time_s, ideal_travel_time_s, path_length_m;
    bool flight_arrived = false;
    // sim cases: the four scenarios' travel times (nullopt: did not arrive)
    std::optional<double> a_s, b_s, c_s, d_s;
    double c_longest_held_s = 0.0, c_max_replan_s = 0.0;  // closed loop: (c)'s (sim.json)
    std::optional<double> recorded_d_s;  // closed loop: the pair's (d) as committed (real pairs)
    // cross-evaluation: this plan flown through every member (nullopt: not arrived)
    std::vector<std::optional<double>> flown_through_members_s;
    std::optional<double> flown_percentile_s;
    double compute_s = 0.0;  // timing: differs between runs
};

struct RobustChoice {
    std::string mission;  // the mission file's name
    std::string dir;      // where its files were copied: DIR/choice, or DIR/choice/MISSION with several
    std::string case_id, departure, member;
    double percentile = 90.0;
    double percentile_travel_time_s = 0.0;
};

struct StudyResults {
    std::vector<StudyRow> rows;
    std::vector<RobustChoice> choices;  // one per mission
    std::size_t done = 0, failed = 0, not_run = 0;
    std::vector<std::string> unreadable_members;  // left out of the cross-evaluation, with why
};

// Reads every case's result, cross-evaluates when the study asks, writes
// results.csv, results.json, results.svg and choice/; returns the rows.
StudyResults collect_study(const StudyFolder& folder);

// The failed cases, one line each with their log (for the terminal).
std::string failed_cases_text(const StudyResults& results);

}  // namespace glidepath
