// What the cost function asks of an ocean: the current at a position (tile
// x/y metres), depth (m, positive down) and time (UTC seconds), or why there
// is none. Implemented onboard from tiles (TileCurrentModel) and on the host
// with higher-order interpolation.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "glidepath/units.hpp"

namespace glidepath {

enum class SampleStatus : std::uint8_t {
    ok = 0,
    held_first_step,  // before the forecast: the first step's current, as the paper does
    held_last_step,   // after the forecast: the last step's current
    outside_region,   // not navigable: beyond the tile
    land,             // not navigable: no water at any depth here
    below_seabed,     // not navigable: deeper than the deepest valid level here
};

// True for the statuses that carry a usable current.
inline bool has_current(SampleStatus status) {
    return status == SampleStatus::ok || status == SampleStatus::held_first_step ||
           status == SampleStatus::held_last_step;
}

// Upper bounds on the current over every sample a field gives inside a
// region (any depth, any time): along_m_s[k] bounds e_k . c for the unit
// vector e_k at angle 2 pi k / kBoundDirections from x, speed_m_s bounds |c|.
// `water` is false when no sample there has a current.
inline constexpr int kBoundDirections = 16;
struct CurrentBounds {
    float along_m_s[kBoundDirections] = {};
    float speed_m_s = 0.0f;
    bool water = true;
};

// A unit direction e as a e_k + b e_(k+1), a, b >= 0, over the bound
// directions e_k (angle 2 pi k / kBoundDirections): e . c <= a M_k + b M_(k+1)
// wherever e_k . c <= M_k.
struct BoundDirection {
    int k = 0;
    double a = 1.0, b = 0.0;
};
BoundDirection bound_direction(double ex, double ey);

// The most e . c can be where the current obeys `bounds`.
inline double along_bound_m_s(const CurrentBounds& bounds, const BoundDirection& d) {
    const int next = (d.k + 1) % kBoundDirections;
    return d.a * bounds.along_m_s[d.k] + d.b * bounds.along_m_s[next];
}

// The smallest float no less than value (bounds kept in floats stay bounds);
// +infinity for NaN.
inline float float_at_least(double value) {
    if (!(value == value)) return std::numeric_limits<float>::infinity();
    float rounded = static_cast<float>(value);
    if (static_cast<double>(rounded) < value) rounded = std::nextafter(rounded, std::numeric_limits<float>::infinity());
    return rounded;
}

struct CurrentSample {
    double u_m_s = 0.0;  // along tile x (grid east)
    double v_m_s = 0.0;  // along tile y (grid north)
    SampleStatus status = SampleStatus::ok;
};

// What a glider finds at a point: the current it flies in, or why it
// cannot be there (`water` false; status land, outside_region or below_seabed).
struct WaterSample {
    CurrentSample current;
    bool water = true;
};

class CurrentField {
public:
    virtual ~CurrentField() = default;
    // The current at (x, y, depth, t); status says whether there is one.
    virtual CurrentSample sample(double x_m, double y_m, double depth_m, double t_utc_s) const = 0;
    // Deepest depth with valid data at (x, y), or a negative value where
    // there is no water (land or outside); +infinity where the forecast
    // shows no seabed (every level valid).
    virtual double seabed_depth_m(double x_m, double y_m) const = 0;
    // The current a glider meets at (x, y, t) flying at nominal_depth_m, or
    // at the seabed less altitude_margin_m where that is shallower; no water
    // where the seabed is shallower than the margin, or there is none. (The
    // seabed and the sample as one question: a field that finds both in one
    // look-up answers it so.)
    virtual WaterSample sample_in_water(double x_m, double y_m, double nominal_depth_m, double altitude_margin_m,
                                        double t_utc_s) const {
        WaterSample result;
        const double seabed_m = seabed_depth_m(x_m, y_m);
        const double allowed_m = seabed_m - altitude_margin_m;
        if (seabed_m < 0.0 || allowed_m < 0.0) {
            result.water = false;
            // No water here: the field says whether that is land or beyond it.
            const SampleStatus why = seabed_m < 0.0 ? sample(x_m, y_m, 0.0, t_utc_s).status : SampleStatus::below_seabed;
            result.current.status = why == SampleStatus::outside_region ? SampleStatus::outside_region
                                    : seabed_m < 0.0                    ? SampleStatus::land
                                                                        : SampleStatus::below_seabed;
            return result;
        }
        result.current = sample(x_m, y_m, nominal_depth_m < allowed_m ? nominal_depth_m : allowed_m, t_utc_s);
        return result;
    }
    // An upper bound on the speed of every sample this field gives (m/s), as
    // its interpolation makes them (A*'s admissible bound); +infinity when
    // unknown, which makes A* search as Dijkstra does.
    virtual double speed_bound_m_s() const { return std::numeric_limits<double>::infinity(); }
    // An upper bound on e . c over every sample, for the unit vector
    // e = (ex, ey): the most the current can carry the glider along e. A
    // path reaching a point d metres further along e takes at least
    // d / (V + this), a tighter bound for A* than the speed bound where the
    // strong currents run across the way to the goal.
    virtual double directional_bound_m_s(double ex, double ey) const {
        (void)ex;
        (void)ey;
        return speed_bound_m_s();
    }
    // Bounds on every sample inside the box [x0, x1] x [y0, y1] (plane
    // metres). By default the field's bounds over all samples, which hold
    // anywhere; a field that knows its regions tightens them. (Inline: the
    // class keeps no key function, as the host links it with RTTI.)
    virtual CurrentBounds bounds_within(double x0_m, double y0_m, double x1_m, double y1_m) const {
        (void)x0_m;
        (void)y0_m;
        (void)x1_m;
        (void)y1_m;
        CurrentBounds bounds;
        for (int k = 0; k < kBoundDirections; ++k) {
            const double angle = 2.0 * kPi * k / kBoundDirections;
            bounds.along_m_s[k] = float_at_least(directional_bound_m_s(std::cos(angle), std::sin(angle)));
        }
        bounds.speed_m_s = float_at_least(speed_bound_m_s());
        return bounds;
    }
    // False when every sample is the same at all depths (one level): a leg's
    // cost is then the same for every dive profile, and is computed once.
    virtual bool varies_with_depth() const { return true; }
    // False when seabed_depth_m is +infinity wherever sample finds water and
    // negative elsewhere (one level: no seabed within the forecast's reach):
    // a sample's status then tells water from land without the seabed.
    virtual bool has_seabed_depths() const { return true; }
    // The forecast's time span (UTC seconds); a steady field spans all time.
    virtual double first_time_utc_s() const { return -std::numeric_limits<double>::infinity(); }
    virtual double last_time_utc_s() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace glidepath
