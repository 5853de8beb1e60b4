// Table II path smoothing and the waypoint-count reduction of Planner
// (planner.hpp), over the same planning space as the search.
#include <cmath>
#include <limits>

#include "search/planner.hpp"

namespace glidepath {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

std::size_t Planner::smooth(const PlanningSpace& space, PlanWaypoint* wp, std::size_t n) {
    if (n <= 2 || n > capacity_.max_waypoints) return n;
    // Table II, with 0-based indices. TT: arrival times of wp; the smoothed
    // list is built in scratch_ / tt_smooth and copied back each pass.
    double* tt = scratch_times_;
    double* tt_smooth = scratch_times_ + capacity_.max_waypoints;
    const auto travel = [&](std::size_t a, std::size_t b, double t) {
        const LegTime step = space.leg(wp[a].position, wp[b].position, t);
        return step.passable() ? step.time_s : kInfinity;
    };
    tt[0] = wp[0].arrival_utc_s;
    for (std::size_t i = 1; i < n; ++i) tt[i] = tt[i - 1] + travel(i - 1, i, tt[i - 1]);
    std::size_t smooth_count = 0;
    while (n != smooth_count && n > 2) {  // I
        std::size_t i_start = 0, u = 0;
        tt_smooth[u] = tt[0];
        scratch_[u++] = wp[0];
        double t1 = tt[1] - tt[0];
        bool merge = true;
        for (std::size_t i_path = 2; i_path < n; ++i_path) {  // II
            merge = true;
            const double t2 = travel(i_path - 1, i_path, tt[i_path - 1]);
            const double t_sum = travel(i_start, i_path, tt[i_start]);  // III
            if (t_sum == kInfinity || t1 + t2 < t_sum) {  // impassable, or IV: slower merged
                merge = false;
            } else {
                // V: the rest of the path from the merged arrival must not
                // reach the goal later than it does now.
                double t_end = tt[i_start] + t_sum;
                for (std::size_t i_end = i_path + 1; i_end < n && t_end < kInfinity; ++i_end) {
                    t_end += travel(i_end - 1, i_end, t_end);
                }
                if (t_end > tt[n - 1]) {
                    merge = false;
                } else {
                    tt[n - 1] = t_end;
                }
            }
            if (merge) {
                t1 = t_sum;
                tt[i_path] = tt[i_start] + t_sum;
            } else {
                tt[i_path - 1] = tt[i_start] + t1;
                tt[i_path] = tt[i_start] + t1 + t2;
                i_start = i_path - 1;
                t1 = t2;
                tt_smooth[u] = tt[i_start];  // VI
                scratch_[u++] = wp[i_start];
            }
        }
        if (!merge) tt[n - 1] = tt[n - 2] + travel(n - 2, n - 1, tt[n - 2]);
        tt_smooth[u] = tt[n - 1];
        scratch_[u++] = wp[n - 1];
        smooth_count = n;
        n = u;
        for (std::size_t k = 0; k < n; ++k) {
            wp[k] = scratch_[k];
            tt[k] = tt_smooth[k];
        }
    }
    // The merged legs were each costed; flying the result rewrites the
    // times and profiles (it cannot fail: every kept leg was passable).
    (void)space.simulate(wp, n);
    return n;
}

void Planner::refine(const PlanningSpace& space, PlanWaypoint* wp, std::size_t n) {
    if (n < 3 || n > capacity_.max_waypoints) return;
    const double before_s = wp[n - 1].arrival_utc_s;
    for (std::size_t k = 0; k < n; ++k) scratch_[k] = wp[k];
    // The arrivals at waypoint k moved to p and at waypoint k + 1 after it
    // (infinity where a leg is impassable); wp[k - 1]'s arrival is current.
    struct Via {
        double at_k = kInfinity, at_next = kInfinity;
    };
    const auto arrival_via = [&](std::size_t k, PlanePoint p) {
        Via via;
        const double t0 = wp[k - 1].arrival_utc_s;
        const LegTime in = space.leg(wp[k - 1].position, p, t0);
        if (!in.passable()) return via;
        via.at_k = t0 + in.time_s;
        const LegTime out = space.leg(p, wp[k + 1].position, via.at_k);
        if (out.passable()) via.at_next = via.at_k + out.time_s;
        return via;
    };
    constexpr double kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1},
                                          {0.7071067811865476, 0.7071067811865476}, {-0.7071067811865476, 0.7071067811865476},
                                          {0.7071067811865476, -0.7071067811865476}, {-0.7071067811865476, -0.7071067811865476}};
    for (int halving = 1; halving <= 5; ++halving) {  // steps of 1/2 down to 1/32 of the lattice spacing
        const double step_m = space.lattice_spacing_m() / static_cast<double>(1 << halving);
        for (int pass = 0; pass < 8; ++pass) {
            bool improved = false;
            for (std::size_t k = 1; k + 1 < n; ++k) {
                Via best = arrival_via(k, wp[k].position);
                PlanePoint best_position = wp[k].position;
                for (const auto& d : kDirections) {
                    const PlanePoint p{wp[k].position.x_m + step_m * d[0], wp[k].position.y_m + step_m * d[1]};
                    if (!space.inside_region(p)) continue;
                    const Via via = arrival_via(k, p);
                    if (via.at_next < best.at_next - 1e-6) {
                        best = via;
                        best_position = p;
                    }
                }
                if (best_position.x_m != wp[k].position.x_m || best_position.y_m != wp[k].position.y_m) {
                    wp[k].position = best_position;
                    improved = true;
                }
                // Waypoint k's arrival as it now is, for the next one.
                wp[k].arrival_utc_s = best.at_k;
            }
            if (!space.simulate(wp, n) || !improved) break;
        }
    }
    // Earlier at each next waypoint is earlier at the goal only where leg
    // times are first-in first-out; where that failed, keep the path as it was.
    if (!space.simulate(wp, n) || !(wp[n - 1].arrival_utc_s <= before_s)) {
        for (std::size_t k = 0; k < n; ++k) wp[k] = scratch_[k];
    }
}

