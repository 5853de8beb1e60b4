// `glidepath study`: run a study file's cases on this machine or on Slurm,
// collect them, resubmit what failed (host/study).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "study/study_engine.hpp"
#include "study/study_results.hpp"

namespace glidepath {

namespace {

struct StudyOptions {
    std::string study_file, out, engine = "local", dir;
    unsigned jobs = 0;
    bool detach = false;
    std::size_t task = 0;
};

void print_summary(const StudyFolder& folder, const StudyResults& r) {
    std::printf("study %s: %zu done, %zu failed, %zu not run\n", folder.dir.c_str(), r.done, r.failed, r.not_run);
    if (r.failed) std::printf("failed cases:\n%s", failed_cases_text(r).c_str());
    for (const std::string& member : r.unreadable_members) std::printf("left out of the cross-evaluation: %s\n", member.c_str());
    for (const RobustChoice& c : r.choices) {
        std::printf("robust choice for %s: case %s (departure %s, planned with %s): %.0fth percentile arrival across members %s\n",
                    c.mission.c_str(), c.case_id.c_str(), c.departure.c_str(), c.member.c_str(), c.percentile,
                    format_duration(c.percentile_travel_time_s).c_str());
        std::printf("its goto and yo files: %s/\n", c.dir.c_str());
    }
    std::printf("results: %s/results.csv, results.json, results.svg\n", folder.dir.c_str());
}

void run_study(const StudyOptions& o) {
    if (o.engine != "local" && o.engine != "slurm") throw InputError("--engine: '" + o.engine + "' is not local or slurm");
    const StudySpec spec = read_study_file(o.study_file);
    std::filesystem::create_directories(o.out);
    const StudyFolder folder{std::filesystem::absolute(o.out).lexically_normal().string()};
    const std::vector<StudyCase> cases = expand_study(spec, folder.dir);
    // A folder holding another study's cases is not mixed with this one.
    if (std::filesystem::exists(folder.manifest())) {
        const StudyManifest old = read_study_manifest(folder);
        bool same = old.cases.size() == cases.size();
        for (std::size_t k = 0; same && k < cases.size(); ++k) same = old.cases[k].args == cases[k].args;
        if (!same) {
            throw InputError("--out " + o.out + " holds a different study (" + old.spec.path +
                             "); give another folder or remove it");
        }
    }
    write_study_manifest(folder, spec, cases);
    const std::string program = own_program_path();
    if (o.engine == "local") {
        const LocalRunReport run = run_local(folder, cases, program, o.jobs, true);
        std::printf("study: %zu cases run (%zu failed), %zu already done, in %.1f s\n", run.done + run.failed, run.failed,
                    run.skipped, run.wall_s);
    } else {
        const StudyManifest manifest = read_study_manifest(folder);
        const std::string job = submit_slurm(folder, manifest, program, unfinished_tasks(folder, manifest), o.detach);
        if (o.detach) {
            std::printf("study: submitted as Slurm job %s; when it is through: glidepath study collect %s\n", job.c_str(),
                        o.out.c_str());
            return;
        }
        std::printf("study: Slurm job %s finished\n", job.c_str());
    }
    const StudyResults results = collect_study(folder);
    print_summary(folder, results);
    if (results.failed) throw InputError(std::to_string(results.failed) + " of the study's cases failed (listed above)");
}

}  // namespace

void add_study_command(CLI::App& app) {
    auto o = std::make_shared<StudyOptions>();
    CLI::App* c = app.add_subcommand(
        "study",
        "Run a study: the plan or sim cases a study file expands to (ensemble members x departures x speeds,\n"
        "or closed-loop truth/forecast pairs), on all cores or as a Slurm job array, then collect them into\n"
        "results.csv/.json/.svg (and for ensembles with cross-evaluation, the robust choice in choice/).\n"
        "A study run again skips the cases already done.");
    c->add_option("study", o->study_file, "study file (TOML)")->check(CLI::ExistingFile);
    c->add_option("--out,-o", o->out, "study folder (created; a rerun continues it)");
    c->add_option("--engine", o->engine, "local (all cores) or slurm (sbatch --array)")->capture_default_str();
    c->add_option("--jobs,-j", o->jobs, "local: cases at a time (default: all cores)");
    c->add_flag("--detach", o->detach, "slurm: return once submitted");
    c->require_subcommand(0, 1);

    CLI::App* collect = c->add_subcommand("collect", "Collect a study's finished cases (after a detached Slurm run).");
    collect->add_option("dir", o->dir, "study folder")->required()->check(CLI::ExistingDirectory);
    collect->callback([o] {
        const StudyFolder folder{std::filesystem::absolute(o->dir).lexically_normal().string()};
        print_summary(folder, collect_study(folder));
    });
    CLI::App* resubmit = c->add_subcommand("resubmit", "Submit again, to Slurm, only the tasks with cases not done.");
    resubmit->add_option("dir", o->dir, "study folder")->required()->check(CLI::ExistingDirectory);
    resubmit->add_flag("--detach", o->detach, "return once submitted");
    resubmit->callback([o] {
        const StudyFolder folder{std::filesystem::absolute(o->dir).lexically_normal().string()};
        const StudyManifest manifest = read_study_manifest(folder);
        const std::vector<std::size_t> tasks = unfinished_tasks(folder, manifest);
        if (tasks.empty()) {
            std::printf("study: every case is done\n");
        } else {
            const std::string job = submit_slurm(folder, manifest, own_program_path(), tasks, o->detach);
            std::printf("study: %zu tasks resubmitted as Slurm job %s\n", tasks.size(), job.c_str());
        }
        if (!o->detach) print_summary(folder, collect_study(folder));
    });
    CLI::App* task = c->add_subcommand("run-task", "Run one Slurm array task's cases (what array.sh calls).");
    task->add_option("dir", o->dir, "study folder")->required()->check(CLI::ExistingDirectory);
    task->add_option("--task", o->task, "the array task index ($SLURM_ARRAY_TASK_ID)")->required();
    task->callback([o] {
        const StudyFolder folder{std::filesystem::absolute(o->dir).lexically_normal().string()};
        const std::size_t failed = run_task(folder, o->task, own_program_path());
        if (failed) throw InputError(std::to_string(failed) + " case(s) of task " + std::to_string(o->task) + " failed (see logs/)");
    });
    c->callback([o, c] {
        if (!c->get_subcommands().empty()) return;
        if (o->study_file.empty() || o->out.empty()) throw InputError("give a study file and --out DIR (or a subcommand)");
        run_study(*o);
    });
}

}  // namespace glidepath
