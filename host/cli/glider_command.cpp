// glidepath glider: a deployment's dives from a Slocum's own data files
// (dives.csv, dives.json), what the onboard replanner reads for the last
// surfacing (state.txt, replan.dac_history) and the glider's measured keys
// (glider.toml), written into an output folder replaced whole.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "ingest/slocum_data_file.hpp"
#include "ingest/slocum_dives.hpp"
#include "outputs/glider_outputs.hpp"
#include "outputs/output_folder.hpp"

namespace glidepath {

namespace {

namespace fs = std::filesystem;

struct GliderOptions {
    std::vector<std::string> inputs, caches;
    std::string out;
    bool json = false;
};

// The data files named, or inside the folders named (and their subfolders).
std::vector<std::string> data_files(const std::vector<std::string>& inputs) {
    std::vector<std::string> files;
    for (const std::string& input : inputs) {
        std::error_code error;
        if (fs::is_directory(input, error)) {
            std::vector<std::string> inside;
            for (const auto& entry : fs::recursive_directory_iterator(input, error)) {
                if (entry.is_regular_file(error) && slocum::is_data_file_name(entry.path().string())) {
                    inside.push_back(entry.path().string());
                }
            }
            if (inside.empty()) throw InputError(input + ": no Slocum data file (.dbd, .sbd, .dcd, ...) in this folder");
            std::sort(inside.begin(), inside.end());
            files.insert(files.end(), inside.begin(), inside.end());
        } else if (fs::is_regular_file(input, error)) {
            if (!slocum::is_data_file_name(input)) {
                throw InputError(input + ": not a Slocum data file name (.dbd .ebd .sbd .tbd .mbd .nbd, or .dcd .ecd .scd .tcd .mcd .ncd)");
            }
            files.push_back(input);
        } else {
            throw InputError(input + ": no such file or folder");
        }
    }
    return files;
}

// The folders a factored sensor list is looked for in: those given, then
// beside each file (its folder, and cache/, cac/ or config/ in it, its
// parent or the parent's parent).
std::vector<std::string> cache_folders(const std::vector<std::string>& given, const std::vector<std::string>& files) {
    std::vector<std::string> folders = given;
    const auto add = [&](const fs::path& p) {
        const std::string s = p.string();
        if (std::find(folders.begin(), folders.end(), s) == folders.end()) folders.push_back(s);
    };
    for (const std::string& file : files) {
        const fs::path folder = fs::path(file).parent_path().empty() ? fs::path(".") : fs::path(file).parent_path();
        add(folder);
        for (const fs::path& base : {folder, folder.parent_path(), folder.parent_path().parent_path()}) {
            for (const char* name : {"cache", "cac", "config"}) {
                std::error_code error;
                if (fs::is_directory(base / name, error)) add(base / name);
            }
        }
    }
    return folders;
}

// The deployment in `inputs` (data files or folders); a file that cannot
// be read is skipped with a note, and counted in `skipped`.
slocum::Deployment read_deployment(const std::vector<std::string>& inputs, const std::vector<std::string>& given_caches,
                                   std::size_t& files_read, std::size_t& skipped) {
    const std::vector<std::string> files = data_files(inputs);
    const std::vector<std::string> caches = cache_folders(given_caches, files);
    std::vector<slocum::DataFile> read;
    skipped = 0;
    for (const std::string& path : files) {
        try {
            read.push_back(slocum::read_data_file(path, caches));
        } catch (const InputError& error) {
            std::fprintf(stderr, "note: skipped %s\n", error.what());
            ++skipped;
        }
    }
    files_read = read.size();
    slocum::Deployment deployment = slocum::extract_dives(read);
    if (deployment.dives.empty()) {
        throw InputError("glider files: no dive between two GPS fixes in the " + std::to_string(deployment.files.size()) +
                         " flight files read");
    }
    return deployment;
}

// glidepath glider check FILES_OR_DIRS...: the vehicle model and the DAC
// estimate against the glider's dives; prints text, or JSON with --json.
void run_check(const GliderOptions& o) {
    std::vector<std::string> inputs(o.inputs.begin() + 1, o.inputs.end());
    if (inputs.empty()) throw InputError("glider check: name the glider's data files or folders to check");
    std::size_t files_read = 0, skipped = 0;
    const slocum::Deployment deployment = read_deployment(inputs, o.caches, files_read, skipped);
    const GliderCheck check = check_glider(deployment);
    const GliderMeasures measures = measure_glider(deployment);
    std::fputs((o.json ? check_json(check, measures) : check_text(check, measures)).c_str(), stdout);
}

void run_glider(const GliderOptions& o) {
    if (!o.inputs.empty() && o.inputs.front() == "check") {
        run_check(o);
        return;
    }
    if (o.out.empty()) throw InputError("glider: --out DIR is required (the folder the dives are written to)");
    std::size_t files_read = 0, skipped = 0;
    const slocum::Deployment deployment = read_deployment(o.inputs, o.caches, files_read, skipped);
    const GliderMeasures measures = measure_glider(deployment);
    OutputFolder folder(o.out);
    write_file_atomically(folder.path() + "/dives.csv", dives_csv(deployment));
    write_file_atomically(folder.path() + "/dives.json", dives_json(deployment, measures));
    write_file_atomically(folder.path() + "/state.txt", surfacing_state_text(deployment));
    write_file_atomically(folder.path() + "/replan.dac_history", dac_history_text(deployment));
    write_file_atomically(folder.path() + "/glider.toml", glider_toml(deployment, measures, check_glider(deployment)));
    folder.commit();
    std::printf("%s: %zu data files read (%zu skipped), %zu flight files, %zu dives (%zu clean)%s\n", deployment.glider.c_str(),
                files_read, skipped, deployment.files.size(), measures.dives, measures.clean_dives,
                deployment.has_dr_state ? "" : ", bounded by fixes and depth (no x_dr_state)");
    if (!deployment.missing_sensors.empty()) {
        std::string missing;
        for (const std::string& s : deployment.missing_sensors) missing += " " + s;
        std::printf("sensors in none of the files (their fields left empty):%s\n", missing.c_str());
    }
    std::fputs(measures_text(measures).c_str(), stdout);
    std::printf("outputs in %s/: dives.csv, dives.json, state.txt, replan.dac_history, glider.toml\n", o.out.c_str());
}

}  // namespace

void add_glider_command(CLI::App& app) {
    auto o = std::make_shared<GliderOptions>();
    CLI::App* command = app.add_subcommand(
        "glider", "A Slocum deployment's dives from its own data files (.dbd/.sbd/.dcd...): dives.csv/.json, the "
                  "onboard replanner's state.txt and replan.dac_history, and the glider's measured keys (glider.toml)");
    command->add_option("files", o->inputs,
                        "data files, or folders holding them; 'check' first: replay the clean dives with the vehicle "
                        "model and the DAC estimate (glidepath glider check FILES_OR_DIRS... [--json])")
        ->required();
    command->add_option("--cache", o->caches,
                        "a folder of sensor-list caches (CRC.cac); also searched: beside the files, and cache/, cac/, "
                        "config/ in their folder or its parent")
        ->take_all();
    command->add_option("--out", o->out, "output folder (replaced whole, only when the dives are written)");
    command->add_flag("--json", o->json, "glider check: print one JSON object");
    command->callback([o] { run_glider(*o); });
}

}  // namespace glidepath
