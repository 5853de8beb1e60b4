#include "glidepath/status.hpp"

namespace glidepath {

const char* status_name(Status status) {
    switch (status) {
        case Status::ok: return "ok";
        case Status::tile_bad_magic: return "tile_bad_magic";
        case Status::tile_unsupported_version: return "tile_unsupported_version";
        case Status::tile_truncated: return "tile_truncated";
        case Status::tile_crc_mismatch: return "tile_crc_mismatch";
        case Status::tile_inconsistent_sizes: return "tile_inconsistent_sizes";
        case Status::tile_corrupt_block: return "tile_corrupt_block";
        case Status::capacity_too_small: return "capacity_too_small";
        case Status::invalid_parameters: return "invalid_parameters";
    }
    return "unknown_status";
}

const char* tile_section_name(TileSection section) {
    switch (section) {
        case TileSection::none: return "none";
        case TileSection::header: return "header";
        case TileSection::axes: return "axes";
        case TileSection::levels: return "levels";
        case TileSection::directory: return "directory";
        case TileSection::block: return "block";
        case TileSection::basis: return "basis";
    }
    return "unknown_section";
}

}  // namespace glidepath
