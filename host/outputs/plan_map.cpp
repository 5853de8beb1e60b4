#include "outputs/plan_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/utc_time.hpp"
#include "plan/flown_plan.hpp"
#include "ingest/gshhg_coastline.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

std::string f1(double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f", v);
    return t;
}

// A perceptually ordered ramp (dark blue - teal - yellow) for speed 0..1.
std::string speed_colour(double fraction) {
    fraction = std::clamp(fraction, 0.0, 1.0);
    const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
    const double position = fraction * 4.0;
    const int k = std::min(3, static_cast<int>(position));
    const double t = position - k;
    char text[16];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(stops[k][0] + t * (stops[k + 1][0] - stops[k][0])),
                  static_cast<int>(stops[k][1] + t * (stops[k + 1][1] - stops[k][1])),
                  static_cast<int>(stops[k][2] + t * (stops[k + 1][2] - stops[k][2])));
    return text;
}

// Plane metres to picture pixels for the map of a request's region.
struct MapFrame {
    const PlanRequest& r;
    double map_w = 900.0, scale = 1.0, map_h = 0.0, left = 20, top = 50, legend_h = 120;
    explicit MapFrame(const PlanRequest& request) : r(request) {
        scale = map_w / (r.region_max.x_m - r.region_min.x_m);
        map_h = (r.region_max.y_m - r.region_min.y_m) * scale;
    }
    // A smaller frame of the same region at (left, top), `width` pixels wide.
    MapFrame(const PlanRequest& request, double left_px, double top_px, double width_px) : MapFrame(request) {
        left = left_px;
        top = top_px;
        map_w = width_px;
        scale = map_w / (r.region_max.x_m - r.region_min.x_m);
        map_h = (r.region_max.y_m - r.region_min.y_m) * scale;
    }
    double sx(double x) const { return left + (x - r.region_min.x_m) * scale; }
    double sy(double y) const { return top + (r.region_max.y_m - y) * scale; }
};

// Land and no-data cells of the tile within the region, a row of cells
// merged into one rectangle.
void draw_land(std::ostringstream& svg, const MapFrame& m, const LoadedTile& tile) {
    const PlanRequest& r = m.r;
    const tile::TileHeader& h = tile.tile.header;
    svg << "<g fill=\"#c9b79c\" stroke=\"none\">\n";
    for (std::uint32_t y = 0; y < h.ny; ++y) {
        for (std::uint32_t x = 0; x < h.nx; ++x) {
            if (tile.tile.valid_levels[y * h.nx + x] != 0) continue;
            const double cx = h.origin_x_m + x * h.spacing_m, cy = h.origin_y_m + y * h.spacing_m;
            if (cx < r.region_min.x_m - h.spacing_m || cx > r.region_max.x_m + h.spacing_m ||
                cy < r.region_min.y_m - h.spacing_m || cy > r.region_max.y_m + h.spacing_m) {
                continue;
            }
            std::uint32_t run = 1;  // merge a row of land cells into one rectangle
            while (x + run < h.nx && tile.tile.valid_levels[y * h.nx + x + run] == 0) ++run;
            const double x0 = std::max(r.region_min.x_m, cx - 0.5 * h.spacing_m);
            const double x1 = std::min(r.region_max.x_m, cx + (run - 0.5) * h.spacing_m);
            const double y0 = std::max(r.region_min.y_m, cy - 0.5 * h.spacing_m);
            const double y1 = std::min(r.region_max.y_m, cy + 0.5 * h.spacing_m);
            if (x1 > x0 && y1 > y0) {
                svg << "<rect x=\"" << f1(m.sx(x0)) << "\" y=\"" << f1(m.sy(y1)) << "\" width=\"" << f1((x1 - x0) * m.scale)
                    << "\" height=\"" << f1((y1 - y0) * m.scale) << "\"/>\n";
            }
            x += run - 1;
        }
    }
    svg << "</g>\n";

}

