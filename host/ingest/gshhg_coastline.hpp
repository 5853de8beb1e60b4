// Coastlines from GSHHG as Debian ships it (gmt-gshhg-low, -high, -full):
// GMT's binned netCDF files binned_GSHHS_{c,l,i,h,f}.nc, read with netCDF-C.
//
// The file cuts the world into square bins (crude 20 degrees ... full 1
// degree). Each bin holds the levels of its four corners (0 ocean, 1 land,
// 2 lake, 3 island in a lake, 4 pond on it) and shoreline segments: closed
// rings wholly inside the bin, and pieces that enter and leave it on its
// sides. Points are 16-bit offsets from the bin's south-west corner
// (1/65535 of the bin's side). Land is where the level is odd.
//
// Decoding closes each bin's pieces into rings along its sides: walking the
// side counter-clockwise from the south-west corner, the level's parity
// starts at that corner's and flips at every piece's end met, so the land
// stretches of the side are known; each piece joined to the land stretches
// at its ends makes closed rings whose even-odd interior is exactly the
// bin's land (docs/coastlines.md). Rings of all bins together fill the land
// even-odd, the side stretches two land bins share cancelling.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/geo_types.hpp"

namespace glidepath {

// A shoreline piece as stored: a closed ring, or a piece ending on its bin's
// sides; `level` the level of the region it encloses (1 land ... 4 pond).
struct CoastlinePiece {
    std::vector<GeoPosition> points;
    int level = 1;
    bool closed = false;
};

struct GshhgCoastline {
    std::string path;
    std::string version;          // the file's "version" attribute
    char resolution = 'f';        // c, l, i, h or f (from the file's bin size)
    double bin_size_deg = 1.0;
    std::size_t bins_read = 0;    // bins overlapping the box
    std::vector<CoastlinePiece> pieces;                  // every piece of the bins read
    std::vector<std::vector<GeoPosition>> land_rings;    // even-odd fill = land
    // Antarctica's ice-shelf grounding line, inside its ice front (the coast
    // used, as GMT's default): pieces and points skipped.
    std::size_t grounding_line_pieces = 0, grounding_line_points = 0;
    std::size_t corner_mismatches = 0;  // side walks disagreeing with a corner's stored level (0 in a sound file)
};

// Every bin of `path` overlapping `box` (longitudes as the box gives them),
// decoded and closed. Throws InputError naming the file and variable when
// it is not a GSHHG shoreline file or is inconsistent.
GshhgCoastline read_gshhg_coastline(const std::string& path, const GeoBox& box);

// The stated accuracy of a resolution: the Douglas-Peucker tolerance its
// file was reduced with from the full shoreline (full: 0.1 km, the WVS
// source's own).
double gshhg_tolerance_km(char resolution);

// The file of `resolution` in `directory`, or in Debian's
// /usr/share/gmt-gshhg when `directory` is empty; nullopt if not there.
std::optional<std::string> find_gshhg_file(char resolution, const std::string& directory = "");

// The finest resolution installed, from full down (nullopt: none).
std::optional<std::string> finest_gshhg_file(const std::string& directory = "");

// The resolution for a map `extent_km` across (as GMT's -Da picks by scale):
// the coarsest whose tolerance stays under about 1/500 of the extent.
char gshhg_resolution_for_extent(double extent_km);

}  // namespace glidepath
