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

// One bound_times_to_goal() pass, in its steps: the per-offset arrays, the
// current blocks and what each allows, each vertex's state, then the
// backward Dijkstra from the goal.
struct Planner::GoalBoundPass {
    // A vertex the mask blocks, or the lattice leaves out, is marked
    // settled (bit 0): no edge leaves it. A used vertex outside refined
    // blocks is marked kCoarseOnly, so an edge's start is told without its
    // block.
    static constexpr std::uint8_t kSettled = 1, kCoarseOnly = 2;

    Planner& planner;
    const PlanningSpace& space;
    const PlanRequest& request;
    const CurrentField& field;
    LatticeBoundGrid& grid;
    const std::uint32_t nx, ny, lattice, goal;
    const double spacing, speed;
    const PlanePoint origin;
    const std::size_t fixed, fans;
    const std::uint32_t coarse;
    BoundDirection* const directions;  // fixed, then fan, then coarse
    double* const lengths_m;
    // Dial's bucket width and the longest edge time the buckets span
    // (mark_vertices).
    double width_s = 0.0, longest_s = 0.0;
    int reach = 1;  // the goal and start connect this many lattice steps around them

    GoalBoundPass(Planner& p, const PlanningSpace& s, bool fan, std::uint32_t coarse_factor)
        : planner(p),
          space(s),
          request(s.request()),
          field(s.field()),
          grid(p.bound_grid_),
          nx(s.lattice_nx()),
          ny(s.lattice_ny()),
          lattice(nx * ny),
          goal(lattice + 1),
          spacing(s.lattice_spacing_m()),
          speed(request.travel.speed_m_s),
          origin(s.lattice_point(0, 0)),
          fixed(p.stencil_.fixed_count()),
          fans(fan ? p.stencil_.fan_count() : 0),
          coarse(coarse_factor),
          directions(p.offset_directions_),
          lengths_m(p.offset_lengths_m_),
          reach(request.stencil_radius + 1) {}

    bool navigable(std::uint32_t i, std::uint32_t j) const {
        return space.block_at(space.lattice_point(i, j)) == NavigabilityBlock::none;
    }
    bool on_coarse_lattice(std::uint32_t i, std::uint32_t j) const { return i % coarse == 0 && j % coarse == 0; }
    bool used(std::uint32_t i, std::uint32_t j) const {
        return coarse <= 1 || on_coarse_lattice(i, j) || grid.block_of_vertex(i, j).refined;
    }

    // Each offset's direction and length: fixed, fan, then the coarse
    // lattice's (the fixed ones scaled by the coarse factor).
    void fill_offsets();
    // Cuts the lattice into blocks and fills each one's current bounds,
    // whether it is refined and the fan offsets it uses; sets the grid's shape.
    void cut_blocks();
    // Each block's least pace, over the blocks an edge from it may cross.
    void spread_least_paces();
    // Each block's incoming fan offsets: those some block around uses.
    void spread_incoming_fan_offsets();
    // Each block's table of held-track speed bounds, while there is room.
    void place_speed_tables();
    // Each vertex's state (settled_) and key (+infinity); the buckets'
    // width. False if the buckets cannot be set up.
    bool mark_vertices();
    // Queues the lattice vertices within reach of the goal at their
    // edge's bound. False if the queue failed.
    bool seed_goal_edges();
    // The backward Dijkstra; `settled` counts what it settles, `cap_s`
    // receives the bound of the vertices it leaves. False if the queue failed.
    bool settle_backward(std::uint64_t& settled, double& cap_s);
    // to_go_bound_s_ from the keys: settled vertices' own, the rest cap_s.
    void write_bounds(double cap_s) const;
};

