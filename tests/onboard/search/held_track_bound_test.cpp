#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "base/bucket_queue.hpp"
#include "search/held_track_bound.hpp"
#include "base/indexed_heap.hpp"

using namespace glidepath;

namespace {

// Bounds over a set of currents, as a field reports them: the largest
// e_k . c and |c|.
CurrentBounds bounds_of(const std::vector<CurrentSample>& currents) {
    CurrentBounds b;
    for (int k = 0; k < kBoundDirections; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / kBoundDirections;
        double most = -1e300;
        for (const CurrentSample& c : currents) most = std::fmax(most, c.u_m_s * std::cos(a) + c.v_m_s * std::sin(a));
        b.along_m_s[k] = float_at_least(most + 1e-9);
    }
    double fastest = 0.0;
    for (const CurrentSample& c : currents) fastest = std::fmax(fastest, std::hypot(c.u_m_s, c.v_m_s));
    b.speed_m_s = float_at_least(fastest);
    return b;
}

// `count` currents of 0.8-1.2 times `strength`, their headings within
// `spread` radians of `heading`: a jet's block, or a gentle one.
std::vector<CurrentSample> currents_around(std::mt19937& random, double strength, double heading, double spread, int count) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<CurrentSample> currents;
    for (int k = 0; k < count; ++k) {
        const double s = strength * (0.8 + 0.4 * unit(random)), h = heading + spread * (unit(random) - 0.5);
        currents.push_back(CurrentSample{s * std::cos(h), s * std::sin(h), SampleStatus::ok});
    }
    return currents;
}

}  // namespace

TEST_CASE("bits_set counts the bits of a word as a bit-by-bit count does") {
    std::mt19937_64 random(3);
    std::vector<std::uint64_t> words = {0, 1, ~std::uint64_t{0}, std::uint64_t{1} << 63, 0x5555555555555555ULL};
    for (int k = 0; k < 200; ++k) words.push_back(random() & random());  // (sparser than one draw)
    for (const std::uint64_t word : words) {
        std::size_t count = 0;
        for (int bit = 0; bit < 64; ++bit) count += (word >> bit) & 1u;
        CHECK(bits_set(word) == count);
    }
}

TEST_CASE("a direction is split over the two bound directions beside it with non-negative weights") {
    std::mt19937 random(5);
    std::uniform_real_distribution<double> angle(-4.0, 4.0);
    for (int trial = 0; trial < 200; ++trial) {
        const double ex = std::cos(angle(random)), ey = std::sin(angle(random));
        const double n = std::hypot(ex, ey);
        const BoundDirection d = bound_direction(ex / n, ey / n);
        REQUIRE(d.k >= 0);
        REQUIRE(d.k < kBoundDirections);
        CHECK(d.a >= -1e-12);
        CHECK(d.b >= -1e-12);
        const double sector = 2.0 * 3.14159265358979323846 / kBoundDirections;
        CHECK(d.a * std::cos(d.k * sector) + d.b * std::cos((d.k + 1) * sector) == doctest::Approx(ex / n).epsilon(1e-12));
        CHECK(d.a * std::sin(d.k * sector) + d.b * std::sin((d.k + 1) * sector) == doctest::Approx(ey / n).epsilon(1e-12));
    }
}

TEST_CASE("the held-track speed bound is at least every ground speed the bounded currents give, and 0 only where none holds the track") {
    std::mt19937 random(17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double speed = 0.3;
    int impassable_bounds = 0, tight_cases = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const double strength = trial % 2 ? 1.5 * unit(random) : 0.2 * unit(random);
        const double heading = 6.283185307179586 * unit(random);
        const std::vector<CurrentSample> currents = currents_around(random, strength, heading, 0.3, 1 + trial % 5);
        const CurrentBounds bounds = bounds_of(currents);
        for (int direction = 0; direction < 16; ++direction) {
            const double a = 6.283185307179586 * unit(random), ex = std::cos(a), ey = std::sin(a);
            const double bound = held_track_speed_bound(bounds, bound_direction(ex, ey), speed);
            CHECK(bound >= 0.0);
            bool any_holds = false;
            for (const CurrentSample& c : currents) {
                const double along = c.u_m_s * ex + c.v_m_s * ey, cross = -c.u_m_s * ey + c.v_m_s * ex;
                if (std::fabs(cross) > speed) continue;
                const double ground = std::sqrt(speed * speed - cross * cross) + along;
                if (ground <= 0.0) continue;
                any_holds = true;
                CHECK(ground <= bound + 1e-9);
                if (currents.size() == 1 && bound < ground * 1.05) ++tight_cases;
            }
            if (bound == 0.0) {
                ++impassable_bounds;
                CHECK_FALSE(any_holds);
            }
        }
    }
    // It has teeth: many directions in the jets are ruled out, and with a
    // single current the bound is often within 5% of its ground speed.
    MESSAGE(impassable_bounds << " directions bounded impassable, " << tight_cases << " within 5%");
    CHECK(impassable_bounds > 300);
    CHECK(tight_cases > 300);
    // No water: nothing holds a track there.
    CurrentBounds dry;
    dry.water = false;
    CHECK(held_track_speed_bound(dry, bound_direction(1, 0), speed) == 0.0);
}

