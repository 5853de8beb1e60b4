// GSHHG binned shorelines decoded from Debian's own files (gmt-gshhg-low,
// -high, -full, installed by scripts/setup.sh): every piece of the low file,
// sides closed, land where the world has it, known coasts within the
// resolution's accuracy.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "ingest/gshhg_coastline.hpp"
#include "ingest/netcdf_file.hpp"

using namespace glidepath;

namespace {

std::string installed(char resolution) {
    const auto path = find_gshhg_file(resolution);
    if (!path) {
        FAIL("binned_GSHHS_" << resolution << ".nc is not in /usr/share/gmt-gshhg: run scripts/setup.sh "
                                "(Debian gmt-gshhg-low, -high and -full)");
    }
    return *path;
}

// Land by even-odd over the rings: a ray to the west.
bool land_at(const GshhgCoastline& coast, GeoPosition p) {
    bool inside = false;
    for (const auto& ring : coast.land_rings) {
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            const GeoPosition a = ring[i], b = ring[j];
            if ((a.lat_deg > p.lat_deg) != (b.lat_deg > p.lat_deg) &&
                p.lon_deg < a.lon_deg + (b.lon_deg - a.lon_deg) * (p.lat_deg - a.lat_deg) / (b.lat_deg - a.lat_deg)) {
                inside = !inside;
            }
        }
    }
    return inside;
}

// Land area (km^2) inside `box` by scanlines every `step_deg` of latitude.
double land_area_km2(const GshhgCoastline& coast, const GeoBox& box, double step_deg) {
    const double r_km = 6371.0, rad = M_PI / 180.0;
    double area = 0.0;
    for (double lat = box.south_deg + 0.5 * step_deg; lat < box.north_deg; lat += step_deg) {
        std::vector<double> crossings;
        for (const auto& ring : coast.land_rings) {
            for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
                const GeoPosition a = ring[i], b = ring[j];
                if ((a.lat_deg > lat) != (b.lat_deg > lat)) {
                    crossings.push_back(a.lon_deg + (b.lon_deg - a.lon_deg) * (lat - a.lat_deg) / (b.lat_deg - a.lat_deg));
                }
            }
        }
        std::sort(crossings.begin(), crossings.end());
        double land_deg = 0.0;
        for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
            const double w = std::max(crossings[k], box.west_deg), e = std::min(crossings[k + 1], box.east_deg);
            if (e > w) land_deg += e - w;
        }
        area += land_deg * rad * r_km * std::cos(lat * rad) * step_deg * rad * r_km;
    }
    return area;
}

// The distance (km) from `p` to the nearest shoreline point or edge, on a
// local flat projection.
double distance_to_shore_km(const GshhgCoastline& coast, GeoPosition p) {
    const double kx = 111.32 * std::cos(p.lat_deg * M_PI / 180.0), ky = 110.57;
    double best = 1e30;
    for (const CoastlinePiece& piece : coast.pieces) {
        for (std::size_t i = 0; i + 1 < piece.points.size(); ++i) {
            const double ax = (piece.points[i].lon_deg - p.lon_deg) * kx, ay = (piece.points[i].lat_deg - p.lat_deg) * ky;
            const double bx = (piece.points[i + 1].lon_deg - p.lon_deg) * kx, by = (piece.points[i + 1].lat_deg - p.lat_deg) * ky;
            const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
            const double f = len2 > 0 ? std::clamp(-(ax * dx + ay * dy) / len2, 0.0, 1.0) : 0.0;
            best = std::min(best, std::hypot(ax + f * dx, ay + f * dy));
        }
    }
    return best;
}

}  // namespace

TEST_CASE("GSHHG low: every piece and point of the file decoded, the world's sides closed without a mismatch") {
    const std::string path = installed('l');
    const GshhgCoastline world = read_gshhg_coastline(path, GeoBox{-90.0, -180.0, 90.0, 180.0});
    const NetcdfFile file(path);
    CHECK(world.resolution == 'l');
    CHECK(world.bin_size_deg == doctest::Approx(10.0));
    CHECK(world.bins_read == static_cast<std::size_t>(file.read_all("N_bins_in_file")[0]));
    CHECK(world.grounding_line_pieces > 0);
    CHECK(world.pieces.size() + world.grounding_line_pieces == static_cast<std::size_t>(file.read_all("N_segments_in_file")[0]));
    std::size_t points = 0;
    for (const CoastlinePiece& p : world.pieces) points += p.points.size();
    CHECK(points + world.grounding_line_points == static_cast<std::size_t>(file.read_all("N_points_in_file")[0]));
    // The side walk from each bin's south-west corner reaches every other
    // corner with the level the file stores there.
    CHECK(world.corner_mismatches == 0);
    CHECK(world.version == "2.3.7");

    // Land and water where the world has them, lakes and an island in a lake included.
    struct Place { const char* name; double lat, lon; bool land; };
    const Place places[] = {
        {"central Newfoundland", 48.5, -56.0, true},  {"the Grand Banks", 45.0, -50.0, false},
        {"Sahara", 23.0, 10.0, true},                 {"central Pacific", 0.0, -150.0, false},
        {"Greenland's interior", 72.0, -40.0, true},  {"Antarctica", -80.0, 0.0, true},
        {"Lake Superior", 47.7, -87.5, false},        {"Caspian Sea", 42.0, 50.5, false},
        {"Australia", -25.0, 134.0, true},            {"Siberia", 62.0, 100.0, true},
    };
    for (const Place& place : places) {
        INFO(place.name);
        CHECK(land_at(world, GeoPosition{place.lat, place.lon}) == place.land);
    }
}

