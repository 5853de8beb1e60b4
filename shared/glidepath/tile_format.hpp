// The glidepath tile file format, versions 1 and 2: the one definition that
// the host writer and the onboard reader both include. docs/tile-format.md
// explains it in prose; this header is normative. Version 1 (lossless fixed
// point, blocks coded step after step) is described first; version 2 (the
// budgeted representation: depth modes, a time basis of knots and tidal
// harmonics, coefficients per block and knot) after it, from "Version 2".
//
// All integers and floats are little-endian; there is no padding beyond what
// is listed. A file is, in order:
//
//   header     kHeaderSizeBytes bytes, fixed layout below, CRC-32 in its last 4
//   axes       nt x int64 time_utc_s (strictly ascending), then
//              nz x float32 depth_m (positive down, strictly ascending)
//   levels     valid_level_count of each cell, row-major (index y*nx + x),
//              run-length coded as pairs {LEB128 run length >= 1, uint8
//              value} whose runs add up to exactly nx*ny: 0 = land (not
//              navigable); k = levels 0..k-1 hold data, so the deepest valid
//              depth of the cell is depth_m[k-1]
//   directory  block_count x {uint32 offset, uint32 size_bytes, uint32 crc32}
//   blocks     the current data, one independently decodable bit stream per
//              spatial block of block_cells x block_cells grid cells
//
// Every section carries a CRC-32 (zlib's), the header's over its own first
// kHeaderCrcOffset bytes, the others in the header or the directory, so a
// reader can verify or replace one block without touching the rest.
//
// Velocities are fixed point: value_m_s = sample * velocity_step_m_s, int16
// samples. u and v are the current's components along the tile's own x and y
// axes (grid east and grid north of the transverse Mercator frame), i.e. true
// east/north rotated by the meridian convergence at each cell, so a planner
// working in x/y uses them as they are (docs/tile-format.md).
//
// Block bit stream (LSB-first within each byte). For t in 0..nt-1, for z in
// 0..nz-1, for component c in {u, v}: if no cell of the block has
// valid_level_count > z the plane is absent. Otherwise:
//   1 bit   field: 0 = the samples, 1 = the difference from the same cell at
//           t-1 (only allowed when t > 0)
//   1 bit   predictor: 0 = median edge detector, 1 = planar (a + b - c)
//   4 bits  Rice parameter k
//   then, for each valid cell in raster order (y, then x), the residual
//   r = field - predict_from_neighbours(...), zigzag-mapped to
//   n, coded as Rice(k): q = n >> k; q < kRiceEscapeQuotient: q one-bits, a
//   zero-bit, then the k low bits of n; else kRiceEscapeQuotient one-bits then
//   n in kRiceEscapeBits raw bits.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glidepath::tile {

inline constexpr std::uint8_t kMagic[8] = {'G', 'L', 'I', 'D', 'T', 'I', 'L', 'E'};
inline constexpr std::uint16_t kFormatVersion = 1;          // lossless, step after step
inline constexpr std::uint16_t kBudgetedFormatVersion = 2;  // depth modes x time basis
inline constexpr std::size_t kHeaderSizeBytes = 256;