TEST_CASE("the fastest held-track speed bound is at least the bound along every direction, and within 2% of V plus the fastest current") {
    std::mt19937 random(29);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double speed = 0.3;
    for (int trial = 0; trial < 200; ++trial) {
        const double strength = trial % 2 ? 2.0 * unit(random) : 0.2 * unit(random);
        const double heading = 6.283185307179586 * unit(random);
        const std::vector<CurrentSample> currents = currents_around(random, strength, heading, 0.5, 1 + trial % 4);
        const CurrentBounds bounds = bounds_of(currents);
        const double fastest = fastest_held_track_speed_bound(bounds, speed);
        // Every direction, the sectors' middles among them (where a bound
        // direction's weights sum to the most).
        double most = 0.0;
        for (int direction = 0; direction < 64 * kBoundDirections; ++direction) {
            const double a = 6.283185307179586 * (direction + 0.5) / (64 * kBoundDirections);
            const double bound = held_track_speed_bound(bounds, bound_direction(std::cos(a), std::sin(a)), speed);
            CHECK(bound <= fastest);
            most = std::fmax(most, bound);
        }
        // And not far above V plus the fastest current.
        double fastest_current = 0.0;
        for (const CurrentSample& c : currents) fastest_current = std::fmax(fastest_current, std::hypot(c.u_m_s, c.v_m_s));
        CHECK(fastest <= 1.02 * (speed + fastest_current) + 1e-6);
        CHECK(fastest >= speed + fastest_current * std::cos(0.25));  // (the currents lie within 0.25 rad of their heading)
    }
    CurrentBounds dry;
    dry.water = false;
    CHECK(fastest_held_track_speed_bound(dry, speed) == 0.0);
}

TEST_CASE("Dial's buckets give the binary heap's Dijkstra distances on random graphs") {
    std::mt19937 random(23);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        const std::uint32_t n = 300 + 50 * trial;
        const double width = 10.0;
        // Random edges weighing at least `width`, some long enough to wrap
        // the buckets (64 of them here) many times over a path.
        struct Edge {
            std::uint32_t to;
            double weight;
        };
        std::vector<std::vector<Edge>> edges(n);
        for (std::uint32_t v = 0; v < n; ++v) {
            for (int k = 0; k < 5; ++k) {
                const double w = width * (1.0 + (k == 0 ? 50.0 : 5.0) * unit(random));
                edges[v].push_back(Edge{static_cast<std::uint32_t>(unit(random) * n) % n, w});
            }
        }
        const auto dijkstra = [&](auto& queue, std::vector<double>& key) {
            std::vector<bool> done(n, false);
            key.assign(n, INFINITY);
            key[0] = 0.0;
            REQUIRE(queue.push_or_decrease(0));
            while (!queue.empty()) {
                const std::uint32_t u = queue.pop();
                done[u] = true;
                for (const Edge& e : edges[u]) {
                    if (done[e.to] || !(key[u] + e.weight < key[e.to])) continue;
                    key[e.to] = key[u] + e.weight;
                    REQUIRE(queue.push_or_decrease(e.to));
                }
            }
        };
        std::vector<std::uint32_t> a(n), b(n), heads(64);
        std::vector<double> heap_key, bucket_key(n, INFINITY);
        IndexedHeap heap;
        heap.setup(a.data(), b.data(), n);
        heap_key.assign(n, INFINITY);
        REQUIRE(heap.reset(heap_key.data(), n));
        dijkstra(heap, heap_key);
        std::vector<std::uint32_t> next(n), prev(n);
        BucketQueue buckets;
        buckets.setup(next.data(), prev.data(), heads.data(), n, heads.size());
        REQUIRE(buckets.reset(bucket_key.data(), n, width));
        dijkstra(buckets, bucket_key);
        std::size_t reached = 0;
        for (std::uint32_t v = 0; v < n; ++v) {
            CAPTURE(v);
            if (std::isinf(heap_key[v])) {
                CHECK(std::isinf(bucket_key[v]));
                continue;
            }
            ++reached;
            CHECK(bucket_key[v] == doctest::Approx(heap_key[v]).epsilon(1e-12));
        }
        CHECK(reached > n / 2);
    }
}

