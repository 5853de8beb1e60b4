#include "study/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/utc_time.hpp"
#include "glidepath/units.hpp"
#include "plan/toml_table_reader.hpp"
#include "sim/truth_perturbation.hpp"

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

// SplitMix64: a fixed, portable stream of pseudo-random numbers.
std::uint64_t split_mix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Uniform in [0, 1).
double uniform(std::uint64_t& state) { return static_cast<double>(split_mix(state) >> 11) * 0x1.0p-53; }

// One [[closed_loop]] table: a truth/forecast pair.
ClosedLoopPair read_pair(const toml::table& table, const std::string& path, std::size_t index) {
    TableReader pair(table, path, "closed_loop.");
    pair.only({"name", "truth", "forecast", "perturb", "mission", "recorded_d_days"});
    ClosedLoopPair p;
    p.name = pair.text("name").value_or("pair " + std::to_string(index + 1));
    const auto truth = pair.text("truth"), forecast = pair.text("forecast");
    p.perturbation = pair.text("perturb").value_or("");
    if (!forecast) throw InputError(path + ": closed_loop '" + p.name + "' needs a forecast");
    if (!truth && p.perturbation.empty()) {
        throw InputError(path + ": closed_loop '" + p.name + "' needs a truth, or 'perturb' to make one from the forecast");
    }
    if (!p.perturbation.empty()) (void)parse_truth_perturbation(p.perturbation, pair.name("perturb"));
    p.forecast = existing_file(path, "closed_loop.forecast", *forecast);
    p.truth = truth ? existing_file(path, "closed_loop.truth", *truth) : "";
    if (const auto mission = pair.text("mission")) p.mission = existing_file(path, "closed_loop.mission", *mission);
    std::optional<double> recorded_d_days;
    pair.optional_number("recorded_d_days", recorded_d_days);
    if (recorded_d_days) {
        if (!(*recorded_d_days > 0.0)) throw InputError(pair.name("recorded_d_days") + " must be a positive number of days");
        p.recorded_d_s = *recorded_d_days * 86400.0;
    }
    return p;
}

// One [[closed_loop_family]] table: its `seeds` pairs.
std::vector<ClosedLoopPair> read_family(const toml::table& table, const std::string& path) {
    TableReader f(table, path, "closed_loop_family.");
    f.only({"name", "family", "magnitude", "seeds", "forecast", "truth", "mission", "eddy_radius_km"});
    const std::string name = f.text("name").value_or("family");
    const std::string family = f.text("family").value_or("");
    const toml::node* node = f.get("magnitude");
    const toml::array* range = node ? node->as_array() : nullptr;
    double lo = 0, hi = 0;
    if (!range || range->size() != 2 || !(*range)[0].is_number() || !(*range)[1].is_number()) {
        throw InputError(f.name("magnitude") + " must be [LOW, HIGH]");
    }
    lo = (*range)[0].value<double>().value_or(0.0);
    hi = (*range)[1].value<double>().value_or(0.0);
    if (!(lo <= hi)) throw InputError(f.name("magnitude") + ": LOW must not exceed HIGH");
    int seeds = 1;
    f.integer("seeds", seeds, 1, 10000);
    double radius_km = 20.0;
    f.number("eddy_radius_km", radius_km);
    const auto forecast = f.text("forecast");
    if (!forecast) throw InputError(path + ": closed_loop_family '" + name + "' needs a forecast");
    ClosedLoopPair base;
    base.forecast = existing_file(path, "closed_loop_family.forecast", *forecast);
    if (const auto truth = f.text("truth")) base.truth = existing_file(path, "closed_loop_family.truth", *truth);
    if (const auto mission = f.text("mission")) base.mission = existing_file(path, "closed_loop_family.mission", *mission);
    std::vector<ClosedLoopPair> pairs;
    for (int seed = 0; seed < seeds; ++seed) {
        ClosedLoopPair p = base;
        p.perturbation = family_perturbation(name, family, lo, hi, seed, radius_km);
        if (p.perturbation.empty()) {
            throw InputError(f.name("family") + " is '" + family + "': expected displaced, scaled, tide_shift, eddy or bias");
        }
        (void)parse_truth_perturbation(p.perturbation, f.name("magnitude"));  // a range the perturbation refuses
        p.name = name + " " + family + " seed " + std::to_string(seed) + " (" + p.perturbation + ")";
        pairs.push_back(p);
    }
    return pairs;
}

}  // namespace

std::string family_perturbation(const std::string& name, const std::string& family, double magnitude_lo,
                                double magnitude_hi, int seed, double eddy_radius_km) {
    std::uint64_t state = 0x676C69646570ull + static_cast<std::uint64_t>(seed) * 0x100000001B3ull;
    for (const char c : name + "/" + family) state = (state ^ static_cast<unsigned char>(c)) * 0x100000001B3ull;
    const double magnitude = magnitude_lo + (magnitude_hi - magnitude_lo) * uniform(state);
    const double angle = 2.0 * kPi * uniform(state);
    const double sign = uniform(state) < 0.5 ? -1.0 : 1.0;
    TruthPerturbation p;
    if (family == "displaced") {
        p.displace_x_m = 1000.0 * magnitude * std::cos(angle);
        p.displace_y_m = 1000.0 * magnitude * std::sin(angle);
    } else if (family == "scaled") {
        p.amplitude_scale = magnitude;
    } else if (family == "tide_shift") {
        p.time_shift_s = sign * magnitude * 3600.0;
    } else if (family == "eddy") {
        p.eddy_speed_m_s = sign * magnitude;
        p.eddy_along_fraction = 0.2 + 0.6 * uniform(state);
        p.eddy_right_m = 1000.0 * eddy_radius_km * (2.0 * uniform(state) - 1.0);
        p.eddy_radius_m = 1000.0 * eddy_radius_km;
    } else if (family == "bias") {
        p.bias_x_m_s = magnitude * std::cos(angle);
        p.bias_y_m_s = magnitude * std::sin(angle);
    } else {
        return "";
    }
    return p.spec();
}

