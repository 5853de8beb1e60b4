#include "study/study_engine.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/utc_time.hpp"

extern char** environ;

namespace glidepath {

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json case_json(const StudyCase& c) {
    nlohmann::json j = {{"id", c.id},
                        {"command", c.command},
                        {"args", c.args},
                        {"member", c.member},
                        {"mission", c.mission},
                        {"mission_index", c.mission_index},
                        {"departure_index", c.departure_index},
                        {"member_index", c.member_index},
                        {"speed_index", c.speed_index}};
    j["depart_utc_s"] = c.depart_utc_s ? nlohmann::json(*c.depart_utc_s) : nlohmann::json(nullptr);
    j["speed_m_s"] = c.speed_m_s ? nlohmann::json(*c.speed_m_s) : nlohmann::json(nullptr);
    return j;
}

StudyCase case_from(const nlohmann::json& j) {
    StudyCase c;
    c.id = j.at("id").get<std::string>();
    c.command = j.at("command").get<std::string>();
    c.args = j.at("args").get<std::vector<std::string>>();
    c.member = j.at("member").get<std::string>();
    c.mission = j.at("mission").get<std::string>();
    c.mission_index = j.at("mission_index").get<int>();
    c.departure_index = j.at("departure_index").get<int>();
    c.member_index = j.at("member_index").get<int>();
    c.speed_index = j.at("speed_index").get<int>();
    if (!j.at("depart_utc_s").is_null()) c.depart_utc_s = j.at("depart_utc_s").get<std::int64_t>();
    if (!j.at("speed_m_s").is_null()) c.speed_m_s = j.at("speed_m_s").get<double>();
    return c;
}

std::string shell_quoted(const std::string& text) {
    std::string out = "'";
    for (const char ch : text) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
}

// Runs a shell command, returning its standard output; throws InputError
// with `what` and the output when it fails.
std::string run_command(const std::string& command, const std::string& what) {
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) throw InputError(what + ": cannot run: " + command);
    std::string output;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
    const int status = pclose(pipe);
    if (status != 0) throw InputError(what + " failed (" + command + "): " + output);
    return output;
}

}  // namespace

void write_study_manifest(const StudyFolder& folder, const StudySpec& spec, const std::vector<StudyCase>& cases) {
    for (const char* sub : {"cases", "logs", "slurm"}) std::filesystem::create_directories(folder.dir + "/" + sub);
    nlohmann::json j;
    j["study_file"] = spec.path;
    j["kind"] = study_kind_name(spec.kind);
    j["missions"] = spec.missions;
    j["members"] = spec.members;
    j["member_realizations"] = spec.member_realizations;
    nlohmann::json pairs = nlohmann::json::array();
    for (const ClosedLoopPair& p : spec.pairs) {
        nlohmann::json pair = {{"name", p.name}, {"truth", p.truth}, {"forecast", p.forecast}, {"perturb", p.perturbation},
                               {"mission", p.mission}};
        if (p.recorded_d_s) pair["recorded_d_s"] = *p.recorded_d_s;
        pairs.push_back(pair);
    }
    j["closed_loop"] = pairs;
    j["departures_utc_s"] = spec.departures;
    j["speeds_m_s"] = spec.speeds_m_s;
    j["cross_evaluation"] = {{"enabled", spec.cross_evaluation}, {"percentile", spec.percentile}};
    j["slurm"] = {{"cases_per_task", spec.slurm.cases_per_task},
                  {"cpus_per_task", spec.slurm.cpus_per_task},
                  {"memory_mb", spec.slurm.memory_mb},
                  {"time_limit", spec.slurm.time_limit},
                  {"partition", spec.slurm.partition}};
    nlohmann::json list = nlohmann::json::array();
    for (const StudyCase& c : cases) list.push_back(case_json(c));
    j["cases"] = list;
    write_file_atomically(folder.manifest(), j.dump(1) + "\n");
}

