#include "ingest/tile_file.hpp"

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "ingest/tile_content.hpp"

#include "tiles/tile_storage.hpp"

namespace glidepath {

std::string describe_tile_error(const tile::TileError& error) {
    std::string text = std::string(status_name(error.status)) + " in " + tile_section_name(error.section);
    if (error.section == TileSection::block) text += " " + std::to_string(error.block_index);
    return text;
}

LoadedTile load_tile_bytes(std::vector<std::uint8_t> bytes, const std::string& name) {
    LoadedTile loaded;
    loaded.bytes = std::move(bytes);
    tile::TileHeader header;
    tile::TileError error = tile::parse_tile_header(loaded.bytes.data(), loaded.bytes.size(), header);
    if (!error.ok()) throw InputError(name + ": not a valid tile file: " + describe_tile_error(error));
    loaded.storage.resize(tile_storage_bytes(header));
    tile::TileStorage storage;
    std::uint8_t* cursor = loaded.storage.data();
    if (!carve_tile_storage(header, cursor, loaded.storage.data() + loaded.storage.size(), storage)) {
        throw InternalError("tile storage sizing and carving disagree");
    }
    error = tile::load_tile(loaded.bytes.data(), loaded.bytes.size(), storage, loaded.tile);
    if (!error.ok()) throw InputError(name + ": not a valid tile file: " + describe_tile_error(error));
    return loaded;
}

TileContent content_of(const LoadedTile& loaded) {
    const tile::Tile& t = loaded.tile;
    const tile::TileHeader& h = t.header;
    TileContent c;
    c.nx = h.nx;
    c.ny = h.ny;
    c.block_cells = h.block_cells;
    c.origin_x_m = h.origin_x_m;
    c.origin_y_m = h.origin_y_m;
    c.spacing_m = h.spacing_m;
    c.projection_lat0_deg = h.projection_lat0_deg;
    c.projection_lon0_deg = h.projection_lon0_deg;
    c.ellipsoid_a_m = h.ellipsoid_a_m;
    c.ellipsoid_inv_f = h.ellipsoid_inv_f;
    c.projection_k0 = h.projection_k0;
    c.velocity_step_m_s = h.velocity_step_m_s;
    c.max_quantisation_error_m_s = h.max_quantisation_error_m_s;
    c.rms_quantisation_error_m_s = h.rms_quantisation_error_m_s;
    c.created_utc_s = h.created_utc_s;
    c.source_label = h.source_label;
    c.times_utc_s.assign(t.times_utc_s, t.times_utc_s + h.nt);
    c.depths_m.assign(t.depths_m, t.depths_m + h.nz);
    c.valid_levels.assign(t.valid_levels, t.valid_levels + h.cell_count());
    c.samples.assign(t.samples, t.samples + h.sample_count());
    return c;
}

LoadedTile load_tile_file(const std::string& path) { return load_tile_bytes(read_file_bytes(path), path); }

}  // namespace glidepath
