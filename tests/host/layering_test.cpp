// The layering, checked on the source tree itself: host/ is split by
// pipeline stage (common, ingest, model, plan, sim, outputs, study, cli) and a
// file includes only its own stage and earlier ones; the host libraries stay
// in their stages (netCDF-C in ingest, PROJ in ingest and outputs, toml++ in
// plan and study, nlohmann-json in outputs and study, CLI11 in cli); onboard/
// is split by concept (base, tiles, ocean, flight, search, replan), its files
// include only their own folder and earlier ones, with no cycle of includes;
// onboard/ and shared/ include nothing of the host. docs/layout.md
// describes the stages and folders. And no source file of host/ or
// onboard/ runs past 500 lines (a newcomer reads one in a sitting).
#include <doctest/doctest.h>

#include <algorithm>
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
const std::vector<std::string> kOnboardFolders = {"base", "tiles", "ocean", "flight", "search", "replan"};

// The place of `name` in `order`, or -1.
int rank_in(const std::vector<std::string>& order, const std::string& name) {
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (order[k] == name) return static_cast<int>(k);
    }
    return -1;
}

int stage_rank(const std::string& stage) { return rank_in(kStages, stage); }

struct SourceFile {
    std::string stage;                  // host stage, or "onboard" / "shared"
    std::string folder;                 // onboard: its concept folder (the key's first part)
    std::vector<std::string> quoted;    // #include "..." targets as written
    std::vector<std::string> angled;    // #include <...> targets
    std::size_t line_count = 0;
};

// Every .hpp/.cpp under host/, onboard/ and shared/, keyed by the path an
// include names it by (host: "stage/file.hpp"; onboard: "folder/file.hpp";
// shared: "glidepath/file.hpp").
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
            if (key.find('/') != std::string::npos) file.folder = key.substr(0, key.find('/'));
            std::ifstream in(entry.path());
            std::string line;
            std::smatch match;
            while (std::getline(in, line)) {
                ++file.line_count;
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
    {"lz4.h", {"ingest"}},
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

// What breaks onboard's layering in `files`: a file outside a concept
// folder, an include of a later folder, an include that is neither onboard
// nor shared, and each cycle of includes (named by one file on it).
std::vector<std::string> onboard_layering_faults(const std::map<std::string, SourceFile>& files) {
    std::vector<std::string> faults;
    for (const auto& [path, file] : files) {
        if (file.stage != "onboard") continue;
        const int rank = rank_in(kOnboardFolders, file.folder);
        if (rank < 0) faults.push_back("onboard/" + path + " is not in a concept folder");
        for (const std::string& target : file.quoted) {
            const auto found = files.find(target);
            if (found == files.end() || (found->second.stage != "onboard" && found->second.stage != "shared")) {
                faults.push_back("onboard/" + path + " includes \"" + target + "\", which is not onboard/FOLDER/... or shared");
            } else if (found->second.stage == "onboard" && rank_in(kOnboardFolders, found->second.folder) > rank) {
                faults.push_back("onboard/" + path + " (" + file.folder + ") includes " + target + " of the later folder " +
                                 found->second.folder);
            }
        }
    }
    // Cycles: a depth-first walk over onboard includes; a file met again
    // while it is still on the walk closes a cycle.
    std::map<std::string, int> state;  // 0 unseen, 1 on the walk, 2 done
    std::vector<std::string> walk;
    const std::function<void(const std::string&)> visit = [&](const std::string& key) {
        state[key] = 1;
        walk.push_back(key);
        for (const std::string& target : files.at(key).quoted) {
            const auto found = files.find(target);
            if (found == files.end() || found->second.stage != "onboard") continue;
            if (state[target] == 1) {
                std::string cycle;
                for (auto at = std::find(walk.begin(), walk.end(), target); at != walk.end(); ++at) cycle += *at + " -> ";
                faults.push_back("onboard include cycle: " + cycle + target);
            } else if (state[target] == 0) {
                visit(target);
            }
        }
        walk.pop_back();
        state[key] = 2;
    };
    for (const auto& [path, file] : files) {
        if (file.stage == "onboard" && state[path] == 0) visit(path);
    }
    return faults;
}

SourceFile onboard_file(const std::string& folder, std::vector<std::string> quoted) {
    SourceFile file;
    file.stage = "onboard";
    file.folder = folder;
    file.quoted = std::move(quoted);
    return file;
}

}  // namespace

