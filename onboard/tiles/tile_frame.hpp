// The local metric frame a tile's header defines: its transverse Mercator
// projection. The one place a header's projection fields become a frame.
#pragma once

#include "tiles/tile_reader.hpp"
#include "base/transverse_mercator.hpp"

namespace glidepath {

inline TransverseMercator tile_frame(const tile::TileHeader& header) {
    return TransverseMercator(header.projection_lat0_deg, header.projection_lon0_deg, header.ellipsoid_a_m,
                              header.ellipsoid_inv_f, header.projection_k0);
}

}  // namespace glidepath
