// Benchmark of the onboard cost path alone (std only, cross-builds for ARM):
// current samples (bilinear x/y, linear depth and time, from a tile) and leg
// costs over ten dive profiles. Prints "bench onboard_cost key=value ...".
// Usage: onboard_cost_bench [TILE] [--samples N] [--legs N]
// With small N it is the workload for counting instructions under qemu
// (scripts/bench.sh); run with N = 0 for the set-up-only baseline.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "flight/dive_profiles.hpp"
#include "ocean/tile_current_model.hpp"
#include "tiles/tile_reader.hpp"
#include "tiles/tile_storage.hpp"
#include "flight/travel_time.hpp"

using namespace glidepath;

int main(int argc, char** argv) {
    std::string path = GLIDEPATH_FIXTURES_DIR "/tiles/tidal_jet_4km.tile";
    long samples = 2000000, legs = 20000;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::atol(argv[++i]);
        else if (!std::strcmp(argv[i], "--legs") && i + 1 < argc) legs = std::atol(argv[++i]);
        else path = argv[i];
    }
    std::ifstream stream(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    tile::TileHeader h;
    if (!tile::parse_tile_header(bytes.data(), bytes.size(), h).ok()) {
        std::fprintf(stderr, "%s: not a tile file\n", path.c_str());
        return 2;
    }
    // The tile's storage carved as the replanner carves it (its decoding
    // scratch included: without it the tile does not load).
    std::vector<std::uint8_t> block(tile_storage_bytes(h));
    std::uint8_t* cursor = block.data();
    tile::TileStorage storage;
    if (!carve_tile_storage(h, cursor, block.data() + block.size(), storage)) return 2;
    tile::Tile t;
    if (!tile::load_tile(bytes.data(), bytes.size(), storage, t).ok()) return 2;
    const TileCurrentModel model(t, InterpolationMethods{});

    // Random query points inside the tile, drawn before timing.
    std::mt19937 random(42);
    const double x0 = h.origin_x_m, y0 = h.origin_y_m, w = (h.nx - 1) * h.spacing_m, hgt = (h.ny - 1) * h.spacing_m;
    const double t0 = static_cast<double>(t.times_utc_s[0]), span = static_cast<double>(t.times_utc_s[t.header.nt - 1] - t.times_utc_s[0]);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t points = 4096;
    std::vector<double> px(points), py(points), pd(points), pt(points);
    for (std::size_t k = 0; k < points; ++k) {
        px[k] = x0 + w * unit(random);
        py[k] = y0 + hgt * unit(random);
        pd[k] = 200.0 * unit(random);
        pt[k] = t0 + span * unit(random);
    }
    const auto start = std::chrono::steady_clock::now();
    double checksum = 0.0;
    long with_current = 0;
    for (long k = 0; k < samples; ++k) {
        const std::size_t i = static_cast<std::size_t>(k) & (points - 1);
        const CurrentSample c = model.sample(px[i], py[i], pd[i], pt[i]);
        checksum += c.u_m_s;
        with_current += has_current(c.status);
    }
    const double sample_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    DiveProfileParameters parameters;
    parameters.climb_to_levels = 4;
    parameters.dive_to_levels = 4;
    parameters.max_climb_to_m = 150;
    DiveProfileSet profiles;
    if (profiles.build(parameters) != Status::ok) return 3;
    TravelSettings settings;
    const double leg_m = 2000.0;  // a lattice edge
    const auto leg_start = std::chrono::steady_clock::now();
    long passable = 0;
    for (long k = 0; k < legs; ++k) {
        const std::size_t i = static_cast<std::size_t>(k) & (points - 1);
        const double a = 6.283185307179586 * static_cast<double>(i) / points;
        const LegTime leg = leg_travel_time(model, PlanePoint{px[i], py[i]},
                                            PlanePoint{px[i] + leg_m * std::cos(a), py[i] + leg_m * std::sin(a)}, profiles,
                                            pt[i], settings);
        passable += leg.passable();
        checksum += leg.time_s;
    }
    const double leg_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - leg_start).count();
    std::printf("bench onboard_cost tile=%s samples=%ld ns_per_sample=%.1f with_current=%ld\n", path.c_str(), samples,
                samples ? 1e9 * sample_s / samples : 0.0, with_current);
    std::printf("bench onboard_cost legs=%ld profiles=%zu leg_m=%.0f us_per_leg=%.2f passable=%ld checksum=%.3f\n", legs,
                profiles.size(), leg_m, legs ? 1e6 * leg_s / legs : 0.0, passable, checksum);
    return 0;
}
