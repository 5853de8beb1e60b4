#include "ingest/gshhg_coastline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sys/stat.h>

#include "common/input_error.hpp"
#include "ingest/netcdf_file.hpp"

namespace glidepath {

namespace {

constexpr double kMaxDelta = 65535.0;  // a side's length in point units
constexpr int kInsideBin = 4;          // entry/exit side of a closed ring

// Segment info: exit side in bits 0-2, entry side in 3-5, level in 6-8,
// point count from bit 9 (GMT's gmt_shore.c).
int exit_side(std::int64_t info) { return static_cast<int>(info & 7); }
int entry_side(std::int64_t info) { return static_cast<int>((info >> 3) & 7); }
int piece_level(std::int64_t info) { return static_cast<int>((info >> 6) & 7); }
std::int64_t point_count(std::int64_t info) { return info >> 9; }

// A point's offset along the bin's boundary walked counter-clockwise from
// the south-west corner: south side 0..1, east 1..2, north 2..3, west 3..4
// (times kMaxDelta).
double boundary_offset(int side, double x, double y) {
    switch (side) {
        case 0: return x;
        case 1: return kMaxDelta + y;
        case 2: return 2 * kMaxDelta + (kMaxDelta - x);
        default: return 3 * kMaxDelta + (kMaxDelta - y);
    }
}

// The point at boundary offset t (0 <= t <= 4 kMaxDelta), in point units.
void boundary_point(double t, double& x, double& y) {
    if (t <= kMaxDelta) { x = t; y = 0; }
    else if (t <= 2 * kMaxDelta) { x = kMaxDelta; y = t - kMaxDelta; }
    else if (t <= 3 * kMaxDelta) { x = 3 * kMaxDelta - t; y = kMaxDelta; }
    else { x = 0; y = 4 * kMaxDelta - t; }
}

struct BinPiece {
    std::vector<double> x, y;  // point units from the south-west corner
    int level = 1, entry = kInsideBin, exit = kInsideBin;
};

struct PieceEnd {
    double t = 0.0;       // boundary offset
    std::size_t piece = 0;
    bool is_start = false;
};

class BinCloser {
public:
    BinCloser(double lon_sw, double lat_sw, double size_deg) : lon_sw_(lon_sw), lat_sw_(lat_sw), scale_(size_deg / kMaxDelta) {}

    GeoPosition geo(double x, double y) const { return GeoPosition{lat_sw_ + y * scale_, lon_sw_ + x * scale_}; }

    // Appends the boundary from offset `from` to `to` going counter-clockwise
    // (to > from, unwrapped by 4 kMaxDelta if needed), the corners passed and
    // points every 1/16 side (fixed positions, so neighbouring bins share
    // them), excluding both ends.
    void append_boundary(double from, double to, std::vector<GeoPosition>& ring) const {
        const double step = kMaxDelta / 16.0;
        for (double t = (std::floor(from / step) + 1) * step; t < to; t += step) {
            double x = 0, y = 0;
            boundary_point(t - std::floor(t / (4 * kMaxDelta)) * 4 * kMaxDelta, x, y);
            ring.push_back(geo(x, y));
        }
    }

