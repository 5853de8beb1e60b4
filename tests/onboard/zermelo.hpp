// The continuous optimum, independently of the planner: Zermelo's navigation
// equation integrated by RK4 from the start for an initial heading, shot over
// the heading until the trajectory passes through the goal. The test oracle
// for time-optimal paths in analytic flows.
#pragma once

#include <cmath>

#include "analytic_plane_fields.hpp"
#include "glidepath/units.hpp"

namespace glidepath::test {

struct ZermeloResult {
    bool reached = false;
    double time_s = 0.0;
    double miss_m = 0.0;
    double heading_rad = 0.0;
};

// Heading theta is the direction of the through-water velocity (radians
// from +x). d theta/dt = sin^2 v_x + sin cos (u_x - v_y) - cos^2 u_y.
inline ZermeloResult zermelo_shot(const PlaneFunctionField& field, double speed, double x0, double y0, double t0,
                                  double gx, double gy, double theta0, double max_time_s, double dt = 20.0) {
    const auto rhs = [&](double x, double y, double th, double t, double out[3]) {
        double u, v, ux1, vx1, ux2, vx2, uy1, vy1, uy2, vy2;
        const double h = 1.0;
        field.velocity(x, y, t, u, v);
        field.velocity(x + h, y, t, ux1, vx1);
        field.velocity(x - h, y, t, ux2, vx2);
        field.velocity(x, y + h, t, uy1, vy1);
        field.velocity(x, y - h, t, uy2, vy2);
        const double u_x = (ux1 - ux2) / (2 * h), v_x = (vx1 - vx2) / (2 * h);
        const double u_y = (uy1 - uy2) / (2 * h), v_y = (vy1 - vy2) / (2 * h);
        const double s = std::sin(th), c = std::cos(th);
        out[0] = speed * c + u;
        out[1] = speed * s + v;
        out[2] = s * s * v_x + s * c * (u_x - v_y) - c * c * u_y;
    };
    ZermeloResult best;
    best.miss_m = 1e300;
    best.heading_rad = theta0;
    double x = x0, y = y0, th = theta0, t = t0;
    double previous_distance = std::hypot(gx - x, gy - y);
    const double give_up_distance = 1.5 * previous_distance + 10000.0;
    while (t - t0 < max_time_s) {
        double k1[3], k2[3], k3[3], k4[3];
        rhs(x, y, th, t, k1);
        rhs(x + dt / 2 * k1[0], y + dt / 2 * k1[1], th + dt / 2 * k1[2], t + dt / 2, k2);
        rhs(x + dt / 2 * k2[0], y + dt / 2 * k2[1], th + dt / 2 * k2[2], t + dt / 2, k3);
        rhs(x + dt * k3[0], y + dt * k3[1], th + dt * k3[2], t + dt, k4);
        const double nx = x + dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
        const double ny = y + dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
        th += dt / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
        // Closest approach within this step (linear between the two points).
        const double sx = nx - x, sy = ny - y, len2 = sx * sx + sy * sy;
        double f = len2 > 0 ? ((gx - x) * sx + (gy - y) * sy) / len2 : 0.0;
        f = f < 0 ? 0 : (f > 1 ? 1 : f);
        const double miss = std::hypot(x + f * sx - gx, y + f * sy - gy);
        if (miss < best.miss_m) {
            best.miss_m = miss;
            best.time_s = t + f * dt - t0;
        }
        x = nx;
        y = ny;
        t += dt;
        const double d = std::hypot(gx - x, gy - y);
        if (d > previous_distance && best.miss_m < 2000 && d > best.miss_m + 20000) break;  // moving away for good
        if (d > give_up_distance) break;                                                   // lost
        previous_distance = d;
    }
    best.reached = best.miss_m < 50.0;
    return best;
}

// Shoots over the initial heading: a scan, then golden-section refinement of
// the miss distance around each promising heading; returns the quickest
// trajectory that reaches the goal (within 50 m).
inline ZermeloResult zermelo_optimum(const PlaneFunctionField& field, double speed, double x0, double y0, double t0,
                                     double gx, double gy, double max_time_s) {
    const int scan = 180;
    double misses[scan];
    for (int k = 0; k < scan; ++k) {
        misses[k] = zermelo_shot(field, speed, x0, y0, t0, gx, gy, -kPi + 2 * kPi * k / scan, max_time_s, 240.0).miss_m;
    }
    ZermeloResult best;
    best.time_s = 1e300;
    for (int k = 0; k < scan; ++k) {
        const double left = misses[(k + scan - 1) % scan], right = misses[(k + 1) % scan];
        if (!(misses[k] <= left && misses[k] <= right) || misses[k] > 20000) continue;  // local minima only
        double a = -kPi + 2 * kPi * (k - 1) / scan, b = -kPi + 2 * kPi * (k + 1) / scan;
        const double g = 0.5 * (std::sqrt(5.0) - 1);
        for (int it = 0; it < 40; ++it) {
            const double c = b - g * (b - a), d = a + g * (b - a);
            const double fc = zermelo_shot(field, speed, x0, y0, t0, gx, gy, c, max_time_s, 60.0).miss_m;
            const double fd = zermelo_shot(field, speed, x0, y0, t0, gx, gy, d, max_time_s, 60.0).miss_m;
            if (fc < fd) b = d; else a = c;
        }
        // Polish with the fine step: golden section again over a narrow bracket.
        double lo = 0.5 * (a + b) - 1e-3, hi = 0.5 * (a + b) + 1e-3;
        for (int it = 0; it < 30; ++it) {
            const double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
            const double fc = zermelo_shot(field, speed, x0, y0, t0, gx, gy, c, max_time_s, 10.0).miss_m;
            const double fd = zermelo_shot(field, speed, x0, y0, t0, gx, gy, d, max_time_s, 10.0).miss_m;
            if (fc < fd) hi = d; else lo = c;
        }
        const ZermeloResult shot = zermelo_shot(field, speed, x0, y0, t0, gx, gy, 0.5 * (lo + hi), max_time_s, 10.0);
        if (shot.reached && shot.time_s < best.time_s) best = shot;
    }
    return best;
}

}  // namespace glidepath::test
