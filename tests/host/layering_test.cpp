// The host's layering, checked on the source tree itself: host/ is split by
// pipeline stage (common, ingest, model, plan, sim, outputs, study, cli) and a
// file includes only its own stage and earlier ones; the host libraries stay
// in their stages (netCDF-C in ingest, PROJ in ingest and outputs, toml++ in
// plan and study, nlohmann-json in outputs and study, CLI11 in cli); onboard/
// and shared/ include
// nothing of the host. docs/host-layout.md describes the stages.
#include <doctest/doctest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kStages = {"common", "ingest", "model", "plan", "sim", "outputs", "study", "cli"};

int stage_rank(const std::string& stage) {
    for (std::size_t k = 0; k < kStages.size(); ++k) {
        if (kStages[k] == stage) return static_cast<int>(k);
    }
    return -1;
}

struct SourceFile {
    std::string stage;                  // host stage, or "onboard" / "shared"
    std::vector<std::string> quoted;    // #include "..." targets as written
    std::vector<std::string> angled;    // #include <...> targets
};

// Every .hpp/.cpp under host/, onboard/ and shared/, keyed by the path an
// include names it by (host: "stage/file.hpp"; onboard: "file.hpp"; shared:
// "glidepath/file.hpp").
std::map<std::string, SourceFile> read_tree(const fs::path& top) {
    std::map<std::string, SourceFile> files;
    const std::regex include_line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    const auto add = [&](const fs::path& root, const std::string& stage_of_root) {
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
            const std::string key = fs::relative(entry.path(), root).generic_string();
            SourceFile file;
            file.stage = stage_of_root.empty() ? key.substr(0, key.find('/')) : stage_of_root;
            std::ifstream in(entry.path());
            std::string line;
            std::smatch match;
            while (std::getline(in, line)) {
                if (!std::regex_search(line, match, include_line)) continue;
                (match[1] == "\"" ? file.quoted : file.angled).push_back(match[2]);
            }
            files[key] = file;
        }
    };
    add(top / "host", "");
    add(top / "onboard", "onboard");
    add(top / "shared", "shared");
    return files;
}

// The host library headers each stage may include, and the stages allowed.
const std::map<std::string, std::set<std::string>> kLibraryStages = {
    {"netcdf.h", {"ingest"}},
    {"proj.h", {"ingest", "outputs"}},
    {"toml++/toml.h", {"plan", "study"}},
    {"nlohmann/json.hpp", {"outputs", "study"}},
    {"CLI/CLI.hpp", {"cli"}},
};

// Headers whose reach is bounded transitively: no file of a stage outside
// the set may reach them through any chain of includes (cli, the composition
// root, may include ingest's public headers).
const std::map<std::string, std::set<std::string>> kTransitiveBounds = {
    {"ingest/netcdf_file.hpp", {"ingest", "cli"}},
    {"ingest/forecast_source.hpp", {"ingest", "cli"}},
    {"ingest/proj_transform.hpp", {"ingest", "outputs", "cli"}},
};

}  // namespace

TEST_CASE("host files live in a stage folder and include only their stage and earlier ones") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    REQUIRE(files.size() > 40);
    std::size_t host_includes_checked = 0;
    for (const auto& [path, file] : files) {
        if (file.stage == "onboard" || file.stage == "shared") continue;
        INFO(path);
        CHECK_MESSAGE(stage_rank(file.stage) >= 0, "host/" << path << " is not in a stage folder");
        for (const std::string& target : file.quoted) {
            const auto found = files.find(target);
            REQUIRE_MESSAGE(found != files.end(), "host/" << path << " includes \"" << target
                                                          << "\", which is neither host/STAGE/..., onboard/ nor shared/");
            if (found->second.stage == "onboard" || found->second.stage == "shared") continue;
            ++host_includes_checked;
            CHECK_MESSAGE(stage_rank(found->second.stage) <= stage_rank(file.stage),
                          "host/" << path << " (" << file.stage << ") includes " << target << " of the later stage "
                                  << found->second.stage);
        }
    }
    CHECK(host_includes_checked > 50);
}

TEST_CASE("host libraries appear only in their stages, and never on board") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    std::map<std::string, int> seen;
    for (const auto& [path, file] : files) {
        for (const std::string& target : file.angled) {
            const auto library = kLibraryStages.find(target);
            if (library == kLibraryStages.end()) continue;
            ++seen[target];
            CHECK_MESSAGE(library->second.count(file.stage) == 1,
                          path << " (" << file.stage << ") includes <" << target << ">, allowed only in its stages");
        }
        if (file.stage == "onboard" || file.stage == "shared") {
            for (const std::string& target : file.quoted) {
                const auto found = files.find(target);
                const bool own = found != files.end() && (found->second.stage == "onboard" || found->second.stage == "shared");
                CHECK_MESSAGE(own, file.stage << "/" << path << " includes \"" << target << "\", which is not onboard or shared");
            }
        }
    }
    // The check above must have had something to look at.
    CHECK(seen["netcdf.h"] >= 1);
    CHECK(seen["proj.h"] >= 1);
    CHECK(seen["CLI/CLI.hpp"] >= 1);
}

TEST_CASE("netCDF and PROJ wrappers are not reached through later stages' headers") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    // Transitive closure of host includes from each host file.
    std::map<std::string, std::set<std::string>> reach;
    const std::function<const std::set<std::string>&(const std::string&)> closure =
        [&](const std::string& key) -> const std::set<std::string>& {
        auto cached = reach.find(key);
        if (cached != reach.end()) return cached->second;
        std::set<std::string>& out = reach[key];  // empty while visiting: include guards make cycles harmless
        const auto file = files.find(key);
        if (file == files.end()) return out;
        for (const std::string& target : file->second.quoted) {
            if (files.count(target) == 0 || out.count(target)) continue;
            out.insert(target);
            const std::set<std::string> below = closure(target);
            out.insert(below.begin(), below.end());
        }
        return reach[key];
    };
    for (const auto& [path, file] : files) {
        if (stage_rank(file.stage) < 0) continue;
        const std::set<std::string> reached = closure(path);
        for (const auto& [bounded, stages] : kTransitiveBounds) {
            CHECK_MESSAGE((stages.count(file.stage) == 1 || reached.count(bounded) == 0),
                          "host/" << path << " (" << file.stage << ") reaches " << bounded << " through its includes");
        }
    }
    // The bound is real: the tile builder does reach the netCDF wrapper.
    CHECK(closure("ingest/tile_builder.hpp").count("ingest/netcdf_file.hpp") == 1);
}