    // Closes the pieces into land rings (even-odd) and counts corners whose
    // stored level disagrees with the walk.
    void close(const std::vector<BinPiece>& pieces, const int corner_level[4], std::vector<std::vector<GeoPosition>>& rings,
               std::size_t& corner_mismatches) const {
        std::vector<PieceEnd> ends;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const BinPiece& p = pieces[k];
            if (p.entry == kInsideBin || p.x.empty()) {
                if (p.x.size() >= 3) {
                    std::vector<GeoPosition> ring;
                    for (std::size_t i = 0; i < p.x.size(); ++i) ring.push_back(geo(p.x[i], p.y[i]));
                    rings.push_back(std::move(ring));
                }
                continue;
            }
            // The south-west corner reached along the west side is offset 0.
            const auto wrapped = [](double t) { return t >= 4 * kMaxDelta ? t - 4 * kMaxDelta : t; };
            ends.push_back(PieceEnd{wrapped(boundary_offset(p.entry, p.x.front(), p.y.front())), k, true});
            ends.push_back(PieceEnd{wrapped(boundary_offset(p.exit, p.x.back(), p.y.back())), k, false});
        }
        const bool sw_land = corner_level[0] % 2 == 1;
        if (ends.empty()) {
            for (int c = 1; c < 4; ++c) corner_mismatches += (corner_level[c] % 2 == 1) != sw_land;
            if (sw_land) {
                std::vector<GeoPosition> ring;
                for (int c = 0; c < 4; ++c) {
                    double x = 0, y = 0;
                    boundary_point(c * kMaxDelta, x, y);
                    ring.push_back(geo(x, y));
                }
                append_square_sides(ring);
                rings.push_back(std::move(ring));
            }
            return;
        }
        std::stable_sort(ends.begin(), ends.end(), [](const PieceEnd& a, const PieceEnd& b) { return a.t < b.t; });
        // land_after[i]: the stretch from end i to end i+1 is land.
        const std::size_t n = ends.size();
        std::vector<bool> land_after(n);
        bool land = sw_land;
        std::size_t e = 0;
        for (int c = 1; c <= 4; ++c) {
            const double corner_t = c * kMaxDelta;
            while (e < n && ends[e].t < corner_t) {
                land = !land;
                land_after[e++] = land;
            }
            // A piece ending exactly at the corner leaves the corner's level ambiguous.
            const bool end_at_corner = e < n && ends[e].t == corner_t;
            if (!end_at_corner && (corner_level[c % 4] % 2 == 1) != land) ++corner_mismatches;
        }
        // Where each piece end sits in the sorted list.
        std::vector<std::size_t> start_at(pieces.size(), n), end_at(pieces.size(), n);
        for (std::size_t i = 0; i < n; ++i) (ends[i].is_start ? start_at : end_at)[ends[i].piece] = i;
        std::vector<bool> used(n, false);
        for (std::size_t first = 0; first < n; ++first) {
            if (used[first]) continue;
            std::vector<GeoPosition> ring;
            std::size_t at = first;
            for (std::size_t guard = 0; guard <= n && !used[at]; ++guard) {
                // Along the piece from this end to its other end.
                const PieceEnd& here = ends[at];
                const BinPiece& p = pieces[here.piece];
                const std::size_t other = here.is_start ? end_at[here.piece] : start_at[here.piece];
                used[at] = used[other] = true;
                if (here.is_start) {
                    for (std::size_t i = 0; i < p.x.size(); ++i) ring.push_back(geo(p.x[i], p.y[i]));
                } else {
                    for (std::size_t i = p.x.size(); i-- > 0;) ring.push_back(geo(p.x[i], p.y[i]));
                }
                // Then along the land stretch of the side at that end.
                if (land_after[other]) {
                    const std::size_t next = (other + 1) % n;
                    const double to = next > other ? ends[next].t : ends[next].t + 4 * kMaxDelta;
                    append_boundary(ends[other].t, to, ring);
                    at = next;
                } else {
                    const std::size_t previous = (other + n - 1) % n;
                    const double from = previous < other ? ends[previous].t : ends[previous].t - 4 * kMaxDelta;
                    append_boundary_backwards(from, ends[other].t, ring);
                    at = previous;
                }
            }
            if (ring.size() >= 3) rings.push_back(std::move(ring));
        }
    }

private:
    // The whole square's side points after its four corners (a land bin).
    void append_square_sides(std::vector<GeoPosition>& ring) const {
        std::vector<GeoPosition> full;
        for (int c = 0; c < 4; ++c) {
            double x = 0, y = 0;
            boundary_point(c * kMaxDelta, x, y);
            full.push_back(geo(x, y));
            append_boundary(c * kMaxDelta, (c + 1) * kMaxDelta, full);
        }
        ring = std::move(full);
    }

    // The boundary from `to` back to `from` (clockwise), ends excluded.
    void append_boundary_backwards(double from, double to, std::vector<GeoPosition>& ring) const {
        std::vector<GeoPosition> forward;
        append_boundary(from, to, forward);
        ring.insert(ring.end(), forward.rbegin(), forward.rend());
    }