// Parallels and meridians over the map (curves in the plane), labelled
// where they meet its left and bottom sides.
void draw_graticule(std::ostringstream& svg, const MapFrame& m, const TransverseMercator& frame) {
    const PlanRequest& r = m.r;
    const GeoBox box = region_geo_box(r, frame);
    const double lat_step = graticule_step_deg(box.north_deg - box.south_deg);
    const double lon_step = graticule_step_deg(box.east_deg - box.west_deg);
    const auto inside = [&](double x, double y) {
        return x >= m.left - 0.01 && x <= m.left + m.map_w + 0.01 && y >= m.top - 0.01 && y <= m.top + m.map_h + 0.01;
    };
    svg << "<g stroke=\"#7a8a99\" stroke-width=\"0.6\" stroke-dasharray=\"3 3\" fill=\"none\" clip-path=\"url(#map-area)\">\n";
    std::ostringstream labels;
    labels << "<g font-size=\"10\" fill=\"#334\">\n";
    for (int axis = 0; axis < 2; ++axis) {
        const bool parallel = axis == 0;
        const double step = parallel ? lat_step : lon_step;
        const double from = parallel ? box.south_deg : box.west_deg, to = parallel ? box.north_deg : box.east_deg;
        for (double v = std::ceil(from / step - 1e-9) * step; v <= to + 1e-9; v += step) {
            svg << "<path d=\"";
            bool first = true, labelled = false;
            for (int k = 0; k <= 64; ++k) {
                const double f = k / 64.0;
                const GeoPoint g = parallel ? GeoPoint{v, box.west_deg + f * (box.east_deg - box.west_deg)}
                                            : GeoPoint{box.south_deg + f * (box.north_deg - box.south_deg), v};
                const PlanePoint p = frame.forward(g);
                const double x = m.sx(p.x_m), y = m.sy(p.y_m);
                svg << (first ? "M" : "L") << f1(x) << " " << f1(y);
                first = false;
                if (!labelled && inside(x, y)) {
                    // The first point inside: at the left side (parallels, drawn west to east) or the bottom (meridians, south to north).
                    if (parallel) labels << "<text x=\"" << f1(m.left + 3) << "\" y=\"" << f1(y - 2) << "\">" << degrees_label(v, true) << "</text>\n";
                    else labels << "<text x=\"" << f1(x + 2) << "\" y=\"" << f1(m.top + m.map_h - 3) << "\">" << degrees_label(v, false) << "</text>\n";
                    labelled = true;
                }
            }
            svg << "\"/>\n";
        }
    }
    labels << "</g>\n";
    svg << "</g>\n" << labels.str();
}

// The GSHHG coast the plan kept clear of, at the resolution the map's width
// calls for (the plan's own file where that one is not installed): land
// filled from the closed rings (even-odd), the shoreline drawn over it,
// both clipped to the map. Returns the resolution drawn, or 0.
char draw_coastline(std::ostringstream& svg, const MapFrame& m, const std::optional<GshhgCoastline>& read, const TransverseMercator& frame) {
    if (!read) return 0;
    const GshhgCoastline& coast = *read;
    // Points closer than half a pixel to the last one drawn are dropped.
    const auto path_of = [&](const std::vector<GeoPosition>& points, bool close) {
        std::ostringstream d;
        double last_x = 1e300, last_y = 1e300;
        std::size_t drawn = 0;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const PlanePoint p = frame.forward(GeoPoint{points[k].lat_deg, points[k].lon_deg});
            const double x = m.sx(p.x_m), y = m.sy(p.y_m);
            if (k + 1 < points.size() && k > 0 && std::hypot(x - last_x, y - last_y) < 0.5) continue;
            d << (drawn == 0 ? "M" : "L") << f1(x) << " " << f1(y);
            last_x = x;
            last_y = y;
            ++drawn;
        }
        if (close && drawn > 0) d << "Z";
        return drawn >= 2 ? d.str() : std::string();
    };
    svg << "<g clip-path=\"url(#map-area)\">\n<g id=\"coast\">\n<path fill=\"#d9cbb0\" fill-rule=\"evenodd\" stroke=\"none\" d=\"";
    for (const auto& ring : coast.land_rings) svg << path_of(ring, true);
    svg << "\"/>\n<path fill=\"none\" stroke=\"#5a4a32\" stroke-width=\"0.8\" d=\"";
    for (const CoastlinePiece& piece : coast.pieces) svg << path_of(piece.points, piece.closed);
    svg << "\"/>\n</g>\n</g>\n";
    return coast.resolution;
}

