#include "search/held_track_bound.hpp"

#include <cmath>
#include <limits>
#include <utility>

#include "glidepath/units.hpp"

namespace glidepath {

double held_track_speed_bound(const CurrentBounds& bounds, const BoundDirection& d, double speed_m_s) {
    if (!bounds.water) return 0.0;
    // The cross-track direction is e rotated by a quarter turn: the same
    // weights over e_(k+4), e_(k+5); its least value is minus the most
    // along e rotated by three quarters.
    constexpr int kQuarter = kBoundDirections / 4;
    BoundDirection left = d, right = d;
    left.k = (d.k + kQuarter) % kBoundDirections;
    right.k = (d.k + 3 * kQuarter) % kBoundDirections;
    const double cross_most = along_bound_m_s(bounds, left), cross_least = -along_bound_m_s(bounds, right);
    const double least_cross = cross_least > 0.0 ? cross_least : cross_most < 0.0 ? -cross_most : 0.0;
    if (least_cross > speed_m_s) return 0.0;
    const double speed = std::sqrt(speed_m_s * speed_m_s - least_cross * least_cross) + along_bound_m_s(bounds, d);
    return speed > 0.0 ? speed : 0.0;
}

double fastest_held_track_speed_bound(const CurrentBounds& bounds, double speed_m_s) {
    if (!bounds.water) return 0.0;
    // (Plain comparisons: gcc 12's aarch64 vectoriser fails on an fmax
    // reduction of floats into a double here.)
    float most_along = 0.0f;
    for (const float along : bounds.along_m_s) {
        if (along > most_along) most_along = along;
    }
    // (With a margin for the rounding of the bounds it is compared with.)
    return (speed_m_s + most_along / std::cos(kPi / kBoundDirections)) * (1.0 + 1e-6);
}

double LatticeBoundGrid::edge_time_bound(double i0, double j0, double i1, double j1, const BoundDirection& d,
                                         double length_m) const {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const std::uint32_t bi = block_index(i0, nx), bj = block_index(j0, ny);
    if (bi == block_index(i1, nx) && bj == block_index(j1, ny)) {
        // Within one block (the common case): its speed bound alone.
        const double ground_m_s = speed_bound(blocks[bj * nx + bi], kAnyOffset, d);
        return ground_m_s > 0.0 ? length_m / ground_m_s : kInfinity;
    }
    // Where the edge crosses block boundaries, as fractions along it.
    double cuts[2 * (kMaxFanRadius + 3) + 2];
    std::size_t count = 0;
    cuts[count++] = 0.0;
    for (int axis = 0; axis < 2; ++axis) {
        const double from = axis == 0 ? i0 : j0, to = axis == 0 ? i1 : j1;
        const double lo = std::fmin(from, to), hi = std::fmax(from, to);
        for (long line = static_cast<long>(std::floor(lo / steps)) + 1; static_cast<double>(line) * steps < hi; ++line) {
            if (count + 1 == sizeof cuts / sizeof cuts[0]) return 0.0;  // (longer than promised: no bound)
            cuts[count++] = (static_cast<double>(line) * steps - from) / (to - from);
        }
    }
    cuts[count++] = 1.0;
    for (std::size_t k = 1; k < count; ++k) {  // a handful: insertion sort
        for (std::size_t m = k; m > 0 && cuts[m] < cuts[m - 1]; --m) std::swap(cuts[m], cuts[m - 1]);
    }
    double fastest_m_s = 0.0, sampled_s = 0.0;
    for (std::size_t k = 0; k + 1 < count; ++k) {
        const double piece_m = (cuts[k + 1] - cuts[k]) * length_m;
        if (piece_m <= 0.0) continue;
        const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
        const LatticeBoundBlock& block = blocks[block_index(j0 + mid * (j1 - j0), ny) * nx + block_index(i0 + mid * (i1 - i0), nx)];
        const double ground_m_s = speed_bound(block, kAnyOffset, d);
        fastest_m_s = std::fmax(fastest_m_s, ground_m_s);
        if (piece_m > step_limit_m) {
            if (ground_m_s <= 0.0) return kInfinity;  // a sample lies where no track is held
            sampled_s += (piece_m - step_limit_m) / ground_m_s;
        }
    }
    if (fastest_m_s <= 0.0) return kInfinity;
    return std::fmax(length_m / fastest_m_s, sampled_s);
}

double LatticeBoundGrid::lattice_edge_time_bound(std::uint32_t i0, std::uint32_t j0, int dx, int dy, const BoundDirection& d,
                                                 double length_m, std::size_t offset) const {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    // Per axis: the block the edge's first piece lies in (a start on a
    // block line, going down, lies in the block below it), and the next
    // block line it meets, as a lattice index and as a parameter 0..1
    // along the edge (infinity: none).
    struct Axis {
        std::uint32_t block = 0;
        long line = 0;
        double next = kInfinity;
    };
    const auto start_axis = [this](std::uint32_t i, int di) {
        Axis a;
        a.block = (i >> steps_shift) - (di < 0 && (i & (steps - 1)) == 0 ? 1 : 0);
        if (di > 0) a.line = (static_cast<long>(a.block) + 1) * static_cast<long>(steps);
        if (di < 0) a.line = static_cast<long>(a.block) * static_cast<long>(steps);
        if (di != 0) a.next = static_cast<double>(a.line - static_cast<long>(i)) / di;
        return a;
    };
    // Within one block (the common case): its speed bound alone. Along an
    // axis the edge stays in its first piece's block when the lattice steps
    // to the next block line, ahead of it, are at least its own.
    const std::uint32_t within_mask = steps - 1;
    const auto stays = [this, within_mask](std::uint32_t i, int di) {
        const std::uint32_t r = i & within_mask;
        if (di > 0) return static_cast<long>(steps - r) >= di;
        if (di < 0) return static_cast<long>(r == 0 ? steps : r) >= -static_cast<long>(di);
        return true;
    };
    if (stays(i0, dx) && stays(j0, dy)) {
        const std::uint32_t bx = (i0 >> steps_shift) - (dx < 0 && (i0 & within_mask) == 0 ? 1 : 0);
        const std::uint32_t by = (j0 >> steps_shift) - (dy < 0 && (j0 & within_mask) == 0 ? 1 : 0);
        const double ground_m_s = speed_bound(blocks[by * nx + bx], offset, d);
        return ground_m_s > 0.0 ? length_m / ground_m_s : kInfinity;
    }
    Axis x = start_axis(i0, dx), y = start_axis(j0, dy);
    const auto cross = [this](Axis& a, std::uint32_t i, int di) {
        a.block = static_cast<std::uint32_t>(static_cast<long>(a.block) + (di > 0 ? 1 : -1));
        a.line += di > 0 ? static_cast<long>(steps) : -static_cast<long>(steps);
        a.next = static_cast<double>(a.line - static_cast<long>(i)) / di;
    };
    double fastest_m_s = 0.0, sampled_s = 0.0, t = 0.0;
    while (true) {
        const double nearest_line = x.next < y.next ? x.next : y.next;
        const double t_next = nearest_line < 1.0 ? nearest_line : 1.0;
        const double piece_m = (t_next - t) * length_m;
        if (piece_m > 0.0) {
            const double ground_m_s = speed_bound(blocks[y.block * nx + x.block], offset, d);
            if (ground_m_s > fastest_m_s) fastest_m_s = ground_m_s;  // (not fmax: a call, and no NaN here)
            if (piece_m > step_limit_m) {
                if (ground_m_s <= 0.0) return kInfinity;  // a sample lies where no track is held
                sampled_s += (piece_m - step_limit_m) / ground_m_s;
            }
        }
        if (t_next >= 1.0) break;
        t = t_next;
        // Into the next block across every line met here (both at a corner).
        if (x.next <= t_next) cross(x, i0, dx);
        if (y.next <= t_next) cross(y, j0, dy);
    }
    if (fastest_m_s <= 0.0) return kInfinity;
    const double fastest_s = length_m / fastest_m_s;
    return fastest_s > sampled_s ? fastest_s : sampled_s;
}

}  // namespace glidepath
