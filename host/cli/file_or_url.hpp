// The command-line check for a forecast input: an existing file, or an
// http(s):// URL (fetched later into the cache, or for OPeNDAP passed to
// netCDF-C; ingest/remote_file.hpp).
#pragma once

#include <CLI/CLI.hpp>

#include "ingest/remote_file.hpp"

namespace glidepath {

inline CLI::Validator file_or_url() {
    return CLI::Validator(
        [](std::string& input) { return is_url(input) ? std::string() : CLI::ExistingFile(input); }, "FILE|URL");
}

}  // namespace glidepath