void Planner::GoalBoundPass::fill_offsets() {
    const LatticeStencil& stencil = planner.stencil_;
    for (std::size_t k = 0; k < fixed + fans; ++k) {
        const LatticeOffset& o = stencil.offset(k);
        directions[k] = bound_direction(o.dx, o.dy);
        lengths_m[k] = spacing * std::hypot(o.dx, o.dy);
    }
    planner.coarse_count_ = coarse > 1 ? fixed : 0;
    for (std::size_t k = 0; k < planner.coarse_count_; ++k) {
        LatticeOffset o = stencil.fixed(k);
        o.dx = static_cast<std::int16_t>(o.dx * static_cast<int>(coarse));
        o.dy = static_cast<std::int16_t>(o.dy * static_cast<int>(coarse));
        planner.coarse_offsets_[k] = o;
        directions[fixed + fans + k] = directions[k];
        lengths_m[fixed + fans + k] = coarse * lengths_m[k];
    }
}

void Planner::GoalBoundPass::cut_blocks() {
    // Blocks are refined where the current may be faster than the glider:
    // there the tracks it can hold narrow, and short legs follow them.
    const double refine_above_m_s = speed;
    // Blocks of `steps` x `steps` vertices, as small as the capacity allows,
    // a power of two (the block of a vertex is then a shift away).
    const std::size_t max_blocks = planner.capacity_.max_bound_blocks;
    std::uint32_t steps_shift = 0;
    const double vertices_per_block = static_cast<double>(lattice) / max_blocks;
    while (steps_shift < 15 && std::ldexp(1.0, 2 * static_cast<int>(steps_shift)) < vertices_per_block) ++steps_shift;
    std::uint32_t steps = 1u << steps_shift, bnx = 0, bny = 0;
    for (;; steps = 1u << ++steps_shift) {
        bnx = (nx - 1) / steps + 1;
        bny = (ny - 1) / steps + 1;
        if (static_cast<std::uint64_t>(bnx) * bny <= max_blocks) break;
    }
    const double block_m = steps * spacing;
    // (Locals: the stores into the blocks cannot then alias them.)
    LatticeBoundBlock* const blocks = planner.bound_blocks_;
    const LatticeStencil& stencil = planner.stencil_;
    const BoundDirection* const fan_directions = directions + fixed;
    const std::size_t fan_count = fans;
    const std::uint32_t coarse_step = coarse;
    const double glider_m_s = speed, x_origin_m = origin.x_m, y_origin_m = origin.y_m;
    const double x_edge_m = request.region_max.x_m + spacing, y_edge_m = request.region_max.y_m + spacing;
    const int stencil_radius = request.stencil_radius;
    for (std::uint32_t bj = 0; bj < bny; ++bj) {
        for (std::uint32_t bi = 0; bi < bnx; ++bi) {
            // The block's area, up to the next block's first vertices; the
            // last of a row or column reaches the region's edge and beyond.
            const double x0 = x_origin_m + bi * block_m, y0 = y_origin_m + bj * block_m;
            const double x1 = bi + 1 == bnx ? x_edge_m : x0 + block_m;
            const double y1 = bj + 1 == bny ? y_edge_m : y0 + block_m;
            LatticeBoundBlock& block = blocks[bj * bnx + bi];
            block.bounds = field.bounds_within(x0, y0, x1, y1);
            block.refined = coarse_step <= 1 || (block.bounds.water && block.bounds.speed_m_s >= refine_above_m_s);
            for (std::uint64_t& word : block.fan_offsets) word = 0;
            // The fan's widest ring at a vertex here, as FanSelector picks it
            // from the currents there (which the block's bounds bound).
            const int rings = fan_count > 0 && block.bounds.water
                                  ? FanSelector::max_ring(block.bounds.speed_m_s, glider_m_s, stencil_radius)
                                  : 0;
            // FanSelector takes an offset that, for a current at the vertex,
            // points downstream with a cross-track current below V.
            for (std::size_t k = 0; k < fan_count && rings > 0; ++k) {
                const BoundDirection& d = fan_directions[k];
                if (stencil.fan(k).ring <= rings && along_bound_m_s(block.bounds, d) > 0.0 &&
                    held_track_speed_bound(block.bounds, d, glider_m_s) > 0.0) {
                    block.fan_offsets[k / 64] |= std::uint64_t{1} << (k % 64);
                }
            }
        }
    }
    grid.blocks = planner.bound_blocks_;
    grid.steps = steps;
    grid.steps_shift = steps_shift;
    grid.nx = bnx;
    grid.ny = bny;
    grid.speed_m_s = speed;
    // Steps are at most step_m, a last sliver folded into the one before.
    grid.step_limit_m = request.travel.step_m > 0.0 ? 1.5 * request.travel.step_m : kInfinity;
}

