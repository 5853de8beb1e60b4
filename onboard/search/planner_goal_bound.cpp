// Planner::bound_times_to_goal: A*'s lower bound on the time to the goal in
// strong currents, computed over the search's own lattice (planner.hpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "search/held_track_bound.hpp"
#include "search/planner.hpp"

namespace glidepath {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Replaces each of at(0) .. at(n - 1) by the least of the values within
// `radius` places of it (ring: room for 2 radius + 1 values).
template <typename At>
void least_within(At at, long n, long radius, float* ring) {
    const long size = 2 * radius + 1;
    for (long k = 0; k < radius && k < n; ++k) ring[k % size] = at(k);
    for (long k = 0; k < n; ++k) {
        if (k + radius < n) ring[(k + radius) % size] = at(k + radius);  // (the ring holds the originals from k - radius)
        float least = std::numeric_limits<float>::infinity();
        for (long m = k > radius ? k - radius : 0; m <= k + radius && m < n; ++m) least = std::fmin(least, ring[m % size]);
        at(k) = least;
    }
}

}  // namespace

bool Planner::bound_times_to_goal(const PlanningSpace& space, bool fan, std::uint32_t coarse_factor, std::uint64_t& settled) {
    settled = 0;
    const PlanRequest& request = space.request();
    const CurrentField& field = space.field();
    const std::uint32_t nx = space.lattice_nx(), ny = space.lattice_ny();
    if (nx == 0 || ny == 0 || capacity_.max_bound_blocks == 0) return false;
    const std::uint32_t lattice = nx * ny, goal = lattice + 1;
    const double spacing = space.lattice_spacing_m(), speed = request.travel.speed_m_s;
    const PlanePoint origin = space.lattice_point(0, 0);
    const std::size_t fixed = stencil_.fixed_count(), fans = fan ? stencil_.fan_count() : 0;
    BoundDirection* const directions = offset_directions_;  // fixed, then fan
    double* const lengths_m = offset_lengths_m_;
    for (std::size_t k = 0; k < fixed + fans; ++k) {
        const LatticeOffset& o = stencil_.offset(k);
        directions[k] = bound_direction(o.dx, o.dy);
        lengths_m[k] = spacing * std::hypot(o.dx, o.dy);
    }
    // The coarse lattice's offsets, after them.
    const std::uint32_t coarse = coarse_factor;
    coarse_count_ = coarse > 1 ? fixed : 0;
    for (std::size_t k = 0; k < coarse_count_; ++k) {
        LatticeOffset o = stencil_.fixed(k);
        o.dx = static_cast<std::int16_t>(o.dx * static_cast<int>(coarse));
        o.dy = static_cast<std::int16_t>(o.dy * static_cast<int>(coarse));
        coarse_offsets_[k] = o;
        directions[fixed + fans + k] = directions[k];
        lengths_m[fixed + fans + k] = coarse * lengths_m[k];
    }
    // Blocks are refined where the current may be faster than the glider:
    // there the tracks it can hold narrow, and short legs follow them.
    const double refine_above_m_s = speed;

    // Blocks of `steps` x `steps` vertices, as small as the capacity allows,
    // a power of two (the block of a vertex is then a shift away).
    std::uint32_t steps_shift = 0;
    const double vertices_per_block = static_cast<double>(lattice) / capacity_.max_bound_blocks;
    while (steps_shift < 15 && std::ldexp(1.0, 2 * static_cast<int>(steps_shift)) < vertices_per_block) ++steps_shift;
    std::uint32_t steps = 1u << steps_shift, bnx = 0, bny = 0;
    for (;; steps = 1u << ++steps_shift) {
        bnx = (nx - 1) / steps + 1;
        bny = (ny - 1) / steps + 1;
        if (static_cast<std::uint64_t>(bnx) * bny <= capacity_.max_bound_blocks) break;
    }
    const double block_m = steps * spacing;
    for (std::uint32_t bj = 0; bj < bny; ++bj) {
        for (std::uint32_t bi = 0; bi < bnx; ++bi) {
            // The block's area, up to the next block's first vertices; the
            // last of a row or column reaches the region's edge and beyond.
            const double x0 = origin.x_m + bi * block_m, y0 = origin.y_m + bj * block_m;
            const double x1 = bi + 1 == bnx ? request.region_max.x_m + spacing : x0 + block_m;
            const double y1 = bj + 1 == bny ? request.region_max.y_m + spacing : y0 + block_m;
            LatticeBoundBlock& block = bound_blocks_[bj * bnx + bi];
            block.bounds = field.bounds_within(x0, y0, x1, y1);
            block.refined = coarse <= 1 || (block.bounds.water && block.bounds.speed_m_s >= refine_above_m_s);
            for (std::uint64_t& word : block.fan_offsets) word = 0;
            // The fan's widest ring at a vertex here, as FanSelector picks it
            // from the currents there (which the block's bounds bound).
            const int rings = fans > 0 && block.bounds.water
                                  ? FanSelector::max_ring(block.bounds.speed_m_s, speed, request.stencil_radius)
                                  : 0;
            // FanSelector takes an offset that, for a current at the vertex,
            // points downstream with a cross-track current below V.
            for (std::size_t k = 0; k < fans && rings > 0; ++k) {
                const BoundDirection& d = directions[fixed + k];
                if (stencil_.fan(k).ring <= rings && along_bound_m_s(block.bounds, d) > 0.0 &&
                    held_track_speed_bound(block.bounds, d, speed) > 0.0) {
                    block.fan_offsets[k / 64] |= std::uint64_t{1} << (k % 64);
                }
            }
        }
    }
    // Each block's least pace: the inverse of its fastest held-track speed
    // bound, then the least over the blocks an edge from it may cross (all
    // within `pace_reach` blocks: no offset runs more than reach_steps along
    // an axis).
    int reach_steps = 0;
    for (std::size_t k = 0; k < fixed + fans + coarse_count_; ++k) {
        const LatticeOffset& o = k < fixed + fans ? stencil_.offset(k) : coarse_offsets_[k - fixed - fans];
        reach_steps = std::max({reach_steps, std::abs(static_cast<int>(o.dx)), std::abs(static_cast<int>(o.dy))});
    }
    const long pace_reach = (reach_steps + static_cast<long>(steps) - 1) / static_cast<long>(steps);
    constexpr long kMaxPaceReach = 16;
    for (std::uint32_t b = 0; b < bnx * bny; ++b) {
        LatticeBoundBlock& block = bound_blocks_[b];
        const double fastest_m_s = fastest_held_track_speed_bound(block.bounds, speed);
        float pace = fastest_m_s > 0.0 ? static_cast<float>(1.0 / fastest_m_s) : std::numeric_limits<float>::infinity();
        if (fastest_m_s > 0.0 && static_cast<double>(pace) * fastest_m_s > 1.0) pace = std::nextafter(pace, 0.0f);  // (rounded down)
        block.least_pace_s_per_m = pace_reach <= kMaxPaceReach ? pace : 0.0f;  // (farther: no pace is known)
    }
    float pace_ring[2 * kMaxPaceReach + 1];
    for (std::uint32_t bj = 0; bj < bny && pace_reach <= kMaxPaceReach; ++bj) {
        const auto row_pace = [&](long bi) -> float& { return bound_blocks_[std::size_t{bj} * bnx + static_cast<std::size_t>(bi)].least_pace_s_per_m; };
        least_within(row_pace, bnx, pace_reach, pace_ring);
    }
    for (std::uint32_t bi = 0; bi < bnx && pace_reach <= kMaxPaceReach; ++bi) {
        const auto column_pace = [&](long bj) -> float& { return bound_blocks_[static_cast<std::size_t>(bj) * bnx + bi].least_pace_s_per_m; };
        least_within(column_pace, bny, pace_reach, pace_ring);
    }
    LatticeBoundGrid& grid = bound_grid_;
    grid.blocks = bound_blocks_;
    grid.steps = steps;
    grid.steps_shift = steps_shift;
    grid.nx = bnx;
    grid.ny = bny;
    grid.speed_m_s = speed;
    // Steps are at most step_m, a last sliver folded into the one before.
    grid.step_limit_m = request.travel.step_m > 0.0 ? 1.5 * request.travel.step_m : kInfinity;
    // Incoming fan offsets: a fan edge ends at most fan_radius steps from
    // its start, so within `around` blocks of the start's block.
    // (The union over the square of blocks around, along rows, then along
    // columns through a ring of the row unions the column pass has
    // overwritten or is about to.)
    const long around = static_cast<long>((stencil_.fan_radius() + steps - 1) / steps);
    constexpr std::size_t kWords = LatticeBoundBlock::kWords;
    for (long bj = 0; bj < static_cast<long>(bny); ++bj) {
        for (long bi = 0; bi < static_cast<long>(bnx); ++bi) {
            std::uint64_t* row_union = bound_blocks_[bj * bnx + bi].incoming_fan_offsets;
            for (std::size_t w = 0; w < kWords; ++w) row_union[w] = 0;
            for (long ni = bi - around; ni <= bi + around; ++ni) {
                if (ni < 0 || ni >= static_cast<long>(bnx)) continue;
                for (std::size_t w = 0; w < kWords; ++w) row_union[w] |= bound_blocks_[bj * bnx + ni].fan_offsets[w];
            }
        }
    }
    // (around <= fan_radius <= kMaxFanRadius: blocks are at least a step.)
    std::uint64_t ring[2 * kMaxFanRadius + 1][kWords];
    const long ring_size = 2 * around + 1;
    for (long bi = 0; bi < static_cast<long>(bnx); ++bi) {
        const auto row_union = [&](long bj) { return bound_blocks_[bj * bnx + bi].incoming_fan_offsets; };
        for (long nj = 0; nj < around && nj < static_cast<long>(bny); ++nj) {
            for (std::size_t w = 0; w < kWords; ++w) ring[nj % ring_size][w] = row_union(nj)[w];
        }
        for (long bj = 0; bj < static_cast<long>(bny); ++bj) {
            if (bj + around < static_cast<long>(bny)) {
                for (std::size_t w = 0; w < kWords; ++w) ring[(bj + around) % ring_size][w] = row_union(bj + around)[w];
            }
            std::uint64_t* incoming = row_union(bj);
            for (std::size_t w = 0; w < kWords; ++w) incoming[w] = 0;
            for (long nj = bj - around; nj <= bj + around; ++nj) {
                if (nj < 0 || nj >= static_cast<long>(bny)) continue;
                for (std::size_t w = 0; w < kWords; ++w) incoming[w] |= ring[nj % ring_size][w];
            }
        }
    }
    // Each block's table of held-track speed bounds, while there is room:
    // every edge crossing the block runs along a fixed (or coarse) offset
    // or along one of its incoming fan offsets. Each entry is computed the
    // first time a walk asks for it.
    grid.speeds = bound_speeds_;
    grid.fixed_count = fixed;
    grid.fan_count = fans;
    std::size_t speeds_used = 0;
    for (std::uint32_t b = 0; b < bnx * bny; ++b) {
        LatticeBoundBlock& block = bound_blocks_[b];
        block.speeds = LatticeBoundBlock::kNoSpeeds;
        std::size_t incoming = 0;
        for (std::size_t w = 0; w < LatticeBoundBlock::kWords; ++w) {
            block.speed_rank[w] = static_cast<std::uint16_t>(incoming);
            incoming += bits_set(block.incoming_fan_offsets[w]);
        }
        if (bound_speeds_ == nullptr || speeds_used + fixed + incoming > capacity_.max_bound_speeds) continue;
        block.speeds = static_cast<std::uint32_t>(speeds_used);
        float* const table = bound_speeds_ + speeds_used;
        for (std::size_t k = 0; k < fixed + incoming; ++k) table[k] = LatticeBoundGrid::kUnfilled;
        speeds_used += fixed + incoming;
    }
    const auto navigable = [&](std::uint32_t i, std::uint32_t j) {
        return space.block_at(space.lattice_point(i, j)) == NavigabilityBlock::none;
    };
    const auto on_coarse_lattice = [coarse](std::uint32_t i, std::uint32_t j) { return i % coarse == 0 && j % coarse == 0; };
    const auto used = [&](std::uint32_t i, std::uint32_t j) {
        return coarse <= 1 || on_coarse_lattice(i, j) || grid.block_of_vertex(i, j).refined;
    };

    // A vertex the mask blocks, or the lattice leaves out, is marked
    // settled (bit 0): no edge leaves it. A used vertex outside refined
    // blocks is marked kCoarseOnly, so an edge's start is told without its
    // block.
    constexpr std::uint8_t kSettled = 1, kCoarseOnly = 2;
    for (std::uint32_t j = 0; j < ny; ++j) {
        for (std::uint32_t i = 0; i < nx; ++i) {
            key_[j * nx + i] = kInfinity;
            const bool in_refined_block = coarse <= 1 || grid.block_of_vertex(i, j).refined;
            const bool used_here = in_refined_block || on_coarse_lattice(i, j);  // (used(i, j))
            settled_[j * nx + i] = used_here && navigable(i, j) ? (in_refined_block ? 0 : kCoarseOnly) : kSettled;
        }
    }
    key_[lattice] = key_[goal] = kInfinity;
    settled_[lattice] = settled_[goal] = 0;
    // Dial's buckets, a fixed edge's least time wide: no edge is shorter
    // than a lattice step, and none is faster than V plus the field's bound
    // (the directional interpolation exceeds it by at most 2%).
    const double width_s = spacing / (1.1 * (speed + field.speed_bound_m_s()));
    // No edge costed above what the buckets span: a smaller bound is still one.
    const double longest_s = (static_cast<double>(buckets_.bucket_count()) - 3.0) * width_s;
    if (!(width_s > 0.0) || !buckets_.reset(key_, lattice + 2, width_s)) return false;
    // The goal's edges: from every lattice vertex within `reach` steps.
    const int reach = request.stencil_radius + 1;
    const double gi = (request.goal.x_m - origin.x_m) / spacing, gj = (request.goal.y_m - origin.y_m) / spacing;
    for (long j = static_cast<long>(std::ceil(gj - reach)); j <= static_cast<long>(std::floor(gj + reach)); ++j) {
        for (long i = static_cast<long>(std::ceil(gi - reach)); i <= static_cast<long>(std::floor(gi + reach)); ++i) {
            if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
            const auto ui = static_cast<std::uint32_t>(i), uj = static_cast<std::uint32_t>(j);
            if (!navigable(ui, uj) || !used(ui, uj)) continue;
            const PlanePoint u = space.lattice_point(ui, uj);
            const double length_m = distance(u, request.goal);
            double bound_s = 0.0;
            if (length_m > 0.0) {
                const BoundDirection d = bound_direction(request.goal.x_m - u.x_m, request.goal.y_m - u.y_m);
                bound_s = grid.edge_time_bound(ui, uj, gi, gj, d, length_m);
                if (bound_s == kInfinity) continue;
            }
            key_[uj * nx + ui] = std::fmin(bound_s, longest_s);
            if (!buckets_.push_or_decrease(uj * nx + ui)) return false;
        }
    }
    key_[goal] = 0.0;

    // Backward: vertex u reaches v = u + offset, so u's time to the goal is
    // at least the edge's bound plus v's.
    // The pass stops once it has settled one of the start's lattice
    // neighbours (and the rest of its key): a vertex it has not settled is
    // then at least as far from the goal as the next key, less a bucket's
    // width, and the bound capped there is still consistent (min(bound,
    // cap) is). The forward search rarely needs more: what lies farther from
    // the goal than the start is seldom on the way.
    const double si = (request.start.x_m - origin.x_m) / spacing, sj = (request.start.y_m - origin.y_m) / spacing;
    const auto near_start = [&](long i, long j) { return std::fabs(i - si) <= reach && std::fabs(j - sj) <= reach; };
    double stop_key_s = kInfinity, cap_s = kInfinity;
    while (!buckets_.empty()) {
        const std::uint32_t v = buckets_.pop();
        if (key_[v] > stop_key_s) {
            cap_s = std::fmax(key_[v] - width_s, 0.0);  // (the lowest bucket's keys lie within a width of each other)
            break;
        }
        settled_[v] = kSettled;
        ++settled;
        if (stop_key_s == kInfinity && near_start(static_cast<long>(v % nx), static_cast<long>(v / nx))) stop_key_s = key_[v];
        const long vi = v % nx, vj = v / nx;
        // (A fine offset leaves only vertices of refined blocks; a coarse one
        // joins coarse lattice vertices, one of them outside refined blocks.)
        const bool v_refined = grid.block_of_vertex(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj)).refined;
        // `offset`: o's index in the per-offset arrays.
        const auto relax = [&](const LatticeOffset& o, std::size_t offset, bool fine = true) {
            const long i = vi - o.dx, j = vj - o.dy;
            if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) return true;
            const auto ui = static_cast<std::uint32_t>(i), uj = static_cast<std::uint32_t>(j);
            const std::uint32_t u = uj * nx + ui;
            const std::uint8_t state = settled_[u];
            if (state & kSettled) return true;
            if (coarse > 1) {
                const bool u_refined = (state & kCoarseOnly) == 0;
                if (fine ? !u_refined : u_refined && v_refined) return true;
            }
            // (No better through v even at the least pace: not costed.)
            const double least_s = lengths_m[offset] * grid.block_of_vertex(ui, uj).least_pace_s_per_m;
            if (!(key_[v] + (least_s < longest_s ? least_s : longest_s) < key_[u])) return true;
            const double time_s = grid.lattice_edge_time_bound(ui, uj, o.dx, o.dy, directions[offset], lengths_m[offset], offset);
            if (time_s == kInfinity) return true;
            const double candidate = key_[v] + (time_s < longest_s ? time_s : longest_s);
            if (!(candidate < key_[u])) return true;
            key_[u] = candidate;
            return buckets_.push_or_decrease(u);
        };
        for (std::size_t k = 0; k < fixed; ++k) {
            if (!relax(stencil_.fixed(k), k)) return false;
        }
        // Coarse edges join coarse lattice vertices.
        for (std::size_t k = 0; k < coarse_count_ && on_coarse_lattice(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj)); ++k) {
            if (!relax(coarse_offsets_[k], fixed + fans + k, false)) return false;
        }
        // The fan edges that may end at v: the offsets some block around
        // uses, each kept where its start's block uses it.
        const LatticeBoundBlock& here = grid.block_of_vertex(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj));
        for (std::size_t w = 0; fans > 0 && w < LatticeBoundBlock::kWords; ++w) {
            for (std::uint64_t bits = here.incoming_fan_offsets[w]; bits != 0; bits &= bits - 1) {
                const std::size_t k = 64 * w + static_cast<std::size_t>(__builtin_ctzll(bits));
                const LatticeOffset& o = stencil_.fan(k);
                const long i = vi - o.dx, j = vj - o.dy;
                if (i < 0 || j < 0 || i >= static_cast<long>(nx) || j >= static_cast<long>(ny)) continue;
                if (settled_[static_cast<std::size_t>(j) * nx + static_cast<std::size_t>(i)] & kSettled) continue;
                if (!grid.block_of_vertex(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)).uses_fan(k)) continue;
                if (!relax(o, fixed + k)) return false;
            }
        }
    }
    for (std::uint32_t v = 0; v < lattice; ++v) {
        // Rounded down, so the float stays a bound.
        float bound = static_cast<float>((settled_[v] & kSettled) ? key_[v] : cap_s);
        if (static_cast<double>(bound) > key_[v]) bound = std::nextafter(bound, 0.0f);
        to_go_bound_s_[v] = bound;
    }
    return true;
}

}  // namespace glidepath