StudyManifest read_study_manifest(const StudyFolder& folder) {
    std::ifstream file(folder.manifest());
    if (!file) throw InputError(folder.manifest() + ": no study here (run `glidepath study STUDY.toml --out " + folder.dir + "` first)");
    StudyManifest m;
    try {
        const nlohmann::json j = nlohmann::json::parse(file);
        m.spec.path = j.at("study_file").get<std::string>();
        m.spec.kind = j.at("kind").get<std::string>() == "ensemble" ? StudyKind::ensemble : StudyKind::closed_loop;
        m.spec.missions = j.at("missions").get<std::vector<std::string>>();
        m.spec.members = j.at("members").get<std::vector<std::string>>();
        m.spec.member_realizations = j.at("member_realizations").get<std::vector<int>>();
        for (const auto& p : j.at("closed_loop")) {
            ClosedLoopPair pair;
            pair.name = p.at("name").get<std::string>();
            pair.truth = p.at("truth").get<std::string>();
            pair.forecast = p.at("forecast").get<std::string>();
            pair.perturbation = p.value("perturb", std::string());
            pair.mission = p.value("mission", std::string());
            if (p.contains("recorded_d_s")) pair.recorded_d_s = p.at("recorded_d_s").get<double>();
            m.spec.pairs.push_back(pair);
        }
        m.spec.departures = j.at("departures_utc_s").get<std::vector<std::int64_t>>();
        m.spec.speeds_m_s = j.at("speeds_m_s").get<std::vector<double>>();
        m.spec.cross_evaluation = j.at("cross_evaluation").at("enabled").get<bool>();
        m.spec.percentile = j.at("cross_evaluation").at("percentile").get<double>();
        const auto& s = j.at("slurm");
        m.spec.slurm.cases_per_task = s.at("cases_per_task").get<int>();
        m.spec.slurm.cpus_per_task = s.at("cpus_per_task").get<int>();
        m.spec.slurm.memory_mb = s.at("memory_mb").get<int>();
        m.spec.slurm.time_limit = s.at("time_limit").get<std::string>();
        m.spec.slurm.partition = s.at("partition").get<std::string>();
        for (const auto& c : j.at("cases")) m.cases.push_back(case_from(c));
    } catch (const nlohmann::json::exception& error) {
        throw InputError(folder.manifest() + ": not a study manifest glidepath wrote: " + error.what());
    }
    return m;
}

bool case_done(const StudyFolder& folder, const StudyCase& c) {
    return std::filesystem::is_regular_file(folder.case_dir(c) + "/" + case_result_file(c));
}

int case_exit_code(const StudyFolder& folder, const StudyCase& c) {
    std::ifstream file(folder.status(c));
    std::string word;
    int code = -1;
    if (file >> word >> code && word == "exit") return code;
    return -1;
}