void Planner::GoalBoundPass::spread_least_paces() {
    // Each block's least pace: the inverse of its fastest held-track speed
    // bound, then the least over the blocks an edge from it may cross (all
    // within `pace_reach` blocks: no offset runs more than reach_steps along
    // an axis).
    const std::uint32_t bnx = grid.nx, bny = grid.ny, steps = grid.steps;
    int reach_steps = 0;
    for (std::size_t k = 0; k < fixed + fans + planner.coarse_count_; ++k) {
        const LatticeOffset& o = k < fixed + fans ? planner.stencil_.offset(k) : planner.coarse_offsets_[k - fixed - fans];
        reach_steps = std::max({reach_steps, std::abs(static_cast<int>(o.dx)), std::abs(static_cast<int>(o.dy))});
    }
    const long pace_reach = (reach_steps + static_cast<long>(steps) - 1) / static_cast<long>(steps);
    constexpr long kMaxPaceReach = 16;
    LatticeBoundBlock* const blocks = planner.bound_blocks_;
    for (std::uint32_t b = 0; b < bnx * bny; ++b) {
        LatticeBoundBlock& block = blocks[b];
        const double fastest_m_s = fastest_held_track_speed_bound(block.bounds, speed);
        float pace = fastest_m_s > 0.0 ? static_cast<float>(1.0 / fastest_m_s) : std::numeric_limits<float>::infinity();
        if (fastest_m_s > 0.0 && static_cast<double>(pace) * fastest_m_s > 1.0) pace = std::nextafter(pace, 0.0f);  // (rounded down)
        block.least_pace_s_per_m = pace_reach <= kMaxPaceReach ? pace : 0.0f;  // (farther: no pace is known)
    }
    if (pace_reach > kMaxPaceReach) return;
    float pace_ring[2 * kMaxPaceReach + 1];
    for (std::uint32_t bj = 0; bj < bny; ++bj) {
        const auto row_pace = [&](long bi) -> float& { return blocks[std::size_t{bj} * bnx + static_cast<std::size_t>(bi)].least_pace_s_per_m; };
        least_within(row_pace, bnx, pace_reach, pace_ring);
    }
    for (std::uint32_t bi = 0; bi < bnx; ++bi) {
        const auto column_pace = [&](long bj) -> float& { return blocks[static_cast<std::size_t>(bj) * bnx + bi].least_pace_s_per_m; };
        least_within(column_pace, bny, pace_reach, pace_ring);
    }
}

