#include "ingest/tile_file.hpp"

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"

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
    loaded.times_utc_s.resize(header.nt);
    loaded.depths_m.resize(header.nz);
    loaded.valid_levels.resize(header.cell_count());
    loaded.samples.resize(header.sample_count());
    tile::TileStorage storage;
    storage.times_utc_s = loaded.times_utc_s.data();
    storage.time_capacity = loaded.times_utc_s.size();
    storage.depths_m = loaded.depths_m.data();
    storage.depth_capacity = loaded.depths_m.size();
    storage.valid_levels = loaded.valid_levels.data();
    storage.cell_capacity = loaded.valid_levels.size();
    storage.samples = loaded.samples.data();
    storage.sample_capacity = loaded.samples.size();
    error = tile::load_tile(loaded.bytes.data(), loaded.bytes.size(), storage, loaded.tile);
    if (!error.ok()) throw InputError(name + ": not a valid tile file: " + describe_tile_error(error));
    return loaded;
}

LoadedTile load_tile_file(const std::string& path) { return load_tile_bytes(read_file_bytes(path), path); }

}  // namespace glidepath