// Current arrows at departure, near the surface; returns the largest speed
// shown (the colour scale's top).
double draw_currents(std::ostringstream& svg, const MapFrame& m, const CurrentField& field, double t_utc_s,
                     double arrows_across = 36.0, double colour_top_m_s = 0.0) {
    const PlanRequest& r = m.r;
    const double width_m = r.region_max.x_m - r.region_min.x_m;
    const double step_m = width_m / arrows_across;
    double max_speed = 0.05;
    for (double y = r.region_min.y_m + 0.5 * step_m; y < r.region_max.y_m; y += step_m) {
        for (double x = r.region_min.x_m + 0.5 * step_m; x < r.region_max.x_m; x += step_m) {
            const CurrentSample c = field.sample(x, y, 0.0, t_utc_s);
            if (has_current(c.status)) max_speed = std::max(max_speed, std::hypot(c.u_m_s, c.v_m_s));
        }
    }
    if (colour_top_m_s > 0.0) max_speed = colour_top_m_s;
    const double arrow_px_per_m_s = 0.9 * step_m * m.scale / max_speed;
    svg << "<g stroke-width=\"1.6\" fill=\"none\">\n";
    for (double y = r.region_min.y_m + 0.5 * step_m; y < r.region_max.y_m; y += step_m) {
        for (double x = r.region_min.x_m + 0.5 * step_m; x < r.region_max.x_m; x += step_m) {
            const CurrentSample c = field.sample(x, y, 0.0, t_utc_s);
            if (!has_current(c.status)) continue;
            const double speed = std::hypot(c.u_m_s, c.v_m_s);
            if (speed < 1e-4) continue;
            const double x0 = m.sx(x), y0 = m.sy(y);
            const double x1 = x0 + c.u_m_s * arrow_px_per_m_s, y1 = y0 - c.v_m_s * arrow_px_per_m_s;
            const double ux = (x1 - x0) / (speed * arrow_px_per_m_s), uy = (y1 - y0) / (speed * arrow_px_per_m_s);
            const double head = std::min(6.0, 0.35 * speed * arrow_px_per_m_s);
            const std::string colour = speed_colour(speed / max_speed);
            svg << "<path stroke=\"" << colour << "\" d=\"M" << f1(x0) << " " << f1(y0) << " L" << f1(x1) << " " << f1(y1)
                << " M" << f1(x1 - head * (ux - 0.5 * uy)) << " " << f1(y1 - head * (uy + 0.5 * ux)) << " L" << f1(x1)
                << " " << f1(y1) << " L" << f1(x1 - head * (ux + 0.5 * uy)) << " " << f1(y1 - head * (uy - 0.5 * ux))
                << "\"/>\n";
        }
    }
    svg << "</g>\n";

    return max_speed;
}

// Where the flown track puts the glider at `t_utc_s` (between its points,
// linearly; before the start at the start, after the end at its end).
PlanePoint position_at(const std::vector<FlownTrackPoint>& track, double t_utc_s) {
    if (track.empty()) return PlanePoint{};
    if (t_utc_s <= track.front().t_utc_s) return track.front().position;
    for (std::size_t k = 1; k < track.size(); ++k) {
        if (t_utc_s <= track[k].t_utc_s) {
            const double span = track[k].t_utc_s - track[k - 1].t_utc_s;
            const double f = span > 0 ? (t_utc_s - track[k - 1].t_utc_s) / span : 1.0;
            const PlanePoint a = track[k - 1].position, b = track[k].position;
            return PlanePoint{a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m)};
        }
    }
    return track.back().position;
}

// The predicted track as flown (through its waypoint passings and
// surfacings) and the surfacings on it.
void draw_flown_track(std::ostringstream& svg, const MapFrame& m, const std::vector<FlownTrackPoint>& track, bool surfacings) {
    svg << "<polyline fill=\"none\" stroke=\"#08519c\" stroke-width=\"1.2\" stroke-dasharray=\"1 2\" points=\"";
    for (const FlownTrackPoint& p : track) svg << f1(m.sx(p.position.x_m)) << "," << f1(m.sy(p.position.y_m)) << " ";
    svg << "\"/>\n";
    if (!surfacings) return;
    svg << "<g fill=\"white\" stroke=\"#08519c\" stroke-width=\"1\">\n";
    for (const FlownTrackPoint& p : track) {
        if (p.kind != FlownTrackPoint::Kind::surfacing) continue;
        const double x = m.sx(p.position.x_m), y = m.sy(p.position.y_m);
        svg << "<path d=\"M" << f1(x) << " " << f1(y - 4) << " L" << f1(x + 3.5) << " " << f1(y + 2.5) << " L" << f1(x - 3.5) << " "
            << f1(y + 2.5) << " Z\"/>\n";
    }
    svg << "</g>\n";
}