void Planner::GoalBoundPass::spread_incoming_fan_offsets() {
    // A fan edge ends at most fan_radius steps from its start, so within
    // `around` blocks of the start's block. (The union over the square of
    // blocks around, along rows, then along columns through a ring of the
    // row unions the column pass has overwritten or is about to.)
    const long bnx = grid.nx, bny = grid.ny;
    const long around = static_cast<long>((planner.stencil_.fan_radius() + grid.steps - 1) / grid.steps);
    constexpr std::size_t kWords = LatticeBoundBlock::kWords;
    LatticeBoundBlock* const blocks = planner.bound_blocks_;
    for (long bj = 0; bj < bny; ++bj) {
        for (long bi = 0; bi < bnx; ++bi) {
            std::uint64_t* row_union = blocks[bj * bnx + bi].incoming_fan_offsets;
            for (std::size_t w = 0; w < kWords; ++w) row_union[w] = 0;
            for (long ni = bi - around; ni <= bi + around; ++ni) {
                if (ni < 0 || ni >= bnx) continue;
                for (std::size_t w = 0; w < kWords; ++w) row_union[w] |= blocks[bj * bnx + ni].fan_offsets[w];
            }
        }
    }
    // (around <= fan_radius <= kMaxFanRadius: blocks are at least a step.)
    std::uint64_t ring[2 * kMaxFanRadius + 1][kWords];
    const long ring_size = 2 * around + 1;
    for (long bi = 0; bi < bnx; ++bi) {
        const auto row_union = [&](long bj) { return blocks[bj * bnx + bi].incoming_fan_offsets; };
        for (long nj = 0; nj < around && nj < bny; ++nj) {
            for (std::size_t w = 0; w < kWords; ++w) ring[nj % ring_size][w] = row_union(nj)[w];
        }
        for (long bj = 0; bj < bny; ++bj) {
            if (bj + around < bny) {
                for (std::size_t w = 0; w < kWords; ++w) ring[(bj + around) % ring_size][w] = row_union(bj + around)[w];
            }
            std::uint64_t* incoming = row_union(bj);
            for (std::size_t w = 0; w < kWords; ++w) incoming[w] = 0;
            for (long nj = bj - around; nj <= bj + around; ++nj) {
                if (nj < 0 || nj >= bny) continue;
                for (std::size_t w = 0; w < kWords; ++w) incoming[w] |= ring[nj % ring_size][w];
            }
        }
    }
}

void Planner::GoalBoundPass::place_speed_tables() {
    // Every edge crossing a block runs along a fixed (or coarse) offset or
    // along one of its incoming fan offsets. Each entry is computed the
    // first time a walk asks for it.
    grid.speeds = planner.bound_speeds_;
    grid.fixed_count = fixed;
    grid.fan_count = fans;
    std::size_t speeds_used = 0;
    for (std::uint32_t b = 0; b < grid.nx * grid.ny; ++b) {
        LatticeBoundBlock& block = planner.bound_blocks_[b];
        block.speeds = LatticeBoundBlock::kNoSpeeds;
        std::size_t incoming = 0;
        for (std::size_t w = 0; w < LatticeBoundBlock::kWords; ++w) {
            block.speed_rank[w] = static_cast<std::uint16_t>(incoming);
            incoming += bits_set(block.incoming_fan_offsets[w]);
        }
        if (planner.bound_speeds_ == nullptr || speeds_used + fixed + incoming > planner.capacity_.max_bound_speeds) continue;
        block.speeds = static_cast<std::uint32_t>(speeds_used);
        float* const table = planner.bound_speeds_ + speeds_used;
        for (std::size_t k = 0; k < fixed + incoming; ++k) table[k] = LatticeBoundGrid::kUnfilled;
        speeds_used += fixed + incoming;
    }
}

bool Planner::GoalBoundPass::mark_vertices() {
    // (Locals: the byte stores cannot then alias them.)
    double* const key = planner.key_;
    std::uint8_t* const state = planner.settled_;
    const std::uint32_t lattice_nx = nx, lattice_ny = ny, coarse_step = coarse;
    const LatticeBoundGrid& blocks = grid;
    for (std::uint32_t j = 0; j < lattice_ny; ++j) {
        for (std::uint32_t i = 0; i < lattice_nx; ++i) {
            key[j * lattice_nx + i] = kInfinity;
            const bool in_refined_block = coarse_step <= 1 || blocks.block_of_vertex(i, j).refined;
            const bool used_here = in_refined_block || (i % coarse_step == 0 && j % coarse_step == 0);  // (used(i, j))
            state[j * lattice_nx + i] = used_here && navigable(i, j) ? (in_refined_block ? 0 : kCoarseOnly) : kSettled;
        }
    }
    key[lattice] = key[goal] = kInfinity;
    state[lattice] = state[goal] = 0;
    // Dial's buckets, a fixed edge's least time wide: no edge is shorter
    // than a lattice step, and none is faster than V plus the field's bound
    // (the directional interpolation exceeds it by at most 2%).
    width_s = spacing / (1.1 * (speed + field.speed_bound_m_s()));
    // No edge costed above what the buckets span: a smaller bound is still one.
    longest_s = (static_cast<double>(planner.buckets_.bucket_count()) - 3.0) * width_s;
    return width_s > 0.0 && planner.buckets_.reset(key, lattice + 2, width_s);
}

