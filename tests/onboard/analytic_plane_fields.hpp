// Currents defined directly in plane metres, for planner tests and the
// Zermelo oracle: exact fields with derivatives, no tile in between.
#pragma once

#include <cmath>
#include <functional>
#include <limits>

#include "base/current_field.hpp"
#include "glidepath/units.hpp"

namespace glidepath::test {

class PlaneFunctionField final : public CurrentField {
public:
    using Function = std::function<void(double x, double y, double t, double& u, double& v)>;
    using Water = std::function<bool(double x, double y)>;
    // `speed_bound_m_s`: the flow's largest speed, if known (A*'s bound).
    explicit PlaneFunctionField(Function f, Water water = nullptr,
                                double speed_bound_m_s = std::numeric_limits<double>::infinity())
        : f_(std::move(f)), water_(std::move(water)), speed_bound_m_s_(speed_bound_m_s) {}
    CurrentSample sample(double x, double y, double, double t) const override {
        CurrentSample s;
        if (water_ && !water_(x, y)) {
            s.status = SampleStatus::land;
            return s;
        }
        f_(x, y, t, s.u_m_s, s.v_m_s);
        return s;
    }
    double seabed_depth_m(double x, double y) const override { return water_ && !water_(x, y) ? -1.0 : 1e9; }
    double speed_bound_m_s() const override { return speed_bound_m_s_; }
    void velocity(double x, double y, double t, double& u, double& v) const { f_(x, y, t, u, v); }

private:
    Function f_;
    Water water_;
    double speed_bound_m_s_;
};

inline PlaneFunctionField::Function uniform_flow(double u0, double v0) {
    return [=](double, double, double, double& u, double& v) { u = u0; v = v0; };
}
// u = rate * y: a linear shear.
inline PlaneFunctionField::Function shear_flow(double rate_per_s) {
    return [=](double, double y, double, double& u, double& v) { u = rate_per_s * y; v = 0; };
}
// u = U sech^2((y - y0) / w): a steady eastward jet.
inline PlaneFunctionField::Function jet_flow(double speed, double y0, double width) {
    return [=](double, double y, double, double& u, double& v) {
        const double c = std::cosh((y - y0) / width);
        u = speed / (c * c);
        v = 0;
    };
}
// The time-periodic double gyre over [x0, x0 + 2L] x [y0, y0 + L].
inline PlaneFunctionField::Function double_gyre_flow(double amplitude, double x0, double y0, double length,
                                                     double epsilon, double period_s) {
    return [=](double x, double y, double t, double& u, double& v) {
        const double X = (x - x0) / length, Y = (y - y0) / length;
        const double s = epsilon * std::sin(2 * kPi * t / period_s);
        const double f = s * X * X + (1 - 2 * s) * X, df = 2 * s * X + 1 - 2 * s;
        u = -amplitude * std::sin(kPi * f) * std::cos(kPi * Y);
        v = amplitude * std::cos(kPi * f) * std::sin(kPi * Y) * df;
    };
}

}  // namespace glidepath::test