// Restricted areas, the straight line, the lattice path, the route, the
// points its goto lists command (each joined to its planned point), its
// subordinate targets, the start and the goal.
void draw_route(std::ostringstream& svg, const MapFrame& m, const PlannedMission& plan) {
    const PlanRequest& r = m.r;
    // Restricted areas.
    for (const RestrictedArea& area : plan.areas) {
        svg << "<polygon fill=\"#e34a33\" fill-opacity=\"0.25\" stroke=\"#b30000\" stroke-width=\"1.5\" points=\"";
        for (std::size_t k = 0; k < area.vertex_count; ++k) {
            svg << f1(m.sx(area.vertices[k].x_m)) << "," << f1(m.sy(area.vertices[k].y_m)) << " ";
        }
        svg << "\"/>\n";
    }
    const auto polyline = [&](const std::vector<RouteWaypoint>& points, const char* style) {
        svg << "<polyline fill=\"none\" " << style << " points=\"";
        for (const RouteWaypoint& w : points) svg << f1(m.sx(w.plan.position.x_m)) << "," << f1(m.sy(w.plan.position.y_m)) << " ";
        svg << "\"/>\n";
    };
    svg << "<line x1=\"" << f1(m.sx(r.start.x_m)) << "\" y1=\"" << f1(m.sy(r.start.y_m)) << "\" x2=\"" << f1(m.sx(r.goal.x_m))
        << "\" y2=\"" << f1(m.sy(r.goal.y_m)) << "\" stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"2 4\"/>\n";
    polyline(plan.unsmoothed, "stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\"");
    polyline(plan.route, "stroke=\"#d7301f\" stroke-width=\"3\"");
    // Commanded points: where the goto files aim so that the glider passes the planned ones.
    svg << "<g stroke=\"#6a3d9a\" stroke-width=\"1.2\" fill=\"none\">\n";
    for (const RouteWaypoint& w : plan.route) {
        if (!w.commanded) continue;
        const double px = m.sx(w.plan.position.x_m), py = m.sy(w.plan.position.y_m);
        const double cx = m.sx(w.commanded_position.x_m), cy = m.sy(w.commanded_position.y_m);
        svg << "<line x1=\"" << f1(px) << "\" y1=\"" << f1(py) << "\" x2=\"" << f1(cx) << "\" y2=\"" << f1(cy) << "\"/>"
            << "<rect x=\"" << f1(cx - 3) << "\" y=\"" << f1(cy - 3) << "\" width=\"6\" height=\"6\"/>\n";
    }
    svg << "</g>\n";
    for (const RouteWaypoint& w : plan.route) {
        svg << "<circle cx=\"" << f1(m.sx(w.plan.position.x_m)) << "\" cy=\"" << f1(m.sy(w.plan.position.y_m))
            << "\" r=\"3\" fill=\"#d7301f\"/>\n";
    }
    for (const RouteWaypoint& t : plan.subordinate_targets) {
        const double x = m.sx(t.plan.position.x_m), y = m.sy(t.plan.position.y_m);
        svg << "<path d=\"M" << f1(x) << " " << f1(y - 7) << " L" << f1(x + 7) << " " << f1(y) << " L" << f1(x) << " "
            << f1(y + 7) << " L" << f1(x - 7) << " " << f1(y) << " Z\" fill=\"#fdae61\" stroke=\"black\"/>\n";
    }
    svg << "<circle cx=\"" << f1(m.sx(r.start.x_m)) << "\" cy=\"" << f1(m.sy(r.start.y_m))
        << "\" r=\"7\" fill=\"#1a9850\" stroke=\"black\"/>\n";
    svg << "<circle cx=\"" << f1(m.sx(r.goal.x_m)) << "\" cy=\"" << f1(m.sy(r.goal.y_m))
        << "\" r=\"7\" fill=\"#d73027\" stroke=\"black\"/>\n";

}

