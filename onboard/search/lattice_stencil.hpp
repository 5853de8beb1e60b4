// The lattice's edge directions: the fixed stencil every vertex has, and the
// strong-current fan added where the current is so much faster than the
// glider that the fixed directions cannot cross it.
//
// The fixed stencil is every primitive offset (dx, dy) with max(|dx|, |dy|)
// <= radius (8, 16, 32, 48 or 80 directions). A leg holds its ground track,
// so where the current c is faster than the glider's speed V the only tracks
// it can make good lie within asin(V / c) of downstream; the fixed stencil's
// gaps (up to 18.4 degrees beside the axes at radius 3) then may hold no
// direction at all and the jet is a wall. The fan adds, at such a vertex,
// the longer primitive offsets (rings radius+1 .. kMaxFanRadius) whose
// direction the current there lets the glider hold, so the cone always has
// directions in it (ring k has one within atan(1/k) of any direction).
// No heap: the offsets live in the stencil object.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"

namespace glidepath {

struct LatticeOffset {
    std::int16_t dx = 0, dy = 0;
    std::uint8_t ring = 0;        // max(|dx|, |dy|)
    float ux = 0.0f, uy = 0.0f;   // unit direction
};

// Directions of the fixed stencil of `radius` (1..5): 8, 16, 32, 48, 80.
inline constexpr int fixed_stencil_directions(int radius) {
    return radius <= 1 ? 8 : radius == 2 ? 16 : radius == 3 ? 32 : radius == 4 ? 48 : 80;
}

// Rings up to this radius: directions within 4.8 degrees of any direction,
// so currents up to about 8 times the glider's speed can be crossed.
inline constexpr int kMaxFanRadius = 12;
// Primitive offsets with max(|dx|, |dy|) <= 12: 8 * (phi(1) + ... + phi(12)).
inline constexpr std::size_t kMaxLatticeOffsets = 368;
// The most offsets of a fixed stencil (radius 5).
inline constexpr std::size_t kMaxFixedOffsets = fixed_stencil_directions(5);

class LatticeStencil {
public:
    // The fixed stencil of `radius` (1..5) then the fan rings beyond it, up
    // to fan_radius (radius .. kMaxFanRadius; radius or less: no fan).
    void build(int radius, int fan_radius);

    std::size_t fixed_count() const { return fixed_count_; }
    const LatticeOffset& fixed(std::size_t k) const { return offsets_[k]; }
    std::size_t fan_count() const { return count_ - fixed_count_; }
    const LatticeOffset& fan(std::size_t k) const { return offsets_[fixed_count_ + k]; }
    // Every offset in one index: the fixed ones, then the fan's.
    const LatticeOffset& offset(std::size_t k) const { return offsets_[k]; }
    int radius() const { return radius_; }
    int fan_radius() const { return fan_radius_; }

private:
    LatticeOffset offsets_[kMaxLatticeOffsets];
    std::size_t count_ = 0, fixed_count_ = 0;
    int radius_ = 0, fan_radius_ = 0;
};

// What a vertex's fan may use: the currents sampled there (one per depth
// the glider's profiles span) and the glider's speed. The fan is active
// where the cone of holdable tracks, asin(V / c), is narrower than 1.5 times
// the fixed stencil's widest gap, atan(1 / radius) (c above 2.2 V at radius
// 3, 1.6 V at radius 2): wider cones hold fixed directions, and refinement
// straightens the path between them. A fan offset is used when, for one of
// the samples, it points downstream with a cross-track current below the
// glider's speed, and its ring is within the rings the strongest sample
// needs (3 c / V).
class FanSelector {
public:
    FanSelector(double speed_m_s, const CurrentSample* samples, std::size_t sample_count, int fixed_radius);
    // The current above which the fan is active, for a glider of speed V.
    static double threshold_m_s(double speed_m_s, int fixed_radius);
    // The widest ring the fan takes where the strongest current is
    // `strongest_m_s` (3 c / V, at most kMaxFanRadius); 0 below the threshold.
    static int max_ring(double strongest_m_s, double speed_m_s, int fixed_radius);
    bool active() const { return max_ring_ > 0; }
    bool uses(const LatticeOffset& offset) const;

private:
    double speed_m_s_ = 0.0;
    static constexpr std::size_t kMaxSamples = 4;
    double u_[kMaxSamples] = {}, v_[kMaxSamples] = {};
    std::size_t count_ = 0;
    int max_ring_ = 0;
};

}  // namespace glidepath