TEST_CASE("GSHHG: Iceland's area from rings closed along 5-degree bin sides, and Newfoundland's capes within each resolution's accuracy (low to full)") {
    // Iceland (102 775 km^2 with its islands, lakes included in land) lies
    // across eight intermediate bins: any side closed wrongly adds or loses
    // a bin's share (tens of thousands of km^2).
    const GeoBox iceland{62.5, -25.5, 67.5, -12.5};
    const GshhgCoastline coast = read_gshhg_coastline(installed('i'), iceland);
    CHECK(coast.bins_read == 8);  // 60-65 and 65-70 N, 30-10 W
    CHECK(coast.corner_mismatches == 0);
    const double area = land_area_km2(coast, iceland, 0.005);
    CHECK(area == doctest::Approx(102775.0).epsilon(0.03));

    // Cape Spear (47.5236 N, 52.6195 W) and Cape Race (46.6583 N, 53.0731 W).
    const GeoBox avalon{46.0, -54.0, 48.0, -52.0};
    for (char r : {'l', 'i', 'h', 'f'}) {
        const GshhgCoastline c = read_gshhg_coastline(installed(r), avalon);
        INFO("resolution " << r);
        CHECK(c.corner_mismatches == 0);
        CHECK(distance_to_shore_km(c, GeoPosition{47.5236, -52.6195}) < std::max(0.3, gshhg_tolerance_km(r)));
        CHECK(distance_to_shore_km(c, GeoPosition{46.6583, -53.0731}) < std::max(0.3, gshhg_tolerance_km(r)));
        CHECK(land_at(c, GeoPosition{47.40, -53.10}));   // inland on the Avalon peninsula
        CHECK(!land_at(c, GeoPosition{47.40, -52.40}));  // offshore of St. John's
    }
}

TEST_CASE("GSHHG: Sable Island, one land cell of a 1/12-degree forecast, is a 40 km island at full resolution") {
    const GshhgCoastline c = read_gshhg_coastline(installed('f'), GeoBox{43.7, -60.5, 44.2, -59.4});
    CHECK(c.corner_mismatches == 0);
    // A crescent a kilometre or so wide: land across it at 43.94 N, sea either side.
    CHECK(land_at(c, GeoPosition{43.94, -59.85}));
    CHECK(land_at(c, GeoPosition{43.94, -60.09}));
    CHECK(!land_at(c, GeoPosition{43.94, -59.95}));
    CHECK(!land_at(c, GeoPosition{43.85, -59.92}));
    double west = 1e9, east = -1e9;
    for (const CoastlinePiece& p : c.pieces) {
        for (const GeoPosition& g : p.points) { west = std::min(west, g.lon_deg); east = std::max(east, g.lon_deg); }
    }
    const double length_km = (east - west) * 111.32 * std::cos(43.95 * M_PI / 180.0);
    CHECK(length_km > 30.0);  // 0.4 degrees of longitude; 42 km along its crescent
    CHECK(length_km < 50.0);
}

TEST_CASE("GSHHG: a file that is not a shoreline file, and a missing one, are refused naming the file") {
    CHECK_THROWS_WITH_AS(read_gshhg_coastline("/nonexistent/binned_GSHHS_f.nc", GeoBox{0, 0, 1, 1}),
                         doctest::Contains("/nonexistent/binned_GSHHS_f.nc"), InputError);
    const std::string river = "/usr/share/gmt-gshhg/binned_river_l.nc";
    if (find_gshhg_file('l')) {
        CHECK_THROWS_WITH_AS(read_gshhg_coastline(river, GeoBox{0, 0, 1, 1}),
                             doctest::Contains("Embedded_node_levels_in_a_bin' missing"), InputError);
    }
}
