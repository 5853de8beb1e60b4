#include "tiles/tile_update_application.hpp"

#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "base/file_replacement.hpp"
#include "base/memory_carving.hpp"
#include "base/onboard_exit_codes.hpp"
#include "base/text_buffer.hpp"
#include "base/whole_files.hpp"
#include "glidepath/crc32.hpp"
#include "tiles/tile_reader.hpp"
#include "tiles/tile_update.hpp"

namespace glidepath {

namespace {

// A start-up heap block, released on every way out.
struct HeapBlock {
    std::uint8_t* bytes = nullptr;
    ~HeapBlock() { std::free(bytes); }
};

// Reads a whole file into a new heap block of its size (start-up only).
bool read_into_block(const char* path, HeapBlock& block, std::size_t& size) {
    struct stat info {};
    if (::stat(path, &info) != 0 || info.st_size <= 0 || info.st_size > (static_cast<off_t>(1) << 30)) return false;
    size = static_cast<std::size_t>(info.st_size);
    block.bytes = static_cast<std::uint8_t*>(std::malloc(size));
    return block.bytes != nullptr && read_whole_file(path, reinterpret_cast<char*>(block.bytes), size) == static_cast<long>(size);
}

}  // namespace

int apply_update_to_tile_file(const char* update_path, const char* tile_path) {
    const auto refuse = [&](int code, const char* reason) {
        (void)std::fprintf(stderr, "glidepath-onboard update=failed exit=%d tile=%s reason=\"%s\" (the tile is unchanged)\n", code,
                           tile_path, reason);
        return code;
    };
    HeapBlock base, update;
    std::size_t base_size = 0, update_size = 0;
    if (!read_into_block(tile_path, base, base_size)) return refuse(kBadTile, "cannot read the tile");
    if (!read_into_block(update_path, update, update_size)) return refuse(kBadUpdate, "cannot read the update");
    std::size_t result_size = 0;
    tile::TileHeader result_header;
    if (!update_result_header(update.bytes, update_size, result_size, result_header)) {
        return refuse(kBadUpdate, "not a valid tile update (header, sizes or CRC)");
    }
    HeapBlock result, scratch;
    const std::size_t scratch_size = tile::tile_scratch_bytes(result_header) + 16;
    result.bytes = static_cast<std::uint8_t*>(std::malloc(result_size));
    scratch.bytes = static_cast<std::uint8_t*>(std::malloc(scratch_size));
    if (result.bytes == nullptr || scratch.bytes == nullptr) return refuse(kBadRequest, "cannot reserve memory for the new tile");
    tile::TileStorage verify;
    std::uint8_t* cursor = scratch.bytes;
    verify.scratch = reinterpret_cast<std::uint8_t*>(carve<std::int64_t>(cursor, scratch.bytes + scratch_size, (scratch_size - 16) / 8));
    verify.scratch_capacity = (scratch_size - 16) / 8 * 8;
    const UpdateOutcome applied = apply_tile_update(base.bytes, base_size, update.bytes, update_size, result.bytes, result_size, verify);
    if (!applied.ok()) {
        char reason[240];
        TextBuffer text(reason, sizeof reason);
        text.append("%s: %s", update_status_name(applied.status), applied.what);
        if (applied.status == UpdateStatus::bad_result && !applied.tile_error.ok()) {
            text.append(" (%s in %s %u)", status_name(applied.tile_error.status), tile_section_name(applied.tile_error.section),
                        applied.tile_error.block_index);
        }
        const int code = applied.status == UpdateStatus::wrong_base ? kWrongBase
                         : applied.status == UpdateStatus::bad_result ? kBadResult
                         : applied.status == UpdateStatus::capacity_too_small ? kBadRequest
                                                                               : kBadUpdate;
        return refuse(code, reason);
    }
    if (!replace_file_atomically(tile_path, result.bytes, result_size).ok()) return refuse(kCannotWrite, "cannot replace the tile");
    (void)std::fprintf(stderr, "glidepath-onboard update=applied tile=%s crc=%08x->%08x bytes=%zu->%zu update_bytes=%zu\n", tile_path,
                       crc32(base.bytes, base_size), crc32(result.bytes, result_size), base_size, result_size, update_size);
    return kOk;
}

}  // namespace glidepath