TEST_CASE("walking a lattice edge's blocks bounds it as cutting it does, with and without the blocks' speed tables") {
    // A grid of 7 x 6 blocks of 4 x 4 steps, each with the bounds of a few
    // random currents (jets and gentle water, some dry), and the fan's
    // offsets of radius 2 to 12 all incoming everywhere.
    std::mt19937 random(41);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    LatticeStencil stencil;
    stencil.build(2, kMaxFanRadius);
    const std::size_t fixed = stencil.fixed_count(), fans = stencil.fan_count();
    std::vector<LatticeBoundBlock> blocks(7 * 6);
    for (LatticeBoundBlock& block : blocks) {
        const double strength = unit(random) < 0.5 ? 1.5 * unit(random) : 0.2 * unit(random);
        const double heading = 6.283185307179586 * unit(random);
        std::vector<CurrentSample> currents;
        for (int k = 0; k < 3; ++k) {
            const double s = strength * (0.8 + 0.4 * unit(random)), h = heading + 0.4 * (unit(random) - 0.5);
            currents.push_back(CurrentSample{s * std::cos(h), s * std::sin(h), SampleStatus::ok});
        }
        block.bounds = bounds_of(currents);
        block.bounds.water = unit(random) > 0.05;
        for (std::size_t k = 0; k < fans; ++k) block.incoming_fan_offsets[k / 64] |= std::uint64_t{1} << (k % 64);
    }
    LatticeBoundGrid grid;
    grid.blocks = blocks.data();
    grid.steps = 4;
    grid.steps_shift = 2;
    grid.nx = 7;
    grid.ny = 6;
    grid.speed_m_s = 0.3;
    grid.step_limit_m = 750.0;
    grid.fixed_count = fixed;
    grid.fan_count = fans;
    std::vector<BoundDirection> directions(fixed + fans);
    std::vector<double> lengths_m(fixed + fans);
    for (std::size_t k = 0; k < fixed + fans; ++k) {
        const LatticeOffset& o = stencil.offset(k);
        directions[k] = bound_direction(o.dx, o.dy);
        lengths_m[k] = 500.0 * std::hypot(o.dx, o.dy);
    }
    // The tables, as the planner fills them: fixed offsets, then incoming.
    std::vector<float> speeds;
    for (LatticeBoundBlock& block : blocks) {
        block.speeds = static_cast<std::uint32_t>(speeds.size());
        std::size_t incoming = 0;
        for (std::size_t w = 0; w < LatticeBoundBlock::kWords; ++w) {
            block.speed_rank[w] = static_cast<std::uint16_t>(incoming);
            incoming += static_cast<std::size_t>(__builtin_popcountll(block.incoming_fan_offsets[w]));
        }
        for (std::size_t k = 0; k < fixed + fans; ++k) {
            speeds.push_back(float_at_least(held_track_speed_bound(block.bounds, directions[k], grid.speed_m_s)));
        }
    }
    const std::uint32_t lattice_nx = 7 * 4 - 2, lattice_ny = 6 * 4 - 1;  // the last blocks part-filled
    int compared = 0, crossing = 0, impassable = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        const std::size_t k = static_cast<std::size_t>(unit(random) * (fixed + fans)) % (fixed + fans);
        const LatticeOffset& o = stencil.offset(k);
        const auto i0 = static_cast<std::uint32_t>(unit(random) * lattice_nx) % lattice_nx;
        const auto j0 = static_cast<std::uint32_t>(unit(random) * lattice_ny) % lattice_ny;
        const long i1 = static_cast<long>(i0) + o.dx, j1 = static_cast<long>(j0) + o.dy;
        if (i1 < 0 || j1 < 0 || i1 >= static_cast<long>(lattice_nx) || j1 >= static_cast<long>(lattice_ny)) continue;
        CAPTURE(i0);
        CAPTURE(j0);
        CAPTURE(o.dx);
        CAPTURE(o.dy);
        grid.speeds = nullptr;
        const double cut = grid.edge_time_bound(i0, j0, static_cast<double>(i1), static_cast<double>(j1), directions[k], lengths_m[k]);
        const double walked = grid.lattice_edge_time_bound(i0, j0, o.dx, o.dy, directions[k], lengths_m[k], k);
        grid.speeds = speeds.data();
        const double tabled = grid.lattice_edge_time_bound(i0, j0, o.dx, o.dy, directions[k], lengths_m[k], k);
        ++compared;
        if (i0 / 4 != static_cast<std::uint32_t>(i1) / 4 || j0 / 4 != static_cast<std::uint32_t>(j1) / 4) ++crossing;
        if (std::isinf(cut)) {
            ++impassable;
            CHECK(std::isinf(walked));
            CHECK(std::isinf(tabled));
            continue;
        }
        CHECK(walked == doctest::Approx(cut).epsilon(1e-12));
        // Speeds rounded up to floats: never a larger time, and barely less.
        CHECK(tabled <= walked);
        CHECK(tabled == doctest::Approx(walked).epsilon(1e-6));
    }
    MESSAGE(compared << " edges, " << crossing << " crossing blocks, " << impassable << " bounded impassable");
    CHECK(crossing > 2000);
    CHECK(impassable > 200);
    CHECK(compared - impassable > 2000);
}
