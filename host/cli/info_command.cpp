// glidepath info: describe a tile file, or a tile update.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <memory>

#include "cli/commands.hpp"
#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "glidepath/little_endian.hpp"
#include "glidepath/tile_update_format.hpp"
#include "ingest/tile_file.hpp"
#include "ingest/tile_summary.hpp"
#include "tiles/tile_update.hpp"

namespace glidepath {

namespace {

// A tile update's header: what it was made for and what it makes.
void describe_update(const std::vector<std::uint8_t>& bytes, const std::string& path) {
    std::size_t result_size = 0;
    tile::TileHeader result;
    if (!update_result_header(bytes.data(), bytes.size(), result_size, result)) {
        throw InputError(path + ": not a valid tile update (header, sizes or CRC)");
    }
    namespace u = tile_update;
    const std::uint8_t* h = bytes.data();
    std::size_t sent = 0;
    const std::uint32_t chunks = le::load_u32(h + u::offset::chunk_count);
    const std::uint8_t* sources = h + u::kUpdateHeaderBytes + le::load_u32(h + u::offset::prefix_size);
    for (std::uint32_t i = 0; i < chunks; ++i) sent += le::load_u32(sources + 4u * i) == u::kChunkInUpdate;
    std::printf("file:         %s (%zu bytes)\n", path.c_str(), bytes.size());
    std::printf("format:       glidepath tile update v%u, CRCs verified\n", le::load_u16(h + u::offset::format_version));
    std::printf("for the tile: %u bytes, file CRC-32 %08x (glidepath info on it prints both)\n", le::load_u32(h + u::offset::base_size),
                le::load_u32(h + u::offset::base_crc));
    const std::uint8_t* prefix = h + u::kUpdateHeaderBytes;
    std::printf("makes:        a version-%u tile of %zu bytes, file CRC-32 %08x, tile id %08x, %u x %u cells, %u steps\n",
                result.format_version, result_size, le::load_u32(h + u::offset::result_crc),
                le::load_u32(prefix + tile::offset::header_crc), result.nx, result.ny, result.nt);
    std::printf("chunks:       %zu of %u sent, the rest reused from the tile; measured against the forecast it carries: max %.2f cm/s, "
                "rms %.2f cm/s\n",
                sent, chunks, 100 * result.max_quantisation_error_m_s, 100 * result.rms_quantisation_error_m_s);
}

}  // namespace

void add_info_command(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand("info", "Validate a tile file (or a tile update) and print its header, coverage and errors");
    command->add_option("tile", *path, "tile file, or tile update")->required();
    command->callback([path] {
        const std::vector<std::uint8_t> bytes = read_file_bytes(*path);
        if (bytes.size() >= sizeof tile_update::kMagic && std::memcmp(bytes.data(), tile_update::kMagic, sizeof tile_update::kMagic) == 0) {
            describe_update(bytes, *path);
            return;
        }
        const LoadedTile loaded = load_tile_bytes(bytes, *path);
        std::fputs(summarise_tile(loaded, *path).c_str(), stdout);
    });
}

}  // namespace glidepath