bool Planner::GoalBoundPass::seed_goal_edges() {
    // The goal's edges: from every lattice vertex within `reach` steps.
    double* const key = planner.key_;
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
            key[uj * nx + ui] = std::fmin(bound_s, longest_s);
            if (!planner.buckets_.push_or_decrease(uj * nx + ui)) return false;
        }
    }
    key[goal] = 0.0;
    return true;
}

bool Planner::GoalBoundPass::settle_backward(std::uint64_t& settled, double& cap_s) {
    // Backward: vertex u reaches v = u + offset, so u's time to the goal is
    // at least the edge's bound plus v's.
    // The pass stops once it has settled one of the start's lattice
    // neighbours (and the rest of its key): a vertex it has not settled is
    // then at least as far from the goal as the next key, less a bucket's
    // width, and the bound capped there is still consistent (min(bound,
    // cap) is). The forward search rarely needs more: what lies farther from
    // the goal than the start is seldom on the way.
    // (Local copies: the loop's stores to the keys cannot then alias them.)
    double* const key = planner.key_;
    std::uint8_t* const vertex_state = planner.settled_;
    BucketQueue& buckets = planner.buckets_;
    const LatticeStencil& stencil = planner.stencil_;
    const LatticeOffset* const coarse_offsets = planner.coarse_offsets_;
    const std::size_t coarse_count = planner.coarse_count_;
    const std::uint32_t lattice_nx = nx, lattice_ny = ny, coarse_step = coarse;
    const std::size_t fixed_count = fixed, fan_count = fans;
    const double longest_edge_s = longest_s, bucket_width_s = width_s;
    const BoundDirection* const offset_directions = directions;
    const double* const offset_lengths_m = lengths_m;
    const LatticeBoundGrid& blocks = grid;
    const double si = (request.start.x_m - origin.x_m) / spacing, sj = (request.start.y_m - origin.y_m) / spacing;
    const auto near_start = [&](long i, long j) { return std::fabs(i - si) <= reach && std::fabs(j - sj) <= reach; };
    double stop_key_s = kInfinity;
    cap_s = kInfinity;
    while (!buckets.empty()) {
        const std::uint32_t v = buckets.pop();
        if (key[v] > stop_key_s) {
            cap_s = std::fmax(key[v] - bucket_width_s, 0.0);  // (the lowest bucket's keys lie within a width of each other)
            break;
        }
        vertex_state[v] = kSettled;
        ++settled;
        if (stop_key_s == kInfinity && near_start(static_cast<long>(v % lattice_nx), static_cast<long>(v / lattice_nx))) stop_key_s = key[v];
        const long vi = v % lattice_nx, vj = v / lattice_nx;
        // (A fine offset leaves only vertices of refined blocks; a coarse one
        // joins coarse lattice vertices, one of them outside refined blocks.)
        const bool v_refined = blocks.block_of_vertex(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj)).refined;
        // `offset`: o's index in the per-offset arrays.
        const auto relax = [&](const LatticeOffset& o, std::size_t offset, bool fine = true) {
            const long i = vi - o.dx, j = vj - o.dy;
            if (i < 0 || j < 0 || i >= static_cast<long>(lattice_nx) || j >= static_cast<long>(lattice_ny)) return true;
            const auto ui = static_cast<std::uint32_t>(i), uj = static_cast<std::uint32_t>(j);
            const std::uint32_t u = uj * lattice_nx + ui;
            const std::uint8_t state = vertex_state[u];
            if (state & kSettled) return true;
            if (coarse_step > 1) {
                const bool u_refined = (state & kCoarseOnly) == 0;
                if (fine ? !u_refined : u_refined && v_refined) return true;
            }
            // (No better through v even at the least pace: not costed.)
            const double least_s = offset_lengths_m[offset] * blocks.block_of_vertex(ui, uj).least_pace_s_per_m;
            if (!(key[v] + (least_s < longest_edge_s ? least_s : longest_edge_s) < key[u])) return true;
            const double time_s = blocks.lattice_edge_time_bound(ui, uj, o.dx, o.dy, offset_directions[offset], offset_lengths_m[offset], offset);
            if (time_s == kInfinity) return true;
            const double candidate = key[v] + (time_s < longest_edge_s ? time_s : longest_edge_s);
            if (!(candidate < key[u])) return true;
            key[u] = candidate;
            return buckets.push_or_decrease(u);
        };
        for (std::size_t k = 0; k < fixed_count; ++k) {
            if (!relax(stencil.fixed(k), k)) return false;
        }
        // Coarse edges join coarse lattice vertices.
        for (std::size_t k = 0; k < coarse_count && on_coarse_lattice(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj)); ++k) {
            if (!relax(coarse_offsets[k], fixed_count + fan_count + k, false)) return false;
        }
        // The fan edges that may end at v: the offsets some block around
        // uses, each kept where its start's block uses it.
        const LatticeBoundBlock& here = blocks.block_of_vertex(static_cast<std::uint32_t>(vi), static_cast<std::uint32_t>(vj));
        for (std::size_t w = 0; fan_count > 0 && w < LatticeBoundBlock::kWords; ++w) {
            for (std::uint64_t bits = here.incoming_fan_offsets[w]; bits != 0; bits &= bits - 1) {
                const std::size_t k = 64 * w + static_cast<std::size_t>(__builtin_ctzll(bits));
                const LatticeOffset& o = stencil.fan(k);
                const long i = vi - o.dx, j = vj - o.dy;
                if (i < 0 || j < 0 || i >= static_cast<long>(lattice_nx) || j >= static_cast<long>(lattice_ny)) continue;
                if (vertex_state[static_cast<std::size_t>(j) * lattice_nx + static_cast<std::size_t>(i)] & kSettled) continue;
                if (!blocks.block_of_vertex(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)).uses_fan(k)) continue;
                if (!relax(o, fixed_count + k)) return false;
            }
        }
    }
    return true;
}