// Header field offsets (bytes from the start of the file).
namespace offset {
inline constexpr std::size_t magic = 0;                  // 8 bytes
inline constexpr std::size_t format_version = 8;         // uint16
inline constexpr std::size_t header_size = 10;           // uint16, = kHeaderSizeBytes
inline constexpr std::size_t flags = 12;                 // uint32, 0 in version 1
inline constexpr std::size_t nx = 16;                    // uint32 cells along x (east)
inline constexpr std::size_t ny = 20;                    // uint32 cells along y (north)
inline constexpr std::size_t nz = 24;                    // uint16 depth levels
inline constexpr std::size_t nt = 26;                    // uint16 time steps
inline constexpr std::size_t block_cells = 28;           // uint16 block edge, cells
inline constexpr std::size_t reserved_30 = 30;           // uint16, 0
inline constexpr std::size_t origin_x_m = 32;            // float64 x of cell (0,0) centre
inline constexpr std::size_t origin_y_m = 40;            // float64 y of cell (0,0) centre
inline constexpr std::size_t spacing_m = 48;             // float64 cell size, x and y
inline constexpr std::size_t projection_kind = 56;       // uint32, ProjectionKind
inline constexpr std::size_t reserved_60 = 60;           // uint32, 0
inline constexpr std::size_t projection_lat0_deg = 64;   // float64
inline constexpr std::size_t projection_lon0_deg = 72;   // float64
inline constexpr std::size_t ellipsoid_a_m = 80;         // float64 semi-major axis
inline constexpr std::size_t ellipsoid_inv_f = 88;       // float64 inverse flattening
inline constexpr std::size_t projection_k0 = 96;         // float64 central scale factor
inline constexpr std::size_t velocity_step_m_s = 104;    // float64 fixed-point quantum
inline constexpr std::size_t max_quantisation_error_m_s = 112;  // float64, measured at write
inline constexpr std::size_t created_utc_s = 120;        // int64 when the file was written
inline constexpr std::size_t axes_offset = 128;          // uint32
inline constexpr std::size_t axes_size = 132;            // uint32
inline constexpr std::size_t axes_crc = 136;             // uint32
inline constexpr std::size_t levels_offset = 140;        // uint32
inline constexpr std::size_t levels_size = 144;          // uint32
inline constexpr std::size_t levels_crc = 148;           // uint32
inline constexpr std::size_t directory_offset = 152;     // uint32
inline constexpr std::size_t directory_size = 156;       // uint32
inline constexpr std::size_t directory_crc = 160;        // uint32
inline constexpr std::size_t file_size = 164;            // uint32 total bytes
inline constexpr std::size_t rms_quantisation_error_m_s = 168;  // float64, measured at write
inline constexpr std::size_t source_label = 176;         // kSourceLabelBytes, NUL padded
inline constexpr std::size_t reserved_224 = 224;         // 28 bytes, 0 in version 1
// Version 2 only (the version-1 reserved bytes 224..251):
inline constexpr std::size_t basis_offset = 224;         // uint32
inline constexpr std::size_t basis_size = 228;           // uint32
inline constexpr std::size_t basis_crc = 232;            // uint32
inline constexpr std::size_t knot_count = 236;           // uint16 time knots
inline constexpr std::size_t mode_count = 238;           // uint8 depth modes M, 1..nz
inline constexpr std::size_t frequency_count = 239;      // uint8 harmonic frequencies F, 0..kMaxFrequencies
inline constexpr std::size_t coefficient_step_m_s = 240; // float64 quantum of the coefficients
inline constexpr std::size_t spatial_factor = 248;       // uint8 source cells per tile cell along x and y (information)
inline constexpr std::size_t reserved_249 = 249;         // 3 bytes, 0
inline constexpr std::size_t header_crc = 252;           // uint32 CRC of bytes [0, 252)
}  // namespace offset

inline constexpr std::size_t kSourceLabelBytes = 48;
inline constexpr std::size_t kHeaderCrcOffset = offset::header_crc;
inline constexpr std::size_t kDirectoryEntryBytes = 12;

enum class ProjectionKind : std::uint32_t {
    transverse_mercator = 1,
};

// Limits a version-1 reader enforces (beyond them a file is inconsistent).
inline constexpr std::uint32_t kMaxCellsPerAxis = 1u << 15;
inline constexpr std::uint16_t kMaxDepthLevels = 255;  // valid_level_count is uint8
inline constexpr std::uint16_t kMaxBlockCells = 256;

// Sample value marking "no data" in decoded arrays (never written to a block).
inline constexpr std::int16_t kNoDataSample = INT16_MIN;
inline constexpr std::int32_t kMaxAbsSample = 32767;

// Rice code escape: quotients this large are sent as raw bits instead.
inline constexpr std::uint32_t kRiceEscapeQuotient = 24;
// Zigzag code of the largest residual: a temporal planar prediction spans
// 4 x 65534, so residuals need 19 bits signed, 19 bits as zigzag codes.
inline constexpr std::uint32_t kRiceEscapeBits = 20;
inline constexpr std::uint32_t kRiceParameterBits = 4;

// Maps a signed residual to an unsigned code: 0,-1,1,-2,2... -> 0,1,2,3,4...
inline std::uint32_t zigzag_encode(std::int32_t value) {
    return (static_cast<std::uint32_t>(value) << 1) ^ static_cast<std::uint32_t>(value >> 31);
}

// Inverse of zigzag_encode.
inline std::int32_t zigzag_decode(std::uint32_t code) {
    return static_cast<std::int32_t>(code >> 1) ^ -static_cast<std::int32_t>(code & 1u);
}