std::size_t Planner::reduce(const PlanningSpace& space, PlanWaypoint* wp, std::size_t n, std::size_t max_waypoints,
                            double extra_time_s) {
    if (n > capacity_.max_waypoints || n < 3) return n;
    const double original_arrival = wp[n - 1].arrival_utc_s;
    // first_at[k]: trial k's arrival at wp[k + 1], by its first leg
    // (infinity once tried, or where that leg is impassable); at_least_s[j]:
    // no flight from wp[j] through the rest takes less (each leg at the
    // glider's speed plus the field's largest current, a hair under).
    double* at_least_s = scratch_times_;
    double* first_at = scratch_times_ + capacity_.max_waypoints;
    const double fastest_m_s = (space.request().travel.speed_m_s + space.field().speed_bound_m_s()) * (1.0 + 1e-9);
    while (n > max_waypoints && n > 2) {
        // Remove the interior waypoint whose removal costs least (the lowest
        // k among equals), as trying each k in turn would choose: each trial
        // keeps the arrivals before k and flies on from k - 1. Trials go in
        // the order of their first leg's delay at k + 1, the likely best
        // first, and each stops once it cannot win: once its arrival
        // somewhere, plus the least the rest can take, is at or after the
        // best arrival so far. (No first-in first-out shortcut: in tidal
        // currents a later start can arrive earlier.)
        at_least_s[n - 1] = 0.0;
        for (std::size_t j = n - 1; j-- > 0;) at_least_s[j] = at_least_s[j + 1] + distance(wp[j].position, wp[j + 1].position) / fastest_m_s;
        for (std::size_t k = 1; k + 1 < n; ++k) {
            const LegTime first = space.leg(wp[k - 1].position, wp[k + 1].position, wp[k - 1].arrival_utc_s);
            first_at[k] = first.passable() ? wp[k - 1].arrival_utc_s + first.time_s : kInfinity;
        }
        double best_arrival = kInfinity;
        std::size_t best = 0;
        for (;;) {
            std::size_t k = 0;
            double least_delay_s = kInfinity;
            for (std::size_t c = 1; c + 1 < n; ++c) {
                const double delay_s = first_at[c] - wp[c + 1].arrival_utc_s;
                if (first_at[c] < kInfinity && (k == 0 || delay_s < least_delay_s)) {
                    k = c;
                    least_delay_s = delay_s;
                }
            }
            if (k == 0) break;
            // Beaten by an equal arrival only from a lower k.
            const double cut_off = best == 0 || k < best ? std::nextafter(best_arrival, kInfinity) : best_arrival;
            // scratch_[i] is wp[i + 1] from i = k on. (Its profiles are not
            // kept: the chosen removal is flown again below.)
            const auto beaten_at = [&](std::size_t i) { return !(scratch_[i].arrival_utc_s + at_least_s[i + 1] < cut_off); };
            std::size_t m = 0;
            for (std::size_t i = 0; i < n; ++i) {
                if (i != k) scratch_[m++] = wp[i];
            }
            scratch_[k].arrival_utc_s = first_at[k];
            first_at[k] = kInfinity;
            bool beaten = beaten_at(k);
            for (std::size_t i = k + 1; i < m && !beaten; ++i) {
                beaten = !space.simulate_from(scratch_, i + 1, i, cut_off) || beaten_at(i);
            }
            if (beaten) continue;
            best_arrival = scratch_[m - 1].arrival_utc_s;
            best = k;
        }
        if (best == 0 || best_arrival - original_arrival > extra_time_s) break;
        for (std::size_t i = best; i + 1 < n; ++i) wp[i] = wp[i + 1];
        --n;
        (void)space.simulate_from(wp, n, best, kInfinity);  // the removal was flown above: passable
    }
    return n;
}

}  // namespace glidepath
