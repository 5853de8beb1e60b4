#include "ingest/unstructured_mesh.hpp"

namespace glidepath {

bool is_fvcom_mesh(const NetcdfFile& file) {
    // Triangles `nv`, element centroids `lonc`/`latc`, sigma layers `siglay`
    // at the nodes `lon`/`lat`.
    const bool triangles = file.has_variable("nv");
    const bool centroids = file.has_variable("lonc") || file.has_variable("latc") || file.has_variable("xc");
    const bool sigma_layers = file.has_variable("siglay");
    return triangles && (centroids || sigma_layers);
}

std::optional<std::string> unstructured_mesh(const NetcdfFile& file) {
    // UGRID: a variable whose cf_role says it is the mesh topology.
    for (const std::string& name : file.variable_names()) {
        const std::optional<std::string> role = file.text_attribute(name, "cf_role");
        if (role && *role == "mesh_topology") {
            return "a UGRID unstructured mesh (mesh topology variable '" + name +
                   "'): velocities on the mesh's faces or nodes, not on a longitude/latitude grid";
        }
    }
    if (is_fvcom_mesh(file)) {
        return std::string("an FVCOM unstructured triangular mesh: u and v at the element centroids (lonc, latc), ") +
               "sigma layers (siglay) and depth (h) at the nodes (lon, lat), triangles in nv";
    }
    return std::nullopt;
}

}  // namespace glidepath