// The scale bar and the legend under the map.
void draw_legend(std::ostringstream& svg, const MapFrame& m, double max_speed) {
    const double width_m = m.r.region_max.x_m - m.r.region_min.x_m;
    // Scale bar: a round number of km about a fifth of the width.
    const double target_km = width_m / 5000.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(target_km)));
    const double bar_km = target_km / magnitude >= 5 ? 5 * magnitude : target_km / magnitude >= 2 ? 2 * magnitude : magnitude;
    const double bar_y = m.top + m.map_h + 25;
    svg << "<line x1=\"" << m.left << "\" y1=\"" << f1(bar_y) << "\" x2=\"" << f1(m.left + bar_km * 1000 * m.scale) << "\" y2=\""
        << f1(bar_y) << "\" stroke=\"black\" stroke-width=\"4\"/>\n";
    svg << "<text x=\"" << m.left << "\" y=\"" << f1(bar_y + 18) << "\">" << bar_km << " km</text>\n";
    // Legend.
    const double lx = m.left + 200, ly = m.top + m.map_h + 18;
    svg << "<g>\n";
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly
        << "\" stroke=\"#d7301f\" stroke-width=\"3\"/><text x=\"" << lx + 36 << "\" y=\"" << ly + 4
        << "\">planned (smoothed) route</text>\n";
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly + 18 << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly + 18
        << "\" stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6 3\"/><text x=\"" << lx + 36 << "\" y=\""
        << ly + 22 << "\">unsmoothed lattice path</text>\n";
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly + 36 << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly + 36
        << "\" stroke=\"black\" stroke-width=\"1.5\" stroke-dasharray=\"2 4\"/><text x=\"" << lx + 36 << "\" y=\""
        << ly + 40 << "\">straight line</text>\n";
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly + 54 << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly + 54
        << "\" stroke=\"#08519c\" stroke-width=\"1.2\" stroke-dasharray=\"1 2\"/><path d=\"M" << lx + 15 << " " << ly + 50 << " l3.5 6.5 l-7 0 Z\" "
        << "fill=\"white\" stroke=\"#08519c\"/><text x=\"" << lx + 36 << "\" y=\"" << ly + 58
        << "\">track as flown (predicted), surfacings</text>\n";
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly + 72 << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly + 72
        << "\" stroke=\"#6a3d9a\" stroke-width=\"1.2\"/><rect x=\"" << lx + 24 << "\" y=\"" << ly + 69
        << "\" width=\"6\" height=\"6\" fill=\"none\" stroke=\"#6a3d9a\"/><text x=\"" << lx + 36 << "\" y=\"" << ly + 76
        << "\">commanded point (goto file), from its planned point</text>\n";
    svg << "<rect x=\"" << lx + 220 << "\" y=\"" << ly - 6 << "\" width=\"14\" height=\"12\" fill=\"#c9b79c\"/><text x=\""
        << lx + 240 << "\" y=\"" << ly + 4 << "\">forecast land / no data; GSHHG land</text>\n";
    svg << "<rect x=\"" << lx + 220 << "\" y=\"" << ly + 12 << "\" width=\"14\" height=\"12\" fill=\"#e34a33\" "
        << "fill-opacity=\"0.25\" stroke=\"#b30000\"/><text x=\"" << lx + 240 << "\" y=\"" << ly + 22
        << "\">restricted area</text>\n";
    svg << "<circle cx=\"" << lx + 227 << "\" cy=\"" << ly + 36 << "\" r=\"5\" fill=\"#1a9850\" stroke=\"black\"/><text x=\""
        << lx + 240 << "\" y=\"" << ly + 40 << "\">start</text>\n";
    svg << "<circle cx=\"" << lx + 287 << "\" cy=\"" << ly + 36 << "\" r=\"5\" fill=\"#d73027\" stroke=\"black\"/><text x=\""
        << lx + 297 << "\" y=\"" << ly + 40 << "\">goal</text>\n";
    svg << "<path d=\"M" << lx + 337 << " " << ly + 30 << " l6 6 l-6 6 l-6 -6 Z\" fill=\"#fdae61\" stroke=\"black\"/><text x=\""
        << lx + 347 << "\" y=\"" << ly + 40 << "\">subordinate target</text>\n";
    for (int k = 0; k <= 10; ++k) {
        svg << "<rect x=\"" << f1(lx + 500 + 16 * k) << "\" y=\"" << ly - 6 << "\" width=\"16\" height=\"12\" fill=\""
            << speed_colour(k / 10.0) << "\"/>\n";
    }
    char label[96];
    std::snprintf(label, sizeof label, "current speed 0 - %.2f m/s", max_speed);
    svg << "<text x=\"" << lx + 500 << "\" y=\"" << ly + 22 << "\">" << label << "</text>\n";
}

}  // namespace

