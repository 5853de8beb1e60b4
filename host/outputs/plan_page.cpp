#include "outputs/plan_page.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/gliderdos_files.hpp"
#include "common/utc_time.hpp"
#include "outputs/plan_map.hpp"
#include "plan/flown_plan.hpp"
#include "tiles/tile_frame.hpp"

namespace glidepath {

namespace {

// Kilometres from the region's south-west corner, to the metre.
double km(double metres) { return std::round(metres) / 1000.0; }

std::string gliderdos(double degrees) {
    char text[32];
    format_gliderdos_coordinate(degrees, text, sizeof text);
    return text;
}

// A lat/lon polyline as flat [x, y, x, y, ...] km, points nearer than
// `min_step_km` to the last kept dropped (the last always kept).
nlohmann::json plane_polyline(const std::vector<GeoPosition>& points, const TransverseMercator& frame, PlanePoint origin,
                              double min_step_km) {
    nlohmann::json flat = nlohmann::json::array();
    double last_x = 1e300, last_y = 1e300;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const PlanePoint p = frame.forward(GeoPoint{points[k].lat_deg, points[k].lon_deg});
        const double x = km(p.x_m - origin.x_m), y = km(p.y_m - origin.y_m);
        if (k > 0 && k + 1 < points.size() && std::hypot(x - last_x, y - last_y) < min_step_km) continue;
        flat.push_back(x);
        flat.push_back(y);
        last_x = x;
        last_y = y;
    }
    return flat;
}

nlohmann::json coast_json(const PlannedMission& plan, const std::optional<GshhgCoastline>& coast, const TransverseMercator& frame,
                          double min_step_km) {
    if (!coast) return nullptr;
    const PlanePoint origin = plan.request.region_min;
    nlohmann::json rings = nlohmann::json::array(), lines = nlohmann::json::array();
    for (const auto& ring : coast->land_rings) rings.push_back(plane_polyline(ring, frame, origin, min_step_km));
    for (const CoastlinePiece& piece : coast->pieces) {
        std::vector<GeoPosition> points = piece.points;
        if (piece.closed && !points.empty()) points.push_back(points.front());
        lines.push_back(plane_polyline(points, frame, origin, min_step_km));
    }
    return {{"label", "GSHHG " + coast->version + " (" + std::string(1, coast->resolution) + ")"},
            {"clearance_km", plan.coastline.clearance_m / 1000.0},
            {"rings", rings},
            {"lines", lines}};
}

// The forecast's land cells in the region, as [x0, y0, x1, y1] km.
nlohmann::json land_cells_json(const PlannedMission& plan, const LoadedTile& tile) {
    const PlanRequest& r = plan.request;
    const tile::TileHeader& h = tile.tile.header;
    nlohmann::json cells = nlohmann::json::array();
    for (std::uint32_t y = 0; y < h.ny; ++y) {
        for (std::uint32_t x = 0; x < h.nx; ++x) {
            if (tile.tile.valid_levels[y * h.nx + x] != 0) continue;
            const double cx = h.origin_x_m + x * h.spacing_m, cy = h.origin_y_m + y * h.spacing_m;
            if (cx < r.region_min.x_m - h.spacing_m || cx > r.region_max.x_m + h.spacing_m || cy < r.region_min.y_m - h.spacing_m ||
                cy > r.region_max.y_m + h.spacing_m) {
                continue;
            }
            std::uint32_t run = 1;
            while (x + run < h.nx && tile.tile.valid_levels[y * h.nx + x + run] == 0) ++run;
            cells.push_back({km(cx - 0.5 * h.spacing_m - r.region_min.x_m), km(cy - 0.5 * h.spacing_m - r.region_min.y_m),
                             km(cx + (run - 0.5) * h.spacing_m - r.region_min.x_m), km(cy + 0.5 * h.spacing_m - r.region_min.y_m)});
            x += run - 1;
        }
    }
    return cells;
}

// Parallels and meridians every round step, as km polylines with labels.
nlohmann::json graticule_json(const PlannedMission& plan, const TransverseMercator& frame) {
    const PlanRequest& r = plan.request;
    const GeoBox box = region_geo_box(r, frame);
    const double south = box.south_deg, north = box.north_deg, west = box.west_deg, east = box.east_deg;
    nlohmann::json lines = nlohmann::json::array();
    for (int axis = 0; axis < 2; ++axis) {
        const bool parallel = axis == 0;
        const double step = graticule_step_deg(parallel ? north - south : east - west);
        const double from = parallel ? south : west, to = parallel ? north : east;
        for (double v = std::ceil(from / step - 1e-9) * step; v <= to + 1e-9; v += step) {
            std::vector<GeoPosition> points;
            for (int k = 0; k <= 48; ++k) {
                const double f = k / 48.0;
                points.push_back(parallel ? GeoPosition{v, west + f * (east - west)} : GeoPosition{south + f * (north - south), v});
            }
            lines.push_back({{"label", degrees_label(v, parallel)}, {"parallel", parallel}, {"points", plane_polyline(points, frame, r.region_min, 0.0)}});
        }
    }
    return lines;
}

// Surface currents on a grid at times through the plan: u and v (m/s,
// plane x/y; null where there is none) per frame.
nlohmann::json currents_json(const PlannedMission& plan, const CurrentField& field, double arrive_utc_s) {
    const PlanRequest& r = plan.request;
    const double width_m = r.region_max.x_m - r.region_min.x_m, height_m = r.region_max.y_m - r.region_min.y_m;
    const int cols = 28, rows = std::max(4, static_cast<int>(std::lround(cols * height_m / width_m)));
    const double dx = width_m / cols, dy = height_m / rows;
    const double span_s = std::max(3600.0, arrive_utc_s - r.depart_utc_s);
    const double step_s = std::max(3600.0, std::ceil(span_s / 48.0 / 3600.0) * 3600.0);
    nlohmann::json times = nlohmann::json::array(), u = nlohmann::json::array(), v = nlohmann::json::array();
    double max_speed = 0.05;
    for (double t = r.depart_utc_s; t <= arrive_utc_s + step_s; t += step_s) {
        nlohmann::json fu = nlohmann::json::array(), fv = nlohmann::json::array();
        for (int j = 0; j < rows; ++j) {
            for (int i = 0; i < cols; ++i) {
                const CurrentSample c = field.sample(r.region_min.x_m + (i + 0.5) * dx, r.region_min.y_m + (j + 0.5) * dy, 0.0, t);
                if (!has_current(c.status)) {
                    fu.push_back(nullptr);
                    fv.push_back(nullptr);
                    continue;
                }
                fu.push_back(std::round(c.u_m_s * 1000.0) / 1000.0);
                fv.push_back(std::round(c.v_m_s * 1000.0) / 1000.0);
                max_speed = std::max(max_speed, std::hypot(c.u_m_s, c.v_m_s));
            }
        }
        times.push_back(t - r.depart_utc_s);
        u.push_back(fu);
        v.push_back(fv);
    }
    return {{"cols", cols}, {"rows", rows}, {"dx_km", dx / 1000.0}, {"dy_km", dy / 1000.0}, {"times_s", times},
            {"max_m_s", max_speed}, {"u", u}, {"v", v}};
}

// The page's data: everything drawn and tabled.
nlohmann::json page_data(const PlannedMission& plan, const LoadedTile& tile, const MissionField& mission_field, const PlanPicture& picture) {
    const PlanRequest& r = plan.request;
    const TransverseMercator frame = tile_frame(tile.tile.header);
    const std::vector<FlownTrackPoint>& track = picture.track;
    const double depart = r.depart_utc_s;
    const double arrive = track.empty() ? plan.route.back().plan.arrival_utc_s : track.back().t_utc_s;
    const PlanePoint o = r.region_min;
    const auto xy = [&](PlanePoint p) { return nlohmann::json::array({km(p.x_m - o.x_m), km(p.y_m - o.y_m)}); };
    const double width_km = (r.region_max.x_m - r.region_min.x_m) / 1000.0;

    nlohmann::json route = nlohmann::json::array(), commanded = nlohmann::json::array(), targets = nlohmann::json::array();
    nlohmann::json waypoints = nlohmann::json::array();
    for (std::size_t k = 0; k < plan.route.size(); ++k) {
        const RouteWaypoint& w = plan.route[k];
        route.push_back({km(w.plan.position.x_m - o.x_m), km(w.plan.position.y_m - o.y_m), w.plan.arrival_utc_s - depart});
        if (w.commanded) commanded.push_back({xy(w.plan.position), xy(w.commanded_position)});
        waypoints.push_back({{"n", k},
                             {"lat", gliderdos(w.geo.lat_deg)},
                             {"lon", gliderdos(w.geo.lon_deg)},
                             {"arrival", format_iso8601_utc(static_cast<std::int64_t>(w.plan.arrival_utc_s))},
                             {"commanded", w.commanded ? gliderdos(w.commanded->lat_deg) + " " + gliderdos(w.commanded->lon_deg) : ""}});
    }
    for (const RouteWaypoint& t : plan.subordinate_targets) targets.push_back(xy(t.plan.position));
    nlohmann::json flown = nlohmann::json::array(), surfacings = nlohmann::json::array();
    for (const FlownTrackPoint& p : track) {
        flown.push_back({p.t_utc_s - depart, km(p.position.x_m - o.x_m), km(p.position.y_m - o.y_m), static_cast<int>(p.kind)});
        if (p.kind == FlownTrackPoint::Kind::surfacing) {
            const GeoPoint g = frame.inverse(p.position);
            surfacings.push_back({{"n", surfacings.size() + 1},
                                  {"time", format_iso8601_utc(static_cast<std::int64_t>(p.t_utc_s))},
                                  {"lat", gliderdos(g.lat_deg)},
                                  {"lon", gliderdos(g.lon_deg)}});
        }
    }
    nlohmann::json areas = nlohmann::json::array();
    for (const RestrictedArea& a : plan.areas) {
        nlohmann::json flat = nlohmann::json::array();
        for (std::size_t k = 0; k < a.vertex_count; ++k) {
            flat.push_back(km(a.vertices[k].x_m - o.x_m));
            flat.push_back(km(a.vertices[k].y_m - o.y_m));
        }
        areas.push_back(flat);
    }
    return {{"depart", format_iso8601_utc(static_cast<std::int64_t>(depart))},
            {"arrive", format_iso8601_utc(static_cast<std::int64_t>(arrive))},
            {"depart_s", depart},
            {"duration_s", arrive - depart},
            {"arrived", !track.empty() && track.back().kind == FlownTrackPoint::Kind::arrival},
            {"region_km", {width_km, (r.region_max.y_m - r.region_min.y_m) / 1000.0}},
            {"field", plan.field_description},
            {"coast", coast_json(plan, picture.coast, frame, width_km / 3000.0)},
            {"land_cells", land_cells_json(plan, tile)},
            {"areas", areas},
            {"graticule", graticule_json(plan, frame)},
            {"start", xy(r.start)},
            {"goal", xy(r.goal)},
            {"route", route},
            {"commanded", commanded},
            {"targets", targets},
            {"track", flown},
            {"currents", currents_json(plan, mission_field.field(), arrive)},
            {"waypoints", waypoints},
            {"surfacings", surfacings},
            {"notes", plan.notes}};
}

// The page: its style, layout and script; the data goes in the
// <script type="application/json"> between them.
constexpr const char* kPageHead = R"PAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>glidepath plan</title>
<style>
body { font-family: sans-serif; margin: 12px; color: #222; }
#error { display: none; background: #b30000; color: white; padding: 6px; }
#bar { margin: 6px 0; }
#bar button { width: 2em; }
#slider { width: 520px; vertical-align: middle; }
canvas { border: 1px solid #888; cursor: grab; display: block; }
table { border-collapse: collapse; margin: 6px 0; font-size: 12px; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: left; }
h2 { font-size: 15px; margin: 14px 0 4px; }
.note { font-size: 12px; margin: 2px 0; }
</style></head>
<body data-ready="0">
<div id="error"></div>
<div id="title"></div>
<div id="bar"><button id="zoom-in" title="zoom in">+</button><button id="zoom-out" title="zoom out">&minus;</button>
<button id="reset" title="whole region" style="width:auto">whole region</button>
&nbsp; time <input id="slider" type="range" min="0" max="1" step="0.25" value="0"> <span id="when"></span></div>
<canvas id="map" width="900" height="600"></canvas>
<div id="legend" style="font-size:12px;margin-top:4px"></div>
<h2>Waypoints</h2><table id="waypoints"></table>
<h2>Surfacings (predicted)</h2><table id="surfacings"></table>
<h2>Notes</h2><div id="notes"></div>
<script type="application/json" id="plan-data">)PAGE";

constexpr const char* kPageTail = R"PAGE(</script>
<script>
"use strict";
window.addEventListener("error", function (e) {
  document.body.dataset.error = String(e.message);
  var box = document.getElementById("error");
  box.style.display = "block";
  box.textContent = "page error: " + e.message;
});
var D = JSON.parse(document.getElementById("plan-data").textContent);
var canvas = document.getElementById("map"), ctx = canvas.getContext("2d");
var W = canvas.width, H = Math.max(300, Math.round(W * D.region_km[1] / D.region_km[0]));
canvas.height = H;
var view = {s: W / D.region_km[0], ox: 0, oy: H};
var hours = 0;
function px(x) { return view.ox + x * view.s; }
function py(y) { return view.oy - y * view.s; }
function speedColour(f) {
  f = Math.max(0, Math.min(1, f));
  var stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  var p = f * 4, k = Math.min(3, Math.floor(p)), t = p - k, c = [0, 1, 2].map(function (i) {
    return Math.round(stops[k][i] + t * (stops[k + 1][i] - stops[k][i]));
  });
  return "rgb(" + c.join(",") + ")";
}
function flat(points, close) {
  ctx.moveTo(px(points[0]), py(points[1]));
  for (var i = 2; i < points.length; i += 2) ctx.lineTo(px(points[i]), py(points[i + 1]));
  if (close) ctx.closePath();
}
// Where the flown track puts the glider `t` seconds after departure.
function gliderAt(t) {
  var tr = D.track;
  if (t <= tr[0][0]) return [tr[0][1], tr[0][2]];
  for (var k = 1; k < tr.length; k++) {
    if (t <= tr[k][0]) {
      var span = tr[k][0] - tr[k - 1][0], f = span > 0 ? (t - tr[k - 1][0]) / span : 1;
      return [tr[k - 1][1] + f * (tr[k][1] - tr[k - 1][1]), tr[k - 1][2] + f * (tr[k][2] - tr[k - 1][2])];
    }
  }
  return [tr[tr.length - 1][1], tr[tr.length - 1][2]];
}
// The currents at `t`: linear between the two frames around it.
function currentsAt(t) {
  var c = D.currents, times = c.times_s, k = 0;
  while (k + 1 < times.length && times[k + 1] <= t) k++;
  var k1 = Math.min(k + 1, times.length - 1), span = times[k1] - times[k];
  var f = span > 0 ? Math.max(0, Math.min(1, (t - times[k]) / span)) : 0;
  return {k: k, k1: k1, f: f};
}
function drawCurrents(t) {
  var c = D.currents, at = currentsAt(t), arrow = 0.9 * Math.min(c.dx_km, c.dy_km) * view.s / c.max_m_s;
  ctx.lineWidth = 1.4;
  for (var j = 0; j < c.rows; j++) {
    for (var i = 0; i < c.cols; i++) {
      var n = j * c.cols + i, u0 = c.u[at.k][n], v0 = c.v[at.k][n], u1 = c.u[at.k1][n], v1 = c.v[at.k1][n];
      if (u0 === null || u1 === null) continue;
      var u = u0 + at.f * (u1 - u0), v = v0 + at.f * (v1 - v0), speed = Math.hypot(u, v);
      if (speed < 1e-4) continue;
      var x0 = px((i + 0.5) * c.dx_km), y0 = py((j + 0.5) * c.dy_km), x1 = x0 + u * arrow, y1 = y0 - v * arrow;
      var ux = u / speed, uy = -v / speed, head = Math.min(6, 0.35 * speed * arrow);
      ctx.strokeStyle = speedColour(speed / c.max_m_s);
      ctx.beginPath();
      ctx.moveTo(x0, y0); ctx.lineTo(x1, y1);
      ctx.moveTo(x1 - head * (ux - 0.5 * uy), y1 - head * (uy + 0.5 * ux)); ctx.lineTo(x1, y1);
      ctx.lineTo(x1 - head * (ux + 0.5 * uy), y1 - head * (uy - 0.5 * ux));
      ctx.stroke();
    }
  }
}
function dot(p, r, fill, stroke) {
  ctx.beginPath(); ctx.arc(px(p[0]), py(p[1]), r, 0, 2 * Math.PI);
  ctx.fillStyle = fill; ctx.fill(); ctx.strokeStyle = stroke || "black"; ctx.lineWidth = 1; ctx.stroke();
}
function draw() {
  var t = hours * 3600;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.fillStyle = "#eef4fa"; ctx.fillRect(0, 0, W, H);
  ctx.fillStyle = "#c9b79c";
  D.land_cells.forEach(function (c) { ctx.fillRect(px(c[0]), py(c[3]), (c[2] - c[0]) * view.s, (c[3] - c[1]) * view.s); });
  if (D.coast) {
    ctx.beginPath(); D.coast.rings.forEach(function (r) { if (r.length >= 6) flat(r, true); });
    ctx.fillStyle = "#d9cbb0"; ctx.fill("evenodd");
    ctx.beginPath(); D.coast.lines.forEach(function (l) { if (l.length >= 4) flat(l, false); });
    ctx.strokeStyle = "#5a4a32"; ctx.lineWidth = 1; ctx.stroke();
  }
  ctx.font = "10px sans-serif"; ctx.fillStyle = "#334"; ctx.strokeStyle = "#7a8a99"; ctx.lineWidth = 0.6;
  ctx.setLineDash([3, 3]);
  D.graticule.forEach(function (g) {
    ctx.beginPath(); flat(g.points, false); ctx.stroke();
    for (var i = 0; i + 1 < g.points.length; i += 2) {
      var x = px(g.points[i]), y = py(g.points[i + 1]);
      if (x >= 0 && x <= W && y >= 0 && y <= H) {
        if (g.parallel) ctx.fillText(g.label, 3, y - 2); else ctx.fillText(g.label, x + 2, H - 4);
        break;
      }
    }
  });
  ctx.setLineDash([]);
  D.areas.forEach(function (a) {
    ctx.beginPath(); flat(a, true); ctx.fillStyle = "rgba(227,74,51,0.25)"; ctx.fill();
    ctx.strokeStyle = "#b30000"; ctx.lineWidth = 1.5; ctx.stroke();
  });
  drawCurrents(t);
  ctx.setLineDash([2, 4]); ctx.strokeStyle = "black"; ctx.lineWidth = 1.5;
  ctx.beginPath(); ctx.moveTo(px(D.start[0]), py(D.start[1])); ctx.lineTo(px(D.goal[0]), py(D.goal[1])); ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = "#d7301f"; ctx.lineWidth = 3; ctx.beginPath();
  D.route.forEach(function (w, i) { if (i === 0) ctx.moveTo(px(w[0]), py(w[1])); else ctx.lineTo(px(w[0]), py(w[1])); });
  ctx.stroke();
  ctx.strokeStyle = "#6a3d9a"; ctx.lineWidth = 1.2;
  D.commanded.forEach(function (c) {
    ctx.beginPath(); ctx.moveTo(px(c[0][0]), py(c[0][1])); ctx.lineTo(px(c[1][0]), py(c[1][1])); ctx.stroke();
    ctx.strokeRect(px(c[1][0]) - 3, py(c[1][1]) - 3, 6, 6);
  });
  ctx.setLineDash([1, 2]); ctx.strokeStyle = "#08519c"; ctx.beginPath();
  D.track.forEach(function (p, i) { if (i === 0) ctx.moveTo(px(p[1]), py(p[2])); else ctx.lineTo(px(p[1]), py(p[2])); });
  ctx.stroke(); ctx.setLineDash([]);
  D.track.forEach(function (p) {
    if (p[3] !== 2) return;
    var x = px(p[1]), y = py(p[2]);
    ctx.beginPath(); ctx.moveTo(x, y - 4); ctx.lineTo(x + 3.5, y + 2.5); ctx.lineTo(x - 3.5, y + 2.5); ctx.closePath();
    ctx.fillStyle = "white"; ctx.fill(); ctx.strokeStyle = "#08519c"; ctx.lineWidth = 1; ctx.stroke();
  });
  D.targets.forEach(function (p) {
    var x = px(p[0]), y = py(p[1]);
    ctx.beginPath(); ctx.moveTo(x, y - 7); ctx.lineTo(x + 7, y); ctx.lineTo(x, y + 7); ctx.lineTo(x - 7, y); ctx.closePath();
    ctx.fillStyle = "#fdae61"; ctx.fill(); ctx.strokeStyle = "black"; ctx.stroke();
  });
  dot(D.start, 7, "#1a9850");
  dot(D.goal, 7, "#d73027");
  var g = gliderAt(t);
  dot(g, 8, "#ffd92f");
  document.body.dataset.gliderPx = px(g[0]).toFixed(1) + "," + py(g[1]).toFixed(1);
  var when = new Date((D.depart_s + t) * 1000).toISOString().replace(".000", "");
  document.getElementById("when").textContent = "+" + hours.toFixed(2) + " h: " + when;
  document.body.dataset.ready = "1";
}
function setHours(h) {
  hours = Math.max(0, Math.min(D.duration_s / 3600, h));
  document.getElementById("slider").value = hours;
  draw();
}
function fromFragment() {
  var m = /t=([0-9.]+)/.exec(location.hash);
  setHours(m ? parseFloat(m[1]) : 0);
}
function zoom(factor, mx, my) {
  var x = (mx - view.ox) / view.s, y = (view.oy - my) / view.s;
  view.s *= factor; view.ox = mx - x * view.s; view.oy = my + y * view.s;
  draw();
}
function table(id, rows, columns) {
  var t = document.getElementById(id), head = t.insertRow();
  columns.forEach(function (c) { var th = document.createElement("th"); th.textContent = c[1]; head.appendChild(th); });
  rows.forEach(function (r) {
    var row = t.insertRow();
    columns.forEach(function (c) { row.insertCell().textContent = r[c[0]]; });
  });
}
document.getElementById("title").innerHTML = "<b>glidepath plan</b>: departure " + D.depart + ", " +
  (D.arrived ? "arrival as flown " : "flight ends ") + D.arrive + " &nbsp; <small>" + D.field + "</small>";
var legend = "route (red), lattice path, straight line (dotted), track as flown (blue dots) with surfacings (triangles), " +
  "commanded points (purple squares), subordinate targets (orange), the glider (yellow); currents 0 - " +
  D.currents.max_m_s.toFixed(2) + " m/s";
if (D.coast) legend += "; coastline " + D.coast.label + ", routes keep " + D.coast.clearance_km.toFixed(1) + " km off it";
document.getElementById("legend").textContent = legend;
var slider = document.getElementById("slider");
slider.max = (D.duration_s / 3600).toFixed(2);
slider.addEventListener("input", function () {
  hours = parseFloat(slider.value);
  history.replaceState(null, "", "#t=" + hours);
  draw();
});
window.addEventListener("hashchange", fromFragment);
document.getElementById("zoom-in").onclick = function () { zoom(1.5, W / 2, H / 2); };
document.getElementById("zoom-out").onclick = function () { zoom(1 / 1.5, W / 2, H / 2); };
document.getElementById("reset").onclick = function () { view = {s: W / D.region_km[0], ox: 0, oy: H}; draw(); };
canvas.addEventListener("wheel", function (e) {
  e.preventDefault();
  var b = canvas.getBoundingClientRect();
  zoom(e.deltaY < 0 ? 1.25 : 0.8, e.clientX - b.left, e.clientY - b.top);
}, {passive: false});
var drag = null;
canvas.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; canvas.style.cursor = "grabbing"; });
window.addEventListener("mouseup", function () { drag = null; canvas.style.cursor = "grab"; });
window.addEventListener("mousemove", function (e) {
  if (!drag) return;
  view.ox += e.clientX - drag[0]; view.oy += e.clientY - drag[1]; drag = [e.clientX, e.clientY];
  draw();
});
table("waypoints", D.waypoints, [["n", "#"], ["lat", "lat (GliderDOS)"], ["lon", "lon"], ["arrival", "passed (as flown)"],
  ["commanded", "commanded in the goto file"]]);
table("surfacings", D.surfacings, [["n", "#"], ["time", "surfaces"], ["lat", "lat"], ["lon", "lon"]]);
D.notes.forEach(function (n) {
  var p = document.createElement("div"); p.className = "note"; p.textContent = n;
  document.getElementById("notes").appendChild(p);
});
fromFragment();
</script>
</body></html>
)PAGE";

}  // namespace

std::string plan_page_html(const PlannedMission& plan, const LoadedTile& tile, const MissionField& field, const PlanPicture& picture) {
    std::string data = page_data(plan, tile, field, picture).dump();
    // Inside <script>, "</" would end it early.
    for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 2)) data.replace(at, 2, "<\\/");
    return std::string(kPageHead) + data + kPageTail;
}

}  // namespace glidepath