    double lon_sw_, lat_sw_, scale_;
};

// The shift (0 or +-360) that brings [lon, lon + size] into overlap with the
// box's longitudes, or nullopt if none does.
std::optional<double> longitude_shift(double lon, double size, const GeoBox& box) {
    const double west = box.west_deg;
    double east = box.east_deg;
    if (east <= west) east += 360.0;  // across the antimeridian
    for (double shift : {0.0, -360.0, 360.0, -720.0}) {
        if (lon + shift < east && lon + shift + size > west) return shift;
    }
    return std::nullopt;
}

std::int64_t scalar(const NetcdfFile& file, const char* name) {
    if (!file.has_variable(name)) {
        throw InputError(file.path() + ": variable '" + name + "' missing: not a GSHHG binned shoreline file (binned_GSHHS_*.nc)");
    }
    const std::vector<double> v = file.read_all(name);
    if (v.size() != 1 || !(v[0] > 0)) throw InputError(file.path() + ": variable '" + name + "' must be one positive number");
    return static_cast<std::int64_t>(v[0]);
}

std::vector<double> values(const NetcdfFile& file, const char* name, std::size_t start, std::size_t count, std::int64_t file_length) {
    if (!file.has_variable(name)) {
        throw InputError(file.path() + ": variable '" + name + "' missing: not a GSHHG binned shoreline file (binned_GSHHS_*.nc)");
    }
    if (static_cast<std::int64_t>(start + count) > file_length) {
        throw InputError(file.path() + ": variable '" + name + "': index " + std::to_string(start + count) +
                         " beyond its length " + std::to_string(file_length) + " (a truncated or inconsistent file)");
    }
    if (count == 0) return {};
    return file.read(name, {start}, {count});
}

double unsigned_short(double v) { return v < 0 ? v + 65536.0 : v; }

}  // namespace

double gshhg_tolerance_km(char resolution) {
    switch (resolution) {
        case 'c': return 25.0;
        case 'l': return 5.0;
        case 'i': return 1.0;
        case 'h': return 0.2;
        default: return 0.1;
    }
}

std::optional<std::string> find_gshhg_file(char resolution, const std::string& directory) {
    const std::string dir = directory.empty() ? std::string("/usr/share/gmt-gshhg") : directory;
    const std::string path = dir + "/binned_GSHHS_" + resolution + ".nc";
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode)) return path;
    return std::nullopt;
}

std::optional<std::string> finest_gshhg_file(const std::string& directory) {
    for (char r : {'f', 'h', 'i', 'l', 'c'}) {
        if (auto path = find_gshhg_file(r, directory)) return path;
    }
    return std::nullopt;
}

char gshhg_resolution_for_extent(double extent_km) {
    for (char r : {'c', 'l', 'i', 'h'}) {
        if (gshhg_tolerance_km(r) * 500.0 <= extent_km) return r;
    }
    return 'f';
}