// The region's latitude and longitude range (its sides sampled).
GeoBox region_geo_box(const PlanRequest& r, const TransverseMercator& frame) {
    return geo_box_covering(frame, r.region_min, r.region_max);
}

// A round graticule step (degrees) giving about four to eight lines over `span_deg`.
double graticule_step_deg(double span_deg) {
    for (double step : {1.0 / 60, 2.0 / 60, 5.0 / 60, 10.0 / 60, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0}) {
        if (span_deg / step <= 8.0) return step;
    }
    return 20.0;
}

// "48°30'N", "52°W": degrees and whole minutes, the hemisphere after.
std::string degrees_label(double value_deg, bool latitude) {
    const char hemisphere = latitude ? (value_deg < 0 ? 'S' : 'N') : (value_deg < 0 ? 'W' : 'E');
    const long minutes = std::lround(std::fabs(value_deg) * 60.0);
    char text[32];
    if (minutes % 60 == 0) std::snprintf(text, sizeof text, "%ld\u00b0%c", minutes / 60, hemisphere);
    else std::snprintf(text, sizeof text, "%ld\u00b0%02ld'%c", minutes / 60, minutes % 60, hemisphere);
    return text;
}

std::optional<GshhgCoastline> map_coastline(const PlannedMission& plan, const TransverseMercator& frame) {
    if (!plan.coastline.used) return std::nullopt;
    const PlanRequest& r = plan.request;
    const double width_km = (r.region_max.x_m - r.region_min.x_m) / 1000.0;
    const char wanted = gshhg_resolution_for_extent(width_km);
    const std::string directory = plan.coastline.path.substr(0, plan.coastline.path.find_last_of('/'));
    const std::string path = find_gshhg_file(wanted, directory).value_or(plan.coastline.path);
    GeoBox box = region_geo_box(r, frame);
    box = GeoBox{box.south_deg - 0.05, box.west_deg - 0.05, box.north_deg + 0.05, box.east_deg + 0.05};
    return read_gshhg_coastline(path, box);
}

PlanPicture plan_picture(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field) {
    const TransverseMercator frame = tile_frame(tile.tile.header);
    return PlanPicture{flown_track(plan, field.field(), frame), map_coastline(plan, frame)};
}