TEST_CASE("onboard files live in a concept folder and include only their folder and earlier ones, with no cycle") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    std::size_t onboard_files = 0, folder_qualified = 0;
    for (const auto& [path, file] : files) {
        if (file.stage != "onboard") continue;
        ++onboard_files;
        for (const std::string& target : file.quoted) folder_qualified += files.count(target) ? 1u : 0u;
    }
    CHECK(onboard_files > 50);
    CHECK(folder_qualified > 100);
    const std::vector<std::string> faults = onboard_layering_faults(files);
    for (const std::string& fault : faults) FAIL_CHECK(fault);
    CHECK(faults.empty());
}

TEST_CASE("the onboard layering check finds an upward include, a bare include and a cycle") {
    std::map<std::string, SourceFile> files;
    files["base/a.hpp"] = onboard_file("base", {"glidepath/units.hpp"});
    files["search/b.hpp"] = onboard_file("search", {"base/a.hpp", "search/c.hpp"});
    files["search/c.hpp"] = onboard_file("search", {"search/b.hpp"});
    files["glidepath/units.hpp"].stage = "shared";
    CHECK(onboard_layering_faults(files).size() == 1);  // the cycle b -> c -> b
    files["base/a.hpp"].quoted.push_back("search/b.hpp");  // upward, and a longer cycle
    files["tiles/d.cpp"] = onboard_file("tiles", {"a.hpp"});  // bare: not folder-qualified
    const std::vector<std::string> faults = onboard_layering_faults(files);
    const auto has = [&](const std::string& text) {
        return std::any_of(faults.begin(), faults.end(), [&](const std::string& f) { return f.find(text) != std::string::npos; });
    };
    CHECK(has("onboard/base/a.hpp (base) includes search/b.hpp of the later folder search"));
    CHECK(has("onboard/tiles/d.cpp includes \"a.hpp\", which is not onboard/FOLDER/... or shared"));
    CHECK(has("onboard include cycle: search/b.hpp -> search/c.hpp -> search/b.hpp"));
    CHECK(has("onboard include cycle: base/a.hpp -> search/b.hpp"));
}

TEST_CASE("host files live in a stage folder and include only their stage and earlier ones") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    REQUIRE(files.size() > 40);
    std::size_t host_includes_checked = 0;
    for (const auto& entry : files) {  // (no structured binding: clang cannot capture one in doctest's messages)
        const std::string& path = entry.first;
        const auto& file = entry.second;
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
    for (const auto& entry : files) {  // (no structured binding: clang cannot capture one in doctest's messages)
        const std::string& path = entry.first;
        const auto& file = entry.second;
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
    for (const auto& entry : files) {  // (no structured binding: clang cannot capture one in doctest's messages)
        const std::string& path = entry.first;
        const auto& file = entry.second;
        if (stage_rank(file.stage) < 0) continue;
        const std::set<std::string> reached = closure(path);
        for (const auto& bound : kTransitiveBounds) {
            const auto& bounded = bound.first;
            const auto& stages = bound.second;
            CHECK_MESSAGE((stages.count(file.stage) == 1 || reached.count(bounded) == 0),
                          "host/" << path << " (" << file.stage << ") reaches " << bounded << " through its includes");
        }
    }
    // The bound is real: the tile builder does reach the netCDF wrapper.
    CHECK(closure("ingest/tile_builder.hpp").count("ingest/netcdf_file.hpp") == 1);
}

TEST_CASE("no source file of host/ or onboard/ is over 500 lines") {
    const auto files = read_tree(fs::path(GLIDEPATH_SOURCE_DIR));
    std::vector<std::string> long_files;
    for (const auto& [key, file] : files) {
        if (file.stage != "shared" && file.line_count > 500) long_files.push_back(key + " (" + std::to_string(file.line_count) + " lines)");
    }
    CHECK(files.size() > 100);
    for (const std::string& name : long_files) MESSAGE(name);
    CHECK(long_files.empty());
}