int run_case(const StudyFolder& folder, const StudyCase& c, const std::string& program) {
    std::vector<std::string> words = {program, c.command};
    words.insert(words.end(), c.args.begin(), c.args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, folder.log(c).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    const auto started = Clock::now();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    int code = 127;
    if (spawned == 0) {
        int status = 0;
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    std::ostringstream status;
    status << "exit " << code << "\nseconds " << seconds << "\n";
    write_file_atomically(folder.status(c), status.str());
    return code;
}

LocalRunReport run_local(const StudyFolder& folder, const std::vector<StudyCase>& cases, const std::string& program,
                         unsigned jobs, bool progress) {
    LocalRunReport report;
    std::vector<const StudyCase*> todo;
    for (const StudyCase& c : cases) {
        if (case_done(folder, c)) ++report.skipped;
        else todo.push_back(&c);
    }
    if (jobs == 0) jobs = std::max(1u, std::thread::hardware_concurrency());
    const auto started = Clock::now();
    std::atomic<std::size_t> next{0}, done{0}, failed{0};
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < std::min<std::size_t>(jobs, todo.size()); ++w) {
        workers.emplace_back([&]() {
            for (std::size_t k = next++; k < todo.size(); k = next++) {
                if (run_case(folder, *todo[k], program) == 0 && case_done(folder, *todo[k])) ++done;
                else ++failed;
            }
        });
    }
    // The progress line, every half second until the workers are through.
    std::thread reporter;
    std::atomic<bool> finished{false};
    if (progress) {
        // On a terminal one line redrawn; in a log a line per finished case.
        const bool terminal = isatty(STDERR_FILENO) != 0;
        reporter = std::thread([&, terminal]() {
            std::size_t shown = static_cast<std::size_t>(-1);
            while (!finished) {
                const std::size_t finished_cases = done + failed;
                if (terminal || finished_cases != shown) {
                    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
                    const double left = finished_cases ? elapsed / finished_cases * (todo.size() - finished_cases) : 0.0;
                    std::fprintf(stderr, terminal ? "\rstudy: %zu/%zu done, %zu failed, %s left     " : "study: %zu/%zu done, %zu failed, %s left\n",
                                 done.load() + report.skipped, cases.size(), failed.load(),
                                 finished_cases ? format_duration(left).c_str() : "?");
                    shown = finished_cases;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(terminal ? 500 : 200));
            }
        });
    }
    for (std::thread& t : workers) t.join();
    finished = true;
    if (reporter.joinable()) reporter.join();
    if (progress && isatty(STDERR_FILENO)) {
        std::fprintf(stderr, "\rstudy: %zu/%zu done, %zu failed                    \n", done.load() + report.skipped, cases.size(),
                     failed.load());
    }
    report.done = done;
    report.failed = failed;
    report.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    return report;
}

std::size_t task_count(std::size_t case_count, int cases_per_task) {
    const std::size_t per = static_cast<std::size_t>(std::max(1, cases_per_task));
    return (case_count + per - 1) / per;
}

std::size_t run_task(const StudyFolder& folder, std::size_t task, const std::string& program) {
    const StudyManifest m = read_study_manifest(folder);
    const std::size_t per = static_cast<std::size_t>(std::max(1, m.spec.slurm.cases_per_task));
    if (task >= task_count(m.cases.size(), m.spec.slurm.cases_per_task)) {
        throw InputError("--task " + std::to_string(task) + ": the study has " +
                         std::to_string(task_count(m.cases.size(), m.spec.slurm.cases_per_task)) + " tasks");
    }
    std::size_t failed = 0;
    for (std::size_t k = task * per; k < std::min(m.cases.size(), (task + 1) * per); ++k) {
        if (case_done(folder, m.cases[k])) continue;
        if (run_case(folder, m.cases[k], program) != 0 || !case_done(folder, m.cases[k])) ++failed;
    }
    return failed;
}

std::string submit_slurm(const StudyFolder& folder, const StudyManifest& manifest, const std::string& program,
                         const std::vector<std::size_t>& tasks, bool detach) {
    const SlurmSettings& s = manifest.spec.slurm;
    const std::size_t count = task_count(manifest.cases.size(), s.cases_per_task);
    if (count == 0) throw InputError(folder.dir + ": the study has no cases");
    const std::string dir = std::filesystem::absolute(folder.dir).string();
    std::ostringstream script;
    script << "#!/bin/sh\n"
           << "# Written by glidepath study: task k runs chunk k of the study's cases.\n"
           << "#SBATCH --job-name=glidepath-study\n"
           << "#SBATCH --output=" << dir << "/slurm/task-%a.log\n"
           << "#SBATCH --cpus-per-task=" << s.cpus_per_task << "\n"
           << "#SBATCH --mem=" << s.memory_mb << "M\n"
           << "#SBATCH --time=" << s.time_limit << "\n";
    if (!s.partition.empty()) script << "#SBATCH --partition=" << s.partition << "\n";
    script << "exec " << shell_quoted(program) << " study run-task " << shell_quoted(dir) << " --task \"$SLURM_ARRAY_TASK_ID\"\n";
    const std::string script_path = dir + "/slurm/array.sh";
    write_file_atomically(script_path, script.str());
    std::string array;
    if (tasks.empty()) {
        array = "0-" + std::to_string(count - 1);
    } else {
        for (const std::size_t t : tasks) array += (array.empty() ? "" : ",") + std::to_string(t);
    }
    const std::string command = "sbatch --parsable" + std::string(detach ? "" : " --wait") + " --array=" + array + " " +
                                shell_quoted(script_path);
    std::string output;
    try {
        output = run_command(command, "submitting the study to Slurm");
    } catch (const InputError& error) {
        // With --wait, sbatch exits non-zero when a task failed: the job id
        // is still on its first line, and collect lists the failures.
        const std::string text = error.what();
        const std::size_t colon = text.rfind("): ");
        const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 3);
        if (detach || rest.empty() || !std::isdigit(static_cast<unsigned char>(rest[0]))) throw;
        output = rest;
    }
    std::string job = output.substr(0, output.find_first_of(";\n"));
    while (!job.empty() && std::isspace(static_cast<unsigned char>(job.back()))) job.pop_back();
    write_file_atomically(dir + "/slurm/job_id", job + "\n");
    return job;
}

std::vector<std::size_t> unfinished_tasks(const StudyFolder& folder, const StudyManifest& manifest) {
    std::vector<std::size_t> tasks;
    const std::size_t per = static_cast<std::size_t>(std::max(1, manifest.spec.slurm.cases_per_task));
    for (std::size_t k = 0; k < manifest.cases.size(); ++k) {
        if (!case_done(folder, manifest.cases[k]) && (tasks.empty() || tasks.back() != k / per)) tasks.push_back(k / per);
    }
    return tasks;
}

std::string own_program_path() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) throw InternalError("cannot find the running glidepath binary (/proc/self/exe)");
    return self.string();
}

}  // namespace glidepath
