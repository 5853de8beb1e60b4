#include "search/coastline_clearance.hpp"

#include <cmath>

namespace glidepath {

namespace {

double point_box_distance(PlanePoint p, double x0, double y0, double x1, double y1) {
    const double dx = p.x_m < x0 ? x0 - p.x_m : p.x_m > x1 ? p.x_m - x1 : 0.0;
    const double dy = p.y_m < y0 ? y0 - p.y_m : p.y_m > y1 ? p.y_m - y1 : 0.0;
    return std::sqrt(dx * dx + dy * dy);
}

double point_segment_distance(double px, double py, PlanePoint a, PlanePoint b) {
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, len2 = dx * dx + dy * dy;
    double f = len2 > 0 ? ((px - a.x_m) * dx + (py - a.y_m) * dy) / len2 : 0.0;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    const double ex = a.x_m + f * dx - px, ey = a.y_m + f * dy - py;
    return std::sqrt(ex * ex + ey * ey);
}

// Whether segment a-b meets the box (Liang-Barsky clipping).
bool segment_meets_box(PlanePoint a, PlanePoint b, double x0, double y0, double x1, double y1) {
    double t0 = 0.0, t1 = 1.0;
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {a.x_m - x0, x1 - a.x_m, a.y_m - y0, y1 - a.y_m};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0.0) {
            if (q[k] < 0.0) return false;
            continue;
        }
        const double r = q[k] / p[k];
        if (p[k] < 0.0) {
            if (r > t1) return false;
            if (r > t0) t0 = r;
        } else {
            if (r < t0) return false;
            if (r < t1) t1 = r;
        }
    }
    return true;
}

}  // namespace

double segment_box_distance(PlanePoint a, PlanePoint b, double x0, double y0, double x1, double y1) {
    if (segment_meets_box(a, b, x0, y0, x1, y1)) return 0.0;
    // Apart: the nearest pair has an end of the segment or a corner of the box.
    double best = point_box_distance(a, x0, y0, x1, y1);
    const double to_b = point_box_distance(b, x0, y0, x1, y1);
    if (to_b < best) best = to_b;
    const double corners[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (const auto& c : corners) {
        const double d = point_segment_distance(c[0], c[1], a, b);
        if (d < best) best = d;
    }
    return best;
}

}  // namespace glidepath