void Planner::GoalBoundPass::write_bounds(double cap_s) const {
    for (std::uint32_t v = 0; v < lattice; ++v) {
        // Rounded down, so the float stays a bound.
        const double key = planner.key_[v];
        float bound = static_cast<float>((planner.settled_[v] & kSettled) ? key : cap_s);
        if (static_cast<double>(bound) > key) bound = std::nextafter(bound, 0.0f);
        planner.to_go_bound_s_[v] = bound;
    }
}

bool Planner::bound_times_to_goal(const PlanningSpace& space, bool fan, std::uint32_t coarse_factor, std::uint64_t& settled) {
    settled = 0;
    if (space.lattice_nx() == 0 || space.lattice_ny() == 0 || capacity_.max_bound_blocks == 0) return false;
    GoalBoundPass pass(*this, space, fan, coarse_factor);
    pass.fill_offsets();
    pass.cut_blocks();
    pass.spread_least_paces();
    pass.spread_incoming_fan_offsets();
    pass.place_speed_tables();
    if (!pass.mark_vertices() || !pass.seed_goal_edges()) return false;
    double cap_s = kInfinity;
    if (!pass.settle_backward(settled, cap_s)) return false;
    pass.write_bounds(cap_s);
    return true;
}

}  // namespace glidepath
