// Upper bounds on the ground speed of a leg that holds its track, from
// bounds on the current where it runs (CurrentBounds), and the lattice's
// blocks of such bounds: what the planner's lower bound on the time to the
// goal (planner_goal_bound.cpp) costs each lattice edge with.
// No heap, no exceptions.
#pragma once

#include <cstddef>
#include <cstdint>

#include "base/current_field.hpp"
#include "search/lattice_stencil.hpp"

namespace glidepath {

// At least held_track_speed_bound along every direction where the current
// obeys `bounds`: V + most(e_k . c) / cos(pi / kBoundDirections) (a bound
// direction's weights a + b are at most the divisor's inverse).
double fastest_held_track_speed_bound(const CurrentBounds& bounds, double speed_m_s);

// The most ground speed a glider of through-water speed V makes holding a
// track along d where the current obeys `bounds`: sqrt(V^2 - m^2) + the most
// e . c, where m is the least cross-track current the bounds allow; 0 when
// no current they allow lets it hold the track (m > V, or no water).
double held_track_speed_bound(const CurrentBounds& bounds, const BoundDirection& d, double speed_m_s);

// The number of bits set in `word`, inline (__builtin_popcountll is a
// library call where the target has no popcount instruction).
inline std::size_t bits_set(std::uint64_t word) {
#if defined(__POPCNT__) || defined(__aarch64__)
    return static_cast<std::size_t>(__builtin_popcountll(word));
#else
    word -= (word >> 1) & 0x5555555555555555ULL;
    word = (word & 0x3333333333333333ULL) + ((word >> 2) & 0x3333333333333333ULL);
    word = (word + (word >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    return static_cast<std::size_t>((word * 0x0101010101010101ULL) >> 56);
#endif
}

// A block of lattice vertices, for the planner's bound on the time to the
// goal: the current's bounds over its area, and the fan offsets (bit k:
// fan(k)) a vertex there may use.
struct LatticeBoundBlock {
    static constexpr std::size_t kWords = (kMaxLatticeOffsets + 63) / 64;
    CurrentBounds bounds;
    std::uint64_t fan_offsets[kWords] = {};
    // The fan offsets of the blocks around, whose edges may end here.
    std::uint64_t incoming_fan_offsets[kWords] = {};
    // Every vertex of the block is used (PlanRequest::coarse_factor).
    bool refined = true;
    // At most the time per metre of any lattice edge from a vertex here:
    // the inverse of a bound on every held-track speed bound of the blocks
    // such an edge may cross (0: none known).
    float least_pace_s_per_m = 0.0f;
    // Where the grid's speed table holds this block's held-track speed
    // bounds: one per fixed offset, then one per incoming fan offset in bit
    // order (speed_rank: the incoming offsets in the words before);
    // kNoSpeeds: none, computed when asked.
    static constexpr std::uint32_t kNoSpeeds = 0xFFFFFFFFu;
    std::uint32_t speeds = kNoSpeeds;
    std::uint16_t speed_rank[kWords] = {};
    bool uses_fan(std::size_t k) const { return (fan_offsets[k / 64] >> (k % 64)) & 1u; }
};

// The lattice cut into blocks of steps x steps vertices, steps a power of
// two (nx x ny of them, row by row in `blocks`), for a glider of speed V
// whose leg costing samples the current at least every step_limit_m.
struct LatticeBoundGrid {
    const LatticeBoundBlock* blocks = nullptr;
    std::uint32_t steps = 1, nx = 0, ny = 0;
    std::uint32_t steps_shift = 0;  // steps = 2^steps_shift
    double speed_m_s = 0.0;
    double step_limit_m = 0.0;
    // The blocks' speed tables, and how the planner numbers its offsets:
    // fixed_count fixed, fan_count fan, then the coarse ones (the fixed
    // stencil scaled, in the same directions).
    // Entries are kUnfilled until first asked for (most never are).
    float* speeds = nullptr;
    static constexpr float kUnfilled = -1.0f;
    std::size_t fixed_count = 0, fan_count = 0;
    // An edge along no stencil offset (to the goal).
    static constexpr std::size_t kAnyOffset = ~std::size_t{0};

    // The held-track speed bound along offset `offset` (direction d) in
    // `block`: from its table where it has one (filling the entry when it is
    // first asked for), else computed.
    double speed_bound(const LatticeBoundBlock& block, std::size_t offset, const BoundDirection& d) const {
        if (speeds != nullptr && block.speeds != LatticeBoundBlock::kNoSpeeds && offset != kAnyOffset) {
            float* entry = nullptr;
            if (offset < fixed_count) {
                entry = speeds + block.speeds + offset;
            } else if (offset >= fixed_count + fan_count) {
                entry = speeds + block.speeds + (offset - fixed_count - fan_count);
            } else {
                const std::size_t k = offset - fixed_count, w = k / 64, bit = k % 64;
                const std::uint64_t word = block.incoming_fan_offsets[w];
                if ((word >> bit) & 1u) {
                    const std::uint64_t below = word & ((std::uint64_t{1} << bit) - 1);
                    entry = speeds + block.speeds + fixed_count + block.speed_rank[w] +
                            bits_set(below);
                }
            }
            if (entry != nullptr) {
                if (*entry == kUnfilled) *entry = float_at_least(held_track_speed_bound(block.bounds, d, speed_m_s));
                return *entry;
            }
        }
        return held_track_speed_bound(block.bounds, d, speed_m_s);
    }

    // The block holding fractional lattice index f along an axis of n blocks.
    std::uint32_t block_index(double f, std::uint32_t n) const {
        const double b = f / steps;
        return b < 1.0 ? 0u : b >= n - 1 ? n - 1 : static_cast<std::uint32_t>(b);
    }
    const LatticeBoundBlock& block_of_vertex(std::uint32_t i, std::uint32_t j) const {
        return blocks[(j >> steps_shift) * nx + (i >> steps_shift)];
    }
    // The least time of a held track along d over the straight edge from
    // lattice index (i0, j0) to (i1, j1), length_m long; +infinity if no
    // current the blocks it passes through allow lets it hold the track. A
    // block the edge crosses for more than step_limit_m holds a sample, for
    // all but step_limit_m of that length: the time is at least the sum of
    // those lengths over the blocks' speed bounds, and at least the length
    // over the fastest block's. Edges of up to kMaxFanRadius + 2 steps.
    double edge_time_bound(double i0, double j0, double i1, double j1, const BoundDirection& d, double length_m) const;
    // The same for the edge from lattice vertex (i0, j0) along offset
    // (dx, dy) to another lattice vertex, walking the blocks it crosses.
    double lattice_edge_time_bound(std::uint32_t i0, std::uint32_t j0, int dx, int dy, const BoundDirection& d,
                                   double length_m, std::size_t offset) const;
};

}  // namespace glidepath
