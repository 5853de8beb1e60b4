// Runs a study's cases: each a `glidepath plan` or `glidepath sim` process
// writing its own folder (cases/ID, replaced whole on success), its output
// in logs/ID.log and its exit status in logs/ID.status. A case is done when
// its result file exists; a study restarted skips those. Two engines:
//   local: all cores (or --jobs), one process per case, with progress;
//   slurm: a job array (sbatch --array) whose task k runs chunk k of the
//          cases (`glidepath study run-task DIR --task k`); Slurm schedules,
//          glidepath only expands and collects.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "study/study_spec.hpp"

namespace glidepath {

// The study folder: study.json (the expanded cases and their chunks),
// cases/, logs/, slurm/.
struct StudyFolder {
    std::string dir;
    std::string manifest() const { return dir + "/study.json"; }
    std::string case_dir(const StudyCase& c) const { return dir + "/cases/" + c.id; }
    std::string log(const StudyCase& c) const { return dir + "/logs/" + c.id + ".log"; }
    std::string status(const StudyCase& c) const { return dir + "/logs/" + c.id + ".status"; }
};

// Writes study.json (atomically) for `spec`'s cases, creating the folders.
void write_study_manifest(const StudyFolder& folder, const StudySpec& spec, const std::vector<StudyCase>& cases);
// Reads study.json back: the spec's Slurm settings, kind and cases.
struct StudyManifest {
    StudySpec spec;
    std::vector<StudyCase> cases;
};
StudyManifest read_study_manifest(const StudyFolder& folder);

bool case_done(const StudyFolder& folder, const StudyCase& c);
// The exit code a finished attempt recorded, or -1 if none.
int case_exit_code(const StudyFolder& folder, const StudyCase& c);

// Runs one case as a child process of `program`; returns its exit code.
int run_case(const StudyFolder& folder, const StudyCase& c, const std::string& program);

struct LocalRunReport {
    std::size_t done = 0, failed = 0, skipped = 0;  // skipped: already done before
    double wall_s = 0.0;
};
// Runs every case not yet done, `jobs` at a time (0: all cores); prints a
// progress line (done / failed / time left) to stderr when `progress`.
LocalRunReport run_local(const StudyFolder& folder, const std::vector<StudyCase>& cases, const std::string& program,
                         unsigned jobs, bool progress);

// The Slurm array tasks: chunk k holds cases [k * per_task, (k + 1) * per_task).
std::size_t task_count(std::size_t case_count, int cases_per_task);
// Runs the cases of chunk `task` one after another (skipping those done);
// returns the number that failed.
std::size_t run_task(const StudyFolder& folder, std::size_t task, const std::string& program);

// Writes slurm/array.sh and submits it with sbatch for `tasks` (all when
// empty); waits for the array to finish unless `detach`. Returns the job id.
std::string submit_slurm(const StudyFolder& folder, const StudyManifest& manifest, const std::string& program,
                         const std::vector<std::size_t>& tasks, bool detach);
// The tasks with a case not done (to resubmit).
std::vector<std::size_t> unfinished_tasks(const StudyFolder& folder, const StudyManifest& manifest);

// The running glidepath binary, for the cases' processes.
std::string own_program_path();

}  // namespace glidepath