GshhgCoastline read_gshhg_coastline(const std::string& path, const GeoBox& box) {
    NetcdfFile file(path);
    GshhgCoastline out;
    out.path = path;
    out.version = file.global_text_attribute("version").value_or("");
    const std::int64_t bin_minutes = scalar(file, "Bin_size_in_minutes");
    const std::int64_t bins_x = scalar(file, "N_bins_in_360_longitude_range");
    const std::int64_t bins_y = scalar(file, "N_bins_in_180_degree_latitude_range");
    const std::int64_t n_bins = scalar(file, "N_bins_in_file");
    const std::int64_t n_segments = scalar(file, "N_segments_in_file");
    const std::int64_t n_points = scalar(file, "N_points_in_file");
    if (bins_x * bin_minutes != 360 * 60 || bins_y * bin_minutes != 180 * 60 || n_bins != bins_x * bins_y) {
        throw InputError(path + ": Bin_size_in_minutes " + std::to_string(bin_minutes) + " does not match " +
                         std::to_string(bins_x) + " x " + std::to_string(bins_y) + " bins (N_bins_in_file " +
                         std::to_string(n_bins) + ")");
    }
    out.bin_size_deg = bin_minutes / 60.0;
    out.resolution = bin_minutes >= 1200 ? 'c' : bin_minutes >= 600 ? 'l' : bin_minutes >= 300 ? 'i' : bin_minutes >= 120 ? 'h' : 'f';
    if (!(box.north_deg > box.south_deg)) throw InputError(path + ": the box to read has north <= south");

    // Bin rows run from the north pole down.
    const double size = out.bin_size_deg;
    const auto row_first = static_cast<std::int64_t>(std::floor((90.0 - std::min(box.north_deg, 90.0)) / size));
    const auto row_last = std::min(bins_y - 1, static_cast<std::int64_t>(std::floor((90.0 - std::max(box.south_deg, -90.0)) / size)));
    for (std::int64_t row = std::max<std::int64_t>(row_first, 0); row <= row_last; ++row) {
        const double lat_sw = 90.0 - (row + 1) * size;
        if (!(lat_sw < box.north_deg && lat_sw + size > box.south_deg)) continue;
        const auto row_start = static_cast<std::size_t>(row * bins_x);
        const std::vector<double> levels = values(file, "Embedded_node_levels_in_a_bin", row_start, bins_x, n_bins);
        const std::vector<double> counts = values(file, "N_segments_in_a_bin", row_start, bins_x, n_bins);
        const std::vector<double> firsts = values(file, "Id_of_first_segment_in_a_bin", row_start, bins_x, n_bins);
        for (std::int64_t column = 0; column < bins_x; ++column) {
            const double lon_sw_file = column * size;
            const std::optional<double> shift = longitude_shift(lon_sw_file, size, box);
            if (!shift) continue;
            ++out.bins_read;
            const auto c = static_cast<std::size_t>(column);
            const auto info = static_cast<std::uint16_t>(static_cast<std::int64_t>(levels[c]) & 0xffff);
            // Corners counter-clockwise from the south-west: bits 9, 6, 3, 0.
            const int corner_level[4] = {(info >> 9) & 7, (info >> 6) & 7, (info >> 3) & 7, info & 7};
            std::vector<BinPiece> pieces;
            const auto first = static_cast<std::size_t>(firsts[c]), count = static_cast<std::size_t>(counts[c]);
            if (count > 0) {
                const std::vector<double> seg_info = values(file, "Embedded_npts_levels_exit_entry_for_a_segment", first, count, n_segments);
                const std::vector<double> seg_start = values(file, "Id_of_first_point_in_a_segment", first, count, n_segments);
                std::size_t lo = SIZE_MAX, hi = 0;
                for (std::size_t s = 0; s < count; ++s) {
                    const auto start = static_cast<std::size_t>(seg_start[s]);
                    const auto n = static_cast<std::size_t>(point_count(static_cast<std::int64_t>(seg_info[s])));
                    lo = std::min(lo, start);
                    hi = std::max(hi, start + n);
                }
                const std::vector<double> dx = values(file, "Relative_longitude_from_SW_corner_of_bin", lo, hi - lo, n_points);
                const std::vector<double> dy = values(file, "Relative_latitude_from_SW_corner_of_bin", lo, hi - lo, n_points);
                for (std::size_t s = 0; s < count; ++s) {
                    const auto bits = static_cast<std::int64_t>(seg_info[s]);
                    BinPiece p;
                    p.level = piece_level(bits);
                    // Antarctica has two outlines: its ice front (the coast
                    // here, as GMT's default) and, inside it, the grounding
                    // line of its ice shelves (level 6), skipped.
                    if (p.level == 6) {
                        ++out.grounding_line_pieces;
                        out.grounding_line_points += static_cast<std::size_t>(point_count(bits));
                        continue;
                    }
                    if (p.level > 4) p.level = 1;
                    p.entry = entry_side(bits);
                    p.exit = exit_side(bits);
                    if (p.entry > kInsideBin || p.exit > kInsideBin || (p.entry == kInsideBin) != (p.exit == kInsideBin)) {
                        throw InputError(path + ": Embedded_npts_levels_exit_entry_for_a_segment[" + std::to_string(first + s) +
                                         "]: entry side " + std::to_string(p.entry) + ", exit side " + std::to_string(p.exit) +
                                         " (each 0-3, or both 4 for a closed ring)");
                    }
                    const auto start = static_cast<std::size_t>(seg_start[s]) - lo;
                    const auto n = static_cast<std::size_t>(point_count(bits));
                    for (std::size_t i = 0; i < n; ++i) {
                        p.x.push_back(unsigned_short(dx[start + i]));
                        p.y.push_back(unsigned_short(dy[start + i]));
                    }
                    pieces.push_back(std::move(p));
                }
            }
            const BinCloser closer(lon_sw_file + *shift, lat_sw, size);
            for (const BinPiece& p : pieces) {
                CoastlinePiece piece;
                piece.level = p.level;
                piece.closed = p.entry == kInsideBin;
                for (std::size_t i = 0; i < p.x.size(); ++i) piece.points.push_back(closer.geo(p.x[i], p.y[i]));
                out.pieces.push_back(std::move(piece));
            }
            closer.close(pieces, corner_level, out.land_rings, out.corner_mismatches);
        }
    }
    return out;
}

}  // namespace glidepath
