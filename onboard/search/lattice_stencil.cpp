#include "search/lattice_stencil.hpp"

#include <cmath>

namespace glidepath {

namespace {

int gcd(int a, int b) {
    while (b != 0) {
        const int t = a % b;
        a = b;
        b = t;
    }
    return a;
}

int clamp_int(int value, int lo, int hi) { return value < lo ? lo : value > hi ? hi : value; }

}  // namespace

void LatticeStencil::build(int radius, int fan_radius) {
    radius_ = clamp_int(radius, 1, 5);
    fan_radius_ = clamp_int(fan_radius, radius_, kMaxFanRadius);
    count_ = 0;
    // Ring by ring, so the fixed stencil comes first and the fan's rings
    // follow in order of length.
    for (int ring = 1; ring <= fan_radius_; ++ring) {
        if (ring == radius_ + 1) fixed_count_ = count_;
        for (int dy = -ring; dy <= ring; ++dy) {
            for (int dx = -ring; dx <= ring; ++dx) {
                const int ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
                if ((ax > ay ? ax : ay) != ring || gcd(ax, ay) != 1 || count_ == kMaxLatticeOffsets) continue;
                const double length = std::hypot(static_cast<double>(dx), static_cast<double>(dy));
                LatticeOffset& o = offsets_[count_++];
                o.dx = static_cast<std::int16_t>(dx);
                o.dy = static_cast<std::int16_t>(dy);
                o.ring = static_cast<std::uint8_t>(ring);
                o.ux = static_cast<float>(dx / length);
                o.uy = static_cast<float>(dy / length);
            }
        }
    }
    if (fan_radius_ == radius_) fixed_count_ = count_;
}

double FanSelector::threshold_m_s(double speed_m_s, int fixed_radius) {
    const double widest_gap = std::atan(1.0 / clamp_int(fixed_radius, 1, 5));
    return speed_m_s / std::sin(std::fmin(1.5 * widest_gap, 0.5 * 3.14159265358979323846));
}

FanSelector::FanSelector(double speed_m_s, const CurrentSample* samples, std::size_t sample_count, int fixed_radius)
    : speed_m_s_(speed_m_s) {
    double strongest = 0.0;
    for (std::size_t k = 0; k < sample_count && count_ < kMaxSamples; ++k) {
        if (!has_current(samples[k].status)) continue;
        u_[count_] = samples[k].u_m_s;
        v_[count_] = samples[k].v_m_s;
        const double speed = std::sqrt(u_[count_] * u_[count_] + v_[count_] * v_[count_]);
        if (speed > strongest) strongest = speed;
        ++count_;
    }
    max_ring_ = max_ring(strongest, speed_m_s, fixed_radius);
}

int FanSelector::max_ring(double strongest_m_s, double speed_m_s, int fixed_radius) {
    if (!(speed_m_s > 0.0) || strongest_m_s < threshold_m_s(speed_m_s, fixed_radius)) return 0;
    // The fastest track across a jet lies close to the cone's edge, where
    // the cross-stream progress falls steeply with the angle (10 degrees
    // instead of 14 loses a fifth at c = 4 V), so the fan needs directions
    // a degree or two apart there: rings up to 3 c / V, at most 12.
    return clamp_int(static_cast<int>(std::ceil(3.0 * strongest_m_s / speed_m_s)), 1, kMaxFanRadius);
}

bool FanSelector::uses(const LatticeOffset& offset) const {
    if (offset.ring > max_ring_) return false;
    for (std::size_t k = 0; k < count_; ++k) {
        const double along = u_[k] * offset.ux + v_[k] * offset.uy;
        const double cross = -u_[k] * offset.uy + v_[k] * offset.ux;
        if (along > 0.0 && std::fabs(cross) < speed_m_s_) return true;
    }
    return false;
}

}  // namespace glidepath
