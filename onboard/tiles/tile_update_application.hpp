// glidepath-onboard --apply-update UPDATE --tile FILE: a forecast update
// applied to the tile on board. The new tile is built in memory from FILE
// and UPDATE (shared/glidepath/tile_update_format.hpp), checked against the
// size and CRC-32 the update names and read whole, and only then replaces
// FILE atomically; on any failure FILE is left as it was and one line on
// stderr says why. Its memory is taken at start-up (this mode plans nothing).
#pragma once

namespace glidepath {

// The exit code (base/onboard_exit_codes.hpp): kOk applied, kBadTile the
// tile cannot be read, kBadUpdate, kWrongBase, kBadResult, kBadRequest (no
// memory), kCannotWrite.
int apply_update_to_tile_file(const char* update_path, const char* tile_path);

}  // namespace glidepath