const char* study_kind_name(StudyKind kind) { return kind == StudyKind::ensemble ? "ensemble" : "closed_loop"; }

namespace {

// [study]: the kind and the mission files.
void read_study_kind_and_missions(const toml::table& root, const std::string& path, StudySpec& spec) {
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
    if (spec.missions.empty() && !root.get("closed_loop") && !root.get("closed_loop_family")) {
        throw InputError(path + ": 'study.mission' is missing: name the mission file (start, goal, glider), or "
                                "several as missions = [...]");
    }
}

// [forecasts]: the members, as files or as realizations of one ensemble file.
void read_forecasts(const toml::table& root, const std::string& path, StudySpec& spec) {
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
}

// [[closed_loop]] and [[closed_loop_family]]: the truth/forecast pairs.
void read_closed_loop_pairs(const toml::table& root, const std::string& path, StudySpec& spec) {
    for (const char* key : {"closed_loop", "closed_loop_family"}) {
        const toml::node* node = root.get(key);
        if (!node) continue;
        const toml::array* array = node->as_array();
        const std::string shape = path + ": '" + key + "' must be an array of tables ([[" + key + "]])";
        if (!array) throw InputError(shape);
        for (const toml::node& item : *array) {
            const toml::table* table = item.as_table();
            if (!table) throw InputError(shape);
            if (std::string(key) == "closed_loop") {
                spec.pairs.push_back(read_pair(*table, path, spec.pairs.size()));
            } else {
                for (ClosedLoopPair& p : read_family(*table, path)) spec.pairs.push_back(std::move(p));
            }
        }
    }
}

// [departures]: from, to, step_hours.
void read_departures(const toml::table& root, const std::string& path, StudySpec& spec) {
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
}

// [speeds]: values_m_s.
void read_speeds(const toml::table& root, const std::string& path, StudySpec& spec) {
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
}

// [cross_evaluation]: enabled, percentile (ensemble studies only).
void read_cross_evaluation(const toml::table& root, const std::string& path, StudySpec& spec) {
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
}

// [slurm]: the batch job's sizes.
void read_slurm(const toml::table& root, const std::string& path, StudySpec& spec) {
    const toml::table& slurm = subtable(root, "slurm", path);
    TableReader r(slurm, path, "slurm.");
    r.only({"cases_per_task", "cpus_per_task", "memory_mb", "time_limit", "partition"});
    r.integer("cases_per_task", spec.slurm.cases_per_task, 1, 100000);
    r.integer("cpus_per_task", spec.slurm.cpus_per_task, 1, 1024);
    r.integer("memory_mb", spec.slurm.memory_mb, 1, 10000000);
    spec.slurm.time_limit = r.text("time_limit").value_or(spec.slurm.time_limit);
    spec.slurm.partition = r.text("partition").value_or("");
}
}  // namespace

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
    top.only({"study", "forecasts", "closed_loop", "closed_loop_family", "departures", "speeds", "cross_evaluation", "slurm"});

    read_study_kind_and_missions(root, path, spec);
    read_forecasts(root, path, spec);
    read_closed_loop_pairs(root, path, spec);
    // A pair's own mission joins the study's missions.
    for (const ClosedLoopPair& p : spec.pairs) {
        if (!p.mission.empty() && std::find(spec.missions.begin(), spec.missions.end(), p.mission) == spec.missions.end()) {
            spec.missions.push_back(p.mission);
        }
    }
    if (spec.kind == StudyKind::ensemble && spec.members.empty()) {
        throw InputError(path + ": an ensemble study needs [forecasts] members = [\"FILE\", ...]");
    }
    if (spec.kind == StudyKind::closed_loop && spec.pairs.empty()) {
        throw InputError(path + ": a closed_loop study needs at least one [[closed_loop]] truth/forecast pair");
    }
    if (spec.missions.empty()) {
        throw InputError(path + ": 'study.mission' is missing: name the mission file (start, goal, glider), or "
                                "several as missions = [...], or one per pair");
    }

    read_departures(root, path, spec);
    read_speeds(root, path, spec);
    read_cross_evaluation(root, path, spec);
    read_slurm(root, path, spec);
    return spec;
}

std::vector<StudyCase> expand_study(const StudySpec& spec, const std::string& study_dir) {
    std::vector<StudyCase> cases;
    const std::size_t departures = spec.departures.empty() ? 1 : spec.departures.size();
    const std::size_t speeds = spec.speeds_m_s.empty() ? 1 : spec.speeds_m_s.size();
    const bool plan_kind = spec.kind == StudyKind::ensemble;
    const std::size_t sources = plan_kind ? spec.members.size() : spec.pairs.size();
    for (std::size_t q = 0; q < spec.missions.size(); ++q) {
    for (std::size_t d = 0; d < departures; ++d) {
        for (std::size_t m = 0; m < sources; ++m) {
            if (!plan_kind && !spec.pairs[m].mission.empty() && spec.pairs[m].mission != spec.missions[q]) continue;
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
                    const ClosedLoopPair& pair = spec.pairs[m];
                    c.args = {"--forecast", pair.forecast, "--mission", c.mission};
                    if (!pair.truth.empty()) c.args.insert(c.args.end(), {"--truth", pair.truth});
                    if (!pair.perturbation.empty()) c.args.insert(c.args.end(), {"--perturb-truth", pair.perturbation});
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
