#include "study/study_spec.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "plan/toml_table_reader.hpp"

namespace glidepath {

namespace {

// A path in the study file, resolved against the file's folder.
std::string resolved(const std::string& study_path, const std::string& path) {
    const std::filesystem::path p(path);
    if (p.is_absolute()) return p.lexically_normal().string();
    return std::filesystem::absolute(std::filesystem::path(study_path).parent_path() / p).lexically_normal().string();
}

std::string existing_file(const std::string& study_path, const std::string& key, const std::string& path) {
    const std::string file = resolved(study_path, path);
    if (!std::filesystem::is_regular_file(file)) throw InputError(study_path + ": '" + key + "' names " + file + ", which is not a file");
    return file;
}

std::vector<std::string> string_list(const TableReader& reader, const toml::table& table, const std::string& key) {
    std::vector<std::string> out;
    const toml::node* node = table.get(key);
    if (!node) return out;
    const toml::array* array = node->as_array();
    if (!array) throw InputError(reader.name(key) + " must be a list of strings");
    for (const toml::node& item : *array) {
        const auto s = item.as_string();
        if (!s) throw InputError(reader.name(key) + " must be a list of strings");
        out.push_back(s->get());
    }
    return out;
}

std::string format_number(double value) {
    std::ostringstream text;
    text.precision(12);
    text << value;
    return text.str();
}

}  // namespace

const char* study_kind_name(StudyKind kind) { return kind == StudyKind::ensemble ? "ensemble" : "closed_loop"; }

StudySpec read_study_file(const std::string& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot open the study file");
    std::ostringstream text;
    text << file.rdbuf();
    toml::table root;
    try {
        root = toml::parse(text.str(), path);
    } catch (const toml::parse_error& error) {
        std::ostringstream message;
        message << path << ":" << error.source().begin.line << ":" << error.source().begin.column << ": "
                << error.description();
        throw InputError(message.str());
    }
    StudySpec spec;
    spec.path = path;
    TableReader top(root, path, "");
    top.only({"study", "forecasts", "closed_loop", "departures", "speeds", "cross_evaluation", "slurm"});

    const toml::table& study = subtable(root, "study", path);
    TableReader s(study, path, "study.");
    s.only({"kind", "mission", "missions"});
    const std::string kind = s.text("kind").value_or("ensemble");
    if (kind == "ensemble") spec.kind = StudyKind::ensemble;
    else if (kind == "closed_loop") spec.kind = StudyKind::closed_loop;
    else throw InputError(s.name("kind") + " is '" + kind + "': expected \"ensemble\" or \"closed_loop\"");
    if (const std::optional<std::string> mission = s.text("mission")) {
        spec.missions.push_back(existing_file(path, "study.mission", *mission));
    }
    for (const std::string& mission : string_list(s, study, "missions")) {
        spec.missions.push_back(existing_file(path, "study.missions", mission));
    }
    if (spec.missions.empty()) {
        throw InputError(path + ": 'study.mission' is missing: name the mission file (start, goal, glider), or "
                                "several as missions = [...]");
    }

    const toml::table& forecasts = subtable(root, "forecasts", path);
    TableReader f(forecasts, path, "forecasts.");
    f.only({"members", "file", "realizations"});
    for (const std::string& member : string_list(f, forecasts, "members")) {
        spec.members.push_back(existing_file(path, "forecasts.members", member));
        spec.member_realizations.push_back(-1);
    }
    if (const std::optional<std::string> file = f.text("file")) {
        const std::string ensemble = existing_file(path, "forecasts.file", *file);
        const toml::node* node = forecasts.get("realizations");
        const toml::array* array = node ? node->as_array() : nullptr;
        if (!array || array->empty()) {
            throw InputError(f.name("realizations") + " must list the members of " + *file + " to use, e.g. [0, 1, 2]");
        }
        for (const toml::node& item : *array) {
            const auto k = item.as_integer();
            if (!k || k->get() < 0 || k->get() > 100000) throw InputError(f.name("realizations") + " must hold member indices from 0");
            spec.members.push_back(ensemble);
            spec.member_realizations.push_back(static_cast<int>(k->get()));
        }
    } else if (forecasts.get("realizations")) {
        throw InputError(f.name("realizations") + " needs 'forecasts.file', the ensemble file");
    }
    if (const toml::node* node = root.get("closed_loop")) {
        const toml::array* array = node->as_array();
        if (!array) throw InputError(path + ": 'closed_loop' must be an array of tables ([[closed_loop]])");
        for (const toml::node& item : *array) {
            const toml::table* table = item.as_table();
            if (!table) throw InputError(path + ": 'closed_loop' must be an array of tables ([[closed_loop]])");
            TableReader pair(*table, path, "closed_loop.");
            pair.only({"name", "truth", "forecast"});
            ClosedLoopPair p;
            p.name = pair.text("name").value_or("pair " + std::to_string(spec.pairs.size() + 1));
            const auto truth = pair.text("truth"), forecast = pair.text("forecast");
            if (!truth || !forecast) throw InputError(path + ": closed_loop '" + p.name + "' needs both truth and forecast");
            p.truth = existing_file(path, "closed_loop.truth", *truth);
            p.forecast = existing_file(path, "closed_loop.forecast", *forecast);
            spec.pairs.push_back(p);
        }
    }
    if (spec.kind == StudyKind::ensemble && spec.members.empty()) {
        throw InputError(path + ": an ensemble study needs [forecasts] members = [\"FILE\", ...]");
    }
    if (spec.kind == StudyKind::closed_loop && spec.pairs.empty()) {
        throw InputError(path + ": a closed_loop study needs at least one [[closed_loop]] truth/forecast pair");
    }

    const toml::table& departures = subtable(root, "departures", path);
    TableReader d(departures, path, "departures.");
    d.only({"from", "to", "step_hours"});
    if (const auto from = d.text("from")) {
        const std::int64_t start = parse_iso8601_utc(*from, path + ": 'departures.from'");
        const std::int64_t end = parse_iso8601_utc(d.text("to").value_or(*from), path + ": 'departures.to'");
        double step_h = 1.0;
        d.number("step_hours", step_h);
        if (!(step_h > 0)) throw InputError(d.name("step_hours") + " must be positive");
        if (end < start) throw InputError(d.name("to") + " is before 'departures.from'");
        const auto step_s = static_cast<std::int64_t>(step_h * 3600.0);
        if ((end - start) / step_s > 100000) throw InputError(path + ": the departures give more than 100000 cases");
        for (std::int64_t t = start; t <= end; t += step_s) spec.departures.push_back(t);
    } else if (d.get("to") || d.get("step_hours")) {
        throw InputError(path + ": 'departures.to' and 'step_hours' need 'departures.from'");
    }

    const toml::table& speeds = subtable(root, "speeds", path);
    TableReader v(speeds, path, "speeds.");
    v.only({"values_m_s"});
    if (const toml::node* node = speeds.get("values_m_s")) {
        const toml::array* array = node->as_array();
        if (!array) throw InputError(v.name("values_m_s") + " must be a list of numbers");
        for (const toml::node& item : *array) {
            double speed = 0;
            if (auto x = item.as_floating_point()) speed = x->get();
            else if (auto i = item.as_integer()) speed = static_cast<double>(i->get());
            else throw InputError(v.name("values_m_s") + " must be a list of numbers");
            if (!(speed >= 0.05 && speed <= 5.0)) throw InputError(v.name("values_m_s") + ": each speed must be between 0.05 and 5 m/s");
            spec.speeds_m_s.push_back(speed);
        }
    }

    const toml::table& cross = subtable(root, "cross_evaluation", path);
    TableReader c(cross, path, "cross_evaluation.");
    c.only({"enabled", "percentile"});
    if (const toml::node* node = cross.get("enabled")) {
        const auto b = node->as_boolean();
        if (!b) throw InputError(c.name("enabled") + " must be true or false");
        spec.cross_evaluation = b->get();
    }
    c.number("percentile", spec.percentile);
    if (!(spec.percentile > 0 && spec.percentile <= 100)) throw InputError(c.name("percentile") + " must be in (0, 100]");
    if (spec.cross_evaluation && spec.kind != StudyKind::ensemble) {
        throw InputError(c.name("enabled") + ": cross-evaluation is for ensemble studies");
    }

    const toml::table& slurm = subtable(root, "slurm", path);
    TableReader r(slurm, path, "slurm.");
    r.only({"cases_per_task", "cpus_per_task", "memory_mb", "time_limit", "partition"});
    r.integer("cases_per_task", spec.slurm.cases_per_task, 1, 100000);
    r.integer("cpus_per_task", spec.slurm.cpus_per_task, 1, 1024);
    r.integer("memory_mb", spec.slurm.memory_mb, 1, 10000000);
    spec.slurm.time_limit = r.text("time_limit").value_or(spec.slurm.time_limit);
    spec.slurm.partition = r.text("partition").value_or("");
    return spec;
}

std::vector<StudyCase> expand_study(const StudySpec& spec, const std::string& study_dir) {
    std::vector<StudyCase> cases;
    const std::size_t departures = spec.departures.empty() ? 1 : spec.departures.size();
    const std::size_t speeds = spec.speeds_m_s.empty() ? 1 : spec.speeds_m_s.size();
    const std::size_t sources = spec.kind == StudyKind::ensemble ? spec.members.size() : spec.pairs.size();
    for (std::size_t q = 0; q < spec.missions.size(); ++q) {
    for (std::size_t d = 0; d < departures; ++d) {
        for (std::size_t m = 0; m < sources; ++m) {
            for (std::size_t v = 0; v < speeds; ++v) {
                StudyCase c;
                const bool plan = spec.kind == StudyKind::ensemble;
                c.id = std::string(plan ? "p-" : "s-") + std::to_string(q) + "-" + std::to_string(d) + "-" +
                       std::to_string(m) + "-" + std::to_string(v);
                c.mission = spec.missions[q];
                c.mission_index = static_cast<int>(q);
                c.command = plan ? "plan" : "sim";
                c.departure_index = static_cast<int>(d);
                c.member_index = static_cast<int>(m);
                c.speed_index = static_cast<int>(v);
                if (plan) {
                    const int realization = spec.member_realizations[m];
                    c.member = spec.members[m] + (realization >= 0 ? "#" + std::to_string(realization) : "");
                    c.args = {spec.members[m]};
                    if (realization >= 0) c.args.insert(c.args.end(), {"--realization", std::to_string(realization)});
                    c.args.insert(c.args.end(), {"--mission", c.mission});
                } else {
                    c.member = spec.pairs[m].name;
                    c.args = {"--truth", spec.pairs[m].truth, "--forecast", spec.pairs[m].forecast, "--mission", c.mission};
                }
                if (!spec.departures.empty()) {
                    c.depart_utc_s = spec.departures[d];
                    c.args.insert(c.args.end(), {"--depart", format_iso8601_utc(spec.departures[d])});
                }
                if (!spec.speeds_m_s.empty()) {
                    c.speed_m_s = spec.speeds_m_s[v];
                    c.args.insert(c.args.end(), {"--speed", format_number(spec.speeds_m_s[v])});
                }
                c.args.insert(c.args.end(), {"--out", (std::filesystem::path(study_dir) / "cases" / c.id).string()});
                cases.push_back(c);
            }
        }
    }
    }
    return cases;
}

const char* case_result_file(const StudyCase& c) { return c.command == "plan" ? "plan.json" : "sim.json"; }

}  // namespace glidepath
