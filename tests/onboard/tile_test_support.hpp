// Test helpers around the onboard tile reader: own the memory a tile needs,
// and convert between tile cells, lat/lon and east/north currents.
#pragma once

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tiles/tile_reader.hpp"
#include "base/transverse_mercator.hpp"
#include "tiles/tile_frame.hpp"
#include "tiles/tile_storage.hpp"

namespace glidepath::test {

inline std::vector<std::uint8_t> read_bytes(const std::string& path) {
    std::ifstream stream(path, std::ios::binary);
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
}

// A decoded tile with its storage.
struct OwnedTile {
    std::vector<std::uint8_t> storage;  // tile_storage.hpp
    tile::Tile tile;
    tile::TileError error;
};

inline OwnedTile load_owned(const std::vector<std::uint8_t>& bytes) {
    OwnedTile owned;
    tile::TileHeader header;
    owned.error = tile::parse_tile_header(bytes.data(), bytes.size(), header);
    if (!owned.error.ok()) return owned;
    owned.storage.resize(tile_storage_bytes(header));
    std::uint8_t* cursor = owned.storage.data();
    tile::TileStorage storage;
    if (!carve_tile_storage(header, cursor, owned.storage.data() + owned.storage.size(), storage)) {
        owned.error.status = Status::capacity_too_small;
        return owned;
    }
    owned.error = tile::load_tile(bytes.data(), bytes.size(), storage, owned.tile);
    return owned;
}

inline TransverseMercator projection_of(const tile::TileHeader& h) {
    return tile_frame(h);
}

// Rotates a true east/north vector at `where` into the tile's x/y axes.
inline void east_north_to_plane(const TransverseMercator& tm, GeoPoint where, double east, double north, double& x,
                                double& y) {
    const double step = 1e-5;
    const PlanePoint p = tm.forward(where);
    const PlanePoint pe = tm.forward(GeoPoint{where.lat_deg, where.lon_deg + step});
    const PlanePoint pn = tm.forward(GeoPoint{where.lat_deg + step, where.lon_deg});
    const double le = std::hypot(pe.x_m - p.x_m, pe.y_m - p.y_m), ln = std::hypot(pn.x_m - p.x_m, pn.y_m - p.y_m);
    x = east * (pe.x_m - p.x_m) / le + north * (pn.x_m - p.x_m) / ln;
    y = east * (pe.y_m - p.y_m) / le + north * (pn.y_m - p.y_m) / ln;
}

// Samples of `part` (window `w` of a tile) that differ from the same
// samples of `whole`.
inline std::size_t window_mismatches(const tile::Tile& part, const tile::TileWindow& w, const tile::Tile& whole) {
    const tile::TileHeader& h = whole.header;
    std::size_t mismatches = 0;
    for (std::size_t t = 0; t < w.nt; ++t) {
        for (std::size_t z = 0; z < h.nz; ++z) {
            for (std::size_t y = 0; y < w.ny; ++y) {
                for (std::size_t x = 0; x < w.nx; ++x) {
                    for (std::size_t c = 0; c < 2; ++c) {
                        mismatches += part.samples[tile::sample_index(t, z, y, x, c, w.nx, w.ny, h.nz)] !=
                                      whole.samples[tile::sample_index(w.t0 + t, z, w.y0 + y, w.x0 + x, c, h.nx, h.ny, h.nz)];
                    }
                }
            }
        }
    }
    return mismatches;
}

}  // namespace glidepath::test
