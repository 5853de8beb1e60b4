#include "ingest/tile_file.hpp"

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "tile_storage.hpp"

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

LoadedTile load_tile_file(const std::string& path) { return load_tile_bytes(read_file_bytes(path), path); }

}  // namespace glidepath
