// A study: many independent plan or sim runs expanded from one TOML file
// (`glidepath study STUDY.toml`), as ensemble departure studies and the
// closed-loop robustness study need. This file reads the study and expands
// it into cases; study_engine runs them (locally or as a Slurm job array)
// and study_results collects them.
//
//   [study]
//   kind = "ensemble"            # or "closed_loop"
//   mission = "mission.toml"     # start, goal, glider; paths relative to this file
//   # or missions = ["a.toml", "b.toml"]: every case for each
//   [forecasts]                  # ensemble: the members, one file each,
//   members = ["m01.tile", "m02.tile"]
//   file = "ensemble.nc"         # and/or members along a file's CF realization
//   realizations = [0, 1, 2]     # dimension
//   [[closed_loop]]              # closed_loop: truth/forecast pairs
//   name = "tide 3 h late"
//   truth = "truth.tile"         # or leave out: the forecast, perturbed by
//   forecast = "forecast.tile"
//   perturb = "shift_h=3"        # (optional, sim/truth_perturbation.hpp)
//   mission = "a.toml"           # optional: fly this pair for this mission only
//   recorded_d_days = 14.2       # optional: (d) as committed; (c) is judged against it
//   [[closed_loop_family]]       # closed_loop: `seeds` pairs drawn from a family
//   name = "jet"
//   family = "displaced"         # displaced (km), scaled (factor), tide_shift (h),
//                                # eddy (m/s), bias (m/s)
//   magnitude = [5.0, 15.0]      # drawn uniformly; direction or sign at random
//   seeds = 3
//   forecast = "jet.tile"        # and optional truth, mission as above
//   [departures]                 # optional: else the mission's departure
//   from = "2024-01-01T00:00:00Z"
//   to = "2024-01-02T00:00:00Z"
//   step_hours = 6
//   [speeds]                     # optional: else the mission's speed
//   values_m_s = [0.25, 0.3]
//   [cross_evaluation]           # ensemble: fly each plan through every member
//   enabled = true
//   percentile = 90
//   [slurm]
//   cases_per_task = 8
//   cpus_per_task = 1
//   time_limit = "01:00:00"
//   partition = ""               # the cluster's default when empty
//   memory_mb = 2000
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace glidepath {

enum class StudyKind { ensemble, closed_loop };
const char* study_kind_name(StudyKind kind);

struct ClosedLoopPair {
    std::string name, truth, forecast;  // paths absolute (resolved against the study file)
    std::string perturbation;           // the truth is perturbed by this spec (empty: as it is)
    std::string mission;                // fly for this mission only (empty: every mission)
    // The truth's own plan (d) as recorded when the case was committed: the
    // real pairs' (c)/(d) is judged against it, so that a later change to the
    // host planner cannot move the ratio (docs/studies.md).
    std::optional<double> recorded_d_s;
};

// The perturbation spec drawn for seed `seed` of a family (above):
// deterministic in (name, family, magnitude range, seed).
std::string family_perturbation(const std::string& name, const std::string& family, double magnitude_lo,
                                double magnitude_hi, int seed, double eddy_radius_km);

struct SlurmSettings {
    int cases_per_task = 8;
    int cpus_per_task = 1;
    int memory_mb = 2000;
    std::string time_limit = "01:00:00";
    std::string partition;  // empty: the cluster's default
};

struct StudySpec {
    std::string path;  // the study file
    StudyKind kind = StudyKind::ensemble;
    std::vector<std::string> missions;     // absolute, at least one
    std::vector<std::string> members;      // ensemble: member files
    std::vector<int> member_realizations;  // per member: its realization in the file, or -1
    std::vector<ClosedLoopPair> pairs;     // closed_loop
    std::vector<std::int64_t> departures;  // empty: the mission's
    std::vector<double> speeds_m_s;        // empty: the mission's
    bool cross_evaluation = false;
    double percentile = 90.0;
    SlurmSettings slurm;
};

// One run: a `glidepath plan` or `glidepath sim` command line (without the
// program name) writing its folder `cases/ID`.
struct StudyCase {
    std::string id;                 // "p-Q-D-M-S" (plan) or "s-Q-D-P-S" (sim): mission, departure, member/pair, speed, from 0
    std::string command;            // "plan" or "sim"
    std::vector<std::string> args;  // after the command, --out last
    std::string member;             // ensemble: the member file; closed_loop: the pair's name
    std::string mission;            // the mission file
    int mission_index = 0, departure_index = 0, member_index = 0, speed_index = 0;
    std::optional<std::int64_t> depart_utc_s;
    std::optional<double> speed_m_s;
};

// Reads and checks a study file (InputError names the file and key).
StudySpec read_study_file(const std::string& path);

// The study's cases, in a fixed order; `study_dir` is where their folders go.
std::vector<StudyCase> expand_study(const StudySpec& spec, const std::string& study_dir);

// The result file a finished case leaves in its folder: plan.json or sim.json.
const char* case_result_file(const StudyCase& c);

}  // namespace glidepath
