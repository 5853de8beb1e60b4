// A deployment of ../shared/data/gliders for the host tests: every data file
// under a folder, its sensor-list caches in another.
#pragma once

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "fixture_paths.hpp"
#include "ingest/slocum_data_file.hpp"
#include "ingest/slocum_dives.hpp"

namespace glidepath::test {

// The dives of every readable data file under gliders/`relative` (osu684's
// refused G3 science files are passed over: docs/glider-data.md).
inline slocum::Deployment glider_deployment(const std::string& relative, const std::string& cache) {
    const std::string dir = shared_data_dir() + "/gliders/" + relative;
    REQUIRE_MESSAGE(std::filesystem::exists(dir), "missing shared data folder " << dir << " (CI always has ../shared/data)");
    std::vector<slocum::DataFile> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file() || !slocum::is_data_file_name(entry.path().string())) continue;
        try {
            files.push_back(slocum::read_data_file(entry.path().string(), {shared_data_dir() + "/gliders/" + cache}));
        } catch (const InputError&) {
        }
    }
    return slocum::extract_dives(files);
}

}  // namespace glidepath::test
