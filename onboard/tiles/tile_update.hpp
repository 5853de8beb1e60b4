// Applying a tile update (shared/glidepath/tile_update_format.hpp) on board:
// the newer tile built in caller memory from the base tile and the update,
// and verified, before anything replaces the base. No heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tiles/tile_reader.hpp"

namespace glidepath {

enum class UpdateStatus : std::uint8_t {
    applied = 0,
    bad_update,          // not an update, truncated, or a CRC that does not match
    wrong_base,          // made for another tile than the one given
    bad_result,          // the built tile is not the one the update names, or does not read
    capacity_too_small,  // the caller's memory is smaller than the update says it needs
};

const char* update_status_name(UpdateStatus status);

struct UpdateOutcome {
    UpdateStatus status = UpdateStatus::bad_update;
    const char* what = "";  // a fixed description of the check that failed
    tile::TileError tile_error;  // for bad_result: what the reader said

    bool ok() const { return status == UpdateStatus::applied; }
};

// The result tile's size and header as the update names them (size 0 and
// false for an update whose header or prefix is bad).
bool update_result_header(const std::uint8_t* update, std::size_t update_size, std::size_t& result_size,
                          tile::TileHeader& result_header);

// Builds the result of `update` against `base` into `result` (capacity at
// least the result size) and verifies it with `verify` (sized by
// tile_storage.hpp for the result header: scratch only is used).
UpdateOutcome apply_tile_update(const std::uint8_t* base, std::size_t base_size, const std::uint8_t* update,
                                std::size_t update_size, std::uint8_t* result, std::size_t result_capacity,
                                const tile::TileStorage& verify);

}  // namespace glidepath
