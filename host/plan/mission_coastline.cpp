#include "plan/mission_coastline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <sstream>
#include <sys/stat.h>

#include "common/input_error.hpp"
#include "ingest/gshhg_coastline.hpp"

namespace glidepath {

namespace {

const char* resolution_name(char r) {
    switch (r) {
        case 'c': return "crude";
        case 'l': return "low";
        case 'i': return "intermediate";
        case 'h': return "high";
        default: return "full";
    }
}

double point_segment_distance(PlanePoint p, PlanePoint a, PlanePoint b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, len2 = dx * dx + dy * dy;
    const double f = len2 > 0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
    return std::hypot(a.x_m + f * dx - p.x_m, a.y_m + f * dy - p.y_m);
}

void simplify_range(const std::vector<PlanePoint>& line, std::size_t first, std::size_t last, double tolerance_m,
                    std::vector<bool>& keep) {
    // An explicit stack: a shoreline has tens of thousands of points.
    std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
    while (!stack.empty()) {
        const auto [a, b] = stack.back();
        stack.pop_back();
        double worst = -1.0;
        std::size_t worst_at = a;
        for (std::size_t k = a + 1; k < b; ++k) {
            const double d = point_segment_distance(line[k], line[a], line[b]);
            if (d > worst) {
                worst = d;
                worst_at = k;
            }
        }
        if (worst > tolerance_m) {
            keep[worst_at] = true;
            stack.push_back({a, worst_at});
            stack.push_back({worst_at, b});
        }
    }
}

// The shift of a box's sides: a segment within `reach` of the box counts.
bool segment_near_box(PlanePoint a, PlanePoint b, PlanePoint min, PlanePoint max, double reach) {
    return segment_box_distance(a, b, min.x_m, min.y_m, max.x_m, max.y_m) <= reach;
}

MissionCoastline load(const std::string& source, double clearance_m, const TransverseMercator& frame, PlanePoint min,
                      PlanePoint max) {
    MissionCoastline out;
    out.clearance_m = clearance_m;
    if (source == "none") {
        out.description = "none ([coastline] source = \"none\"): land is the forecast's own cells";
        return out;
    }
    std::string path;
    if (source == "auto") {
        const auto finest = finest_gshhg_file();
        if (!finest) {
            out.description = "none installed (Debian gmt-gshhg-full, -high or -low in /usr/share/gmt-gshhg): land is the forecast's own cells";
            return out;
        }
        path = *finest;
    } else if (source.size() == 1 && std::string("fhilc").find(source[0]) != std::string::npos) {
        const auto file = find_gshhg_file(source[0]);
        if (!file) {
            throw InputError("[coastline] source \"" + source + "\": /usr/share/gmt-gshhg/binned_GSHHS_" + source +
                             ".nc is not installed (Debian gmt-gshhg-" +
                             (source == "f" ? "full" : source == "h" ? "high" : "low") + ")");
        }
        path = *file;
    } else {
        path = source;
        struct stat info {};
        if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
            throw InputError("coastline source \"" + source + "\" ([coastline] source or --coastline): no such file; give auto, f, "
                             "h, i, l, c, none or a GSHHG binned_GSHHS_?.nc file");
        }
    }
    if (!(clearance_m >= 0.0 && clearance_m <= 50000.0)) {
        throw InputError("[coastline] clearance_m " + std::to_string(clearance_m) + ": must be between 0 and 50000 m");
    }
    const GeoBox covering = geo_box_covering(frame, min, max);
    const double margin = 0.05;
    const GshhgCoastline coast = read_gshhg_coastline(path, GeoBox{std::max(-90.0, covering.south_deg - margin), covering.west_deg - margin,
                                                                   std::min(90.0, covering.north_deg + margin), covering.east_deg + margin});
    out.used = true;
    out.path = path;
    out.version = coast.version;
    out.resolution = coast.resolution;
    out.description = "GSHHG " + coast.version + " " + resolution_name(coast.resolution) + " resolution (" + path + ")";
    out.source_word = "GSHHG-" + coast.version + "-" + std::string(1, coast.resolution);
    // Simplified to 5% of the clearance (at least 10 m, at most 50 m), and
    // coarser while more points than the replanner holds remain.
    double tolerance = std::clamp(0.05 * clearance_m, 10.0, 50.0);
    const double reach = clearance_m + 1000.0;
    for (;;) {
        out.geo_points.clear();
        out.plane_points.clear();
        out.line_starts.assign(1, 0);
        out.points_read = 0;
        for (const CoastlinePiece& piece : coast.pieces) {
            std::vector<PlanePoint> plane;
            plane.reserve(piece.points.size() + 1);
            for (const GeoPosition& g : piece.points) plane.push_back(frame.forward(GeoPoint{g.lat_deg, g.lon_deg}));
            if (piece.closed && !plane.empty()) plane.push_back(plane.front());
            out.points_read += piece.points.size();
            if (plane.size() < 2) continue;
            const std::vector<PlanePoint> kept = simplify_line(plane, tolerance);
            // Runs of edges near the box become lines.
            std::vector<PlanePoint> run;
            const auto flush = [&]() {
                if (run.size() >= 2) {
                    for (const PlanePoint& p : run) {
                        out.plane_points.push_back(p);
                        const GeoPoint g = frame.inverse(p);
                        out.geo_points.push_back(GeoPosition{g.lat_deg, g.lon_deg});
                    }
                    out.line_starts.push_back(static_cast<std::uint32_t>(out.plane_points.size()));
                }
                run.clear();
            };
            for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
                if (segment_near_box(kept[k], kept[k + 1], min, max, reach)) {
                    if (run.empty()) run.push_back(kept[k]);
                    run.push_back(kept[k + 1]);
                } else {
                    flush();
                }
            }
            flush();
        }
        out.tolerance_m = tolerance;
        if (out.plane_points.size() <= kMaxMissionCoastlinePoints) break;
        tolerance *= 2.0;
    }
    return out;
}

}  // namespace

