// Recognises forecasts on unstructured meshes (FVCOM, UGRID), so that FVCOM
// goes to its own converter (fvcom_mesh.hpp) and the rest are refused by
// what they are rather than by what the structured-grid reader then fails
// to find.
#pragma once

#include <optional>
#include <string>

#include "ingest/netcdf_file.hpp"

namespace glidepath {

// A description of the unstructured mesh `file` holds ("an FVCOM triangular
// mesh: ..."), or nothing for a structured grid.
std::optional<std::string> unstructured_mesh(const NetcdfFile& file);

// True if `file` holds an FVCOM mesh (triangles nv with centroids or sigma layers).
bool is_fvcom_mesh(const NetcdfFile& file);

}  // namespace glidepath
