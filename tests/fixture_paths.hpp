// Where tests find data: configured by CMake, never guessed from the
// working directory.
#pragma once

#include <string>

namespace glidepath::test {

inline std::string fixtures_dir() { return GLIDEPATH_FIXTURES_DIR; }
inline std::string shared_data_dir() { return GLIDEPATH_SHARED_DATA_DIR; }
inline std::string fixture_tile(const std::string& name) { return fixtures_dir() + "/tiles/" + name + ".tile"; }

}  // namespace glidepath::test