GeoBox geo_box_covering(const TransverseMercator& frame, PlanePoint min, PlanePoint max) {
    GeoBox box{90.0, 1e9, -90.0, -1e9};
    for (int k = 0; k <= 32; ++k) {
        const double f = k / 32.0;
        for (const PlanePoint p : {PlanePoint{min.x_m + f * (max.x_m - min.x_m), min.y_m}, PlanePoint{min.x_m + f * (max.x_m - min.x_m), max.y_m},
                                   PlanePoint{min.x_m, min.y_m + f * (max.y_m - min.y_m)}, PlanePoint{max.x_m, min.y_m + f * (max.y_m - min.y_m)}}) {
            const GeoPoint g = frame.inverse(p);
            box = GeoBox{std::min(box.south_deg, g.lat_deg), std::min(box.west_deg, g.lon_deg), std::max(box.north_deg, g.lat_deg),
                         std::max(box.east_deg, g.lon_deg)};
        }
    }
    return box;
}

std::string coastline_note(const MissionCoastline& coast) {
    if (!coast.used) return "coastline: " + coast.description;
    char figures[200];
    std::snprintf(figures, sizeof figures,
                  ", %zu points over the tile (simplified to %.0f m); every route keeps %.0f m off it ([coastline] clearance_m), "
                  "in the plan and in every onboard replan",
                  coast.plane_points.size(), coast.tolerance_m, coast.clearance_m);
    return "coastline: " + coast.description + figures;
}

std::vector<PlanePoint> simplify_line(const std::vector<PlanePoint>& line, double tolerance_m) {
    if (line.size() < 3) return line;
    std::vector<bool> keep(line.size(), false);
    keep.front() = keep.back() = true;
    simplify_range(line, 0, line.size() - 1, tolerance_m, keep);
    std::vector<PlanePoint> out;
    for (std::size_t k = 0; k < line.size(); ++k) {
        if (keep[k]) out.push_back(line[k]);
    }
    return out;
}

MissionCoastline mission_coastline(const std::string& source, double clearance_m, const TransverseMercator& frame,
                                   PlanePoint min, PlanePoint max) {
    static std::mutex mutex;
    static std::map<std::string, MissionCoastline> cache;
    std::ostringstream key;
    key.precision(17);
    key << source << '|' << clearance_m << '|' << frame.lat0_deg() << '|' << frame.lon0_deg() << '|' << min.x_m << '|'
        << min.y_m << '|' << max.x_m << '|' << max.y_m;
    // One at a time: netCDF-C is not thread-safe, and the harness plans side by side.
    const std::lock_guard<std::mutex> lock(mutex);
    const auto found = cache.find(key.str());
    if (found != cache.end()) return found->second;
    return cache.emplace(key.str(), load(source, clearance_m, frame, min, max)).first->second;
}

}  // namespace glidepath