std::string plan_map_svg(const PlannedMission& plan, const LoadedTile& tile, const MissionField& mission_field, const PlanPicture& picture) {
    const PlanRequest& r = plan.request;
    const MapFrame m(r);
    const TransverseMercator frame = tile_frame(tile.tile.header);
    const std::vector<FlownTrackPoint>& track = picture.track;
    // Four small maps of the currents along the way, under the legend.
    constexpr int kPanels = 4;
    const double gap = 12.0, panel_w = (m.map_w - (kPanels - 1) * gap) / kPanels;
    const MapFrame panel0(r, m.left, m.top + m.map_h + m.legend_h + 22, panel_w);
    const double panels_h = panel0.map_h + 40;
    std::ostringstream svg;
    svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\"" << f1(m.map_w + 2 * m.left)
        << "\" height=\"" << f1(m.map_h + m.top + m.legend_h + panels_h) << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg << "<text x=\"" << m.left << "\" y=\"22\" font-size=\"16\">glidepath plan: departure "
        << format_iso8601_utc(static_cast<std::int64_t>(r.depart_utc_s)) << ", arrival "
        << format_iso8601_utc(static_cast<std::int64_t>(plan.route.back().plan.arrival_utc_s)) << "</text>\n";
    svg << "<text x=\"" << m.left << "\" y=\"40\">currents at departure, near the surface; "
        << plan.field_description << "</text>\n";
    svg << "<rect x=\"" << m.left << "\" y=\"" << m.top << "\" width=\"" << f1(m.map_w) << "\" height=\"" << f1(m.map_h)
        << "\" fill=\"#eef4fa\" stroke=\"#888\"/>\n";
    svg << "<defs><clipPath id=\"map-area\"><rect x=\"" << m.left << "\" y=\"" << m.top << "\" width=\"" << f1(m.map_w)
        << "\" height=\"" << f1(m.map_h) << "\"/></clipPath></defs>\n";
    draw_land(svg, m, tile);
    const char coast_resolution = draw_coastline(svg, m, picture.coast, frame);
    draw_graticule(svg, m, frame);
    if (coast_resolution != 0) {
        svg << "<text x=\"" << f1(m.left + m.map_w) << "\" y=\"40\" text-anchor=\"end\">coastline GSHHG " << plan.coastline.version
            << " (" << coast_resolution << "); routes keep " << f1(plan.coastline.clearance_m / 1000.0) << " km off it</text>\n";
    }
    const double max_speed = draw_currents(svg, m, mission_field.field(), r.depart_utc_s);
    draw_route(svg, m, plan);
    draw_flown_track(svg, m, track, true);
    draw_legend(svg, m, max_speed);
    svg << "</g>\n";

    // Currents along the way: a quarter, half and three quarters of the way
    // and at the arrival, where the flown track puts the glider then.
    const double depart = r.depart_utc_s, arrive = track.empty() ? depart : track.back().t_utc_s;
    svg << "<text x=\"" << m.left << "\" y=\"" << f1(panel0.top - 8) << "\" font-size=\"13\">currents along the way "
        << "(same colours; the glider where the flown track puts it)</text>\n";
    for (int k = 0; k < kPanels; ++k) {
        const MapFrame p(r, m.left + k * (panel_w + gap), panel0.top, panel_w);
        const double t = depart + (k + 1.0) / kPanels * (arrive - depart);
        const std::string clip = "panel-" + std::to_string(k);
        svg << "<defs><clipPath id=\"" << clip << "\"><rect x=\"" << f1(p.left) << "\" y=\"" << f1(p.top) << "\" width=\""
            << f1(p.map_w) << "\" height=\"" << f1(p.map_h) << "\"/></clipPath></defs>\n";
        svg << "<rect x=\"" << f1(p.left) << "\" y=\"" << f1(p.top) << "\" width=\"" << f1(p.map_w) << "\" height=\"" << f1(p.map_h)
            << "\" fill=\"#eef4fa\" stroke=\"#888\"/>\n<g clip-path=\"url(#" << clip << ")\">\n";
        if (coast_resolution != 0) {
            // The main map's coast, scaled into the panel.
            const double s = p.scale / m.scale;
            svg << "<use xlink:href=\"#coast\" transform=\"translate(" << f1(p.left - m.left * s) << " "
                << f1(p.top - m.top * s) << ") scale(" << s << ")\"/>\n";
        }
        (void)draw_currents(svg, p, mission_field.field(), t, 18.0, max_speed);
        svg << "<polyline fill=\"none\" stroke=\"#d7301f\" stroke-width=\"1.5\" points=\"";
        for (const RouteWaypoint& w : plan.route) svg << f1(p.sx(w.plan.position.x_m)) << "," << f1(p.sy(w.plan.position.y_m)) << " ";
        svg << "\"/>\n";
        const PlanePoint at = position_at(track, t);
        svg << "<circle cx=\"" << f1(p.sx(at.x_m)) << "\" cy=\"" << f1(p.sy(at.y_m)) << "\" r=\"5\" fill=\"#ffd92f\" stroke=\"black\"/>\n</g>\n";
        svg << "<text x=\"" << f1(p.left) << "\" y=\"" << f1(p.top + p.map_h + 14) << "\" font-size=\"11\">day "
            << f1((t - depart) / 86400.0) << ": " << format_iso8601_utc(static_cast<std::int64_t>(t)) << "</text>\n";
    }
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace glidepath