// Predicts a plane value from already-coded neighbours (left a, up b, up-left
// c), each present only if that cell is valid. With all three present: the
// planar a + b - c (exact on smooth, resampled fields) or the LOCO-I median
// edge detector (robust at fronts); else the mean of those present, else 0.
// Encoder and decoder call this same function.
inline std::int32_t predict_from_neighbours(bool planar, bool has_a, std::int32_t a, bool has_b, std::int32_t b,
                                            bool has_c, std::int32_t c) {
    if (has_a && has_b && has_c) {
        if (planar) return a + b - c;
        const std::int32_t lo = a < b ? a : b;
        const std::int32_t hi = a < b ? b : a;
        if (c >= hi) return lo;
        if (c <= lo) return hi;
        return a + b - c;
    }
    if (has_a && has_b) return (a + b) >> 1;
    if (has_a) return a;
    if (has_b) return b;
    return 0;
}

// Index of a decoded sample: time t, level z, cell (x, y), component c (0 = u
// east, 1 = v north), in a tile of nx*ny cells and nz levels.
inline std::size_t sample_index(std::size_t t, std::size_t z, std::size_t y, std::size_t x, std::size_t c,
                                std::size_t nx, std::size_t ny, std::size_t nz) {
    return ((((t * nz + z) * ny + y) * nx + x) << 1) + c;
}

// ---------------------------------------------------------------------------
// Version 2: the budgeted tile. The header is version 1's with the version-2
// fields above; velocity_step_m_s is the quantum of the decoded samples and
// max/rms_quantisation_error_m_s are the representation's measured error
// against the full tile it was made from. A file is, in order:
//
//   header     as above
//   axes       as version 1: the times and depths the decoded tile has
//   levels     as version 1
//   basis      knot_count x int64 knot_utc_s (strictly ascending; the first
//              <= times[0], the last >= times[nt-1]), then frequency_count x
//              float64 angular frequency (rad/s, > 0), then nz x mode_count
//              float32 depth modes Z[z][m] (row-major, z then m)
//   directory  block_count x knot_count x {uint32 offset, uint32 size, uint32
//              crc32}, entry (block b, knot j) at index b * knot_count + j
//   chunks     one bit stream per (block, knot): that knot's coefficients
//
// The current at cell (x, y), level z < valid_level_count, time t, component
// c (u, v along x, y as in version 1) is, with the knot interval
// knot[j] <= t <= knot[j+1] and hat weights h_j = (knot[j+1] - t) /
// (knot[j+1] - knot[j]), h_j+1 = 1 - h_j:
//
//   value(t, z) = coefficient_step_m_s * sum_m Z[z][m] * sum_{i in j, j+1} h_i
//                 * 2^s_i * sum_k g_k(t) * a[i][k][m][c](x, y)
//
// over modes m < min(mode_count, valid_level_count), terms k of
// term_count(F) = 1 + 2F: g_0 = 1, g_2f+1 = cos(w_f t), g_2f+2 = sin(w_f t)
// with t in UTC seconds since 1970 (so the basis is the same from one
// forecast run to the next). The decoder rounds value / velocity_step_m_s to
// the int16 samples of a version-1 decoded tile.
//
// Chunk bit stream (LSB-first): 4 bits step shift s (the chunk's
// coefficients are in units of coefficient_step_m_s * 2^s: an update may
// send a chunk coarser than the rest), then for k in 0..terms-1, m in
// 0..mode_count-1, c in {u, v}: if no cell of the block has valid_level_count > m the plane is
// absent. Otherwise its first bit is 1 for a plane of zeros (nothing more
// follows), else 0 and then, as in version 1, the planar/median predictor
// bit, a 4-bit Rice parameter and the residuals of the block's cells with
// valid_level_count > m, raster order. |a| <= kMaxAbsSample.
inline constexpr std::uint16_t kMaxKnots = 4096;
inline constexpr std::uint8_t kMaxFrequencies = 4;
inline constexpr std::uint32_t kStepShiftBits = 4;

// Terms per knot for F harmonic frequencies: the constant, then a cosine and
// a sine per frequency.
inline constexpr std::size_t term_count(std::size_t frequency_count) { return 1u + 2u * frequency_count; }

// Directory index of (block, knot) in a version-2 file.
inline std::size_t chunk_index(std::size_t block, std::size_t knot, std::size_t knot_count) {
    return block * knot_count + knot;
}

}  // namespace glidepath::tile
