// The budgeted (version-2) tile: its encoder and the onboard decoder against
// an analytic field in double precision, windows against the whole decode,
// and the budget search against a representation picked by hand.
#include <doctest/doctest.h>

#include <cmath>

#include "common/input_error.hpp"
#include "glidepath/tile_format.hpp"
#include "glidepath/units.hpp"
#include "ingest/budgeted_tile_encoder.hpp"
#include "ingest/tile_budget.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"
#include "ingest/tile_fidelity.hpp"
#include "ingest/tile_update_encoder.hpp"
#include "onboard/tile_test_support.hpp"
#include "ocean/tile_current_model.hpp"
#include "tiles/tile_storage.hpp"
#include "tiles/tile_update.hpp"

using namespace glidepath;

namespace {

constexpr std::uint32_t kNx = 18, kNy = 15;
constexpr double kSpacingM = 3000.0;
const float kDepths[] = {0.0f, 20.0f, 50.0f, 100.0f, 200.0f};
constexpr std::int64_t kStartUtcS = 1704067200;  // 2024-01-01T00:00:00Z
constexpr std::size_t kSteps = 37;               // hourly, a day and a half

// A semidiurnal tide whose amplitude and phase vary across the box, the same
// at every depth, over a mean flow sheared in depth: two depth modes, and
// constant coefficients on the tidal basis, so the representation can be exact.
void analytic(double x_m, double y_m, double depth_m, double t_utc_s, double& u, double& v) {
    const double amplitude = 0.25 + 0.1 * x_m / 36000.0;
    const double phase = 0.5 * y_m / 30000.0;
    const double tide = amplitude * std::cos(kSemidiurnalRadPerS * t_utc_s + phase);
    const double shear = 1.0 - depth_m / 200.0;
    u = tide + 0.12 * shear;
    v = 0.4 * tide - 0.05 * shear * (1.0 + y_m / 60000.0);
}

// The field on the grid, with land in one corner and a shallow patch.
TileContent analytic_content() {
    TileContent c;
    c.nx = kNx;
    c.ny = kNy;
    c.spacing_m = kSpacingM;
    c.origin_x_m = -0.5 * kSpacingM * (kNx - 1);
    c.origin_y_m = -0.5 * kSpacingM * (kNy - 1);
    c.projection_lat0_deg = 48.0;
    c.projection_lon0_deg = -51.0;
    c.source_label = "analytic";
    c.depths_m.assign(std::begin(kDepths), std::end(kDepths));
    for (std::size_t t = 0; t < kSteps; ++t) c.times_utc_s.push_back(kStartUtcS + static_cast<std::int64_t>(3600 * t));
    c.valid_levels.assign(kNx * kNy, 5);
    for (std::size_t y = 0; y < kNy; ++y) {
        for (std::size_t x = 0; x < kNx; ++x) {
            if (x < 4 && y < 3) c.valid_levels[y * kNx + x] = 0;                         // land
            if (x >= 12 && x < 16 && y >= 10 && y < 14) c.valid_levels[y * kNx + x] = 3;  // a bank
        }
    }
    c.samples.assign(static_cast<std::size_t>(kNx) * kNy * c.nz() * kSteps * 2, tile::kNoDataSample);
    for (std::size_t t = 0; t < kSteps; ++t) {
        for (std::size_t z = 0; z < c.nz(); ++z) {
            for (std::size_t y = 0; y < kNy; ++y) {
                for (std::size_t x = 0; x < kNx; ++x) {
                    if (c.valid_levels[y * kNx + x] <= z) continue;
                    double u = 0.0, v = 0.0;
                    analytic(c.origin_x_m + x * kSpacingM, c.origin_y_m + y * kSpacingM, kDepths[z],
                             static_cast<double>(c.times_utc_s[t]), u, v);
                    c.samples[tile::sample_index(t, z, y, x, 0, kNx, kNy, c.nz())] = static_cast<std::int16_t>(std::lround(u * 512.0));
                    c.samples[tile::sample_index(t, z, y, x, 1, kNx, kNy, c.nz())] = static_cast<std::int16_t>(std::lround(v * 512.0));
                }
            }
        }
    }
    return c;
}

BudgetedRepresentation tidal_two_modes(double step_m_s) {
    BudgetedRepresentation r;
    r.spatial_factor = 1;
    r.mode_count = 2;
    r.knot_spacing_s = 86400;
    r.harmonics = 2;
    r.coefficient_step_m_s = step_m_s;
    r.block_cells = 16;
    return r;
}

}  // namespace

TEST_CASE("a budgeted tile decodes to the analytic field within its quantisation bound") {
    const TileContent content = analytic_content();
    const double step_m_s = 0.002;
    const BudgetedFit fit = fit_budgeted(content, tidal_two_modes(step_m_s));
    CHECK(fit.representation.mode_count == 2);
    CHECK(fit.knots_utc_s.front() <= content.times_utc_s.front());
    CHECK(fit.knots_utc_s.back() >= content.times_utc_s.back());
    const LoadedTile decoded = load_tile_bytes(encode_budgeted(fit, step_m_s), "budgeted");
    const tile::TileHeader& h = decoded.tile.header;
    CHECK(h.format_version == tile::kBudgetedFormatVersion);
    CHECK(h.frequency_count == 2);
    CHECK(h.knot_count == fit.knots_utc_s.size());
    // Each decoded value is sum_m Z * sum_i h_i * sum_k g_k a with |Z| <= 1,
    // sum h_i = 1 and |g_0| + |g_1| + ... <= 1 + 2 sqrt(2): coefficient
    // rounding adds at most step/2 times that per mode; then the source's
    // and the decoder's own rounding to 1/512 m/s.
    const double bound_m_s = 2 * 0.5 * step_m_s * (1.0 + 2.0 * std::sqrt(2.0)) + 2 * 0.5 / 512.0;
    double worst_m_s = 0.0;
    std::size_t compared = 0;
    for (std::size_t t = 0; t < h.nt; ++t) {
        for (std::size_t z = 0; z < h.nz; ++z) {
            for (std::size_t y = 0; y < h.ny; ++y) {
                for (std::size_t x = 0; x < h.nx; ++x) {
                    const std::size_t levels = decoded.tile.valid_levels[y * h.nx + x];
                    CHECK(levels == content.valid_levels[y * h.nx + x]);
                    const std::int16_t su = decoded.tile.samples[tile::sample_index(t, z, y, x, 0, h.nx, h.ny, h.nz)];
                    if (z >= levels) {
                        CHECK(su == tile::kNoDataSample);
                        continue;
                    }
                    double u = 0.0, v = 0.0;
                    analytic(h.origin_x_m + x * h.spacing_m, h.origin_y_m + y * h.spacing_m, decoded.tile.depths_m[z],
                             static_cast<double>(decoded.tile.times_utc_s[t]), u, v);
                    const std::int16_t sv = decoded.tile.samples[tile::sample_index(t, z, y, x, 1, h.nx, h.ny, h.nz)];
                    worst_m_s = std::fmax(worst_m_s, std::hypot(su / 512.0 - u, sv / 512.0 - v));
                    ++compared;
                }
            }
        }
    }
    CHECK(compared > 10000);
    MESSAGE("worst decoded error " << worst_m_s << " m/s, bound " << bound_m_s);
    CHECK(worst_m_s <= bound_m_s);
}

TEST_CASE("a budgeted tile's window holds exactly the whole decode's samples") {
    const TileContent content = analytic_content();
    const std::vector<std::uint8_t> bytes = encode_budgeted(fit_budgeted(content, tidal_two_modes(0.003)), 0.003);
    const LoadedTile whole = load_tile_bytes(bytes, "budgeted");
    const tile::TileHeader& h = whole.tile.header;
    const tile::TileWindow w{9, 3, 8, 10, 24, 12};  // across blocks, a later knot interval
    std::vector<std::uint8_t> memory(window_storage_bytes(h, w));
    std::uint8_t* cursor = memory.data();
    tile::TileStorage storage;
    REQUIRE(carve_window_storage(h, w, cursor, memory.data() + memory.size(), storage));
    tile::Tile part;
    REQUIRE(tile::load_tile_window(bytes.data(), bytes.size(), w, storage, part).ok());
    CHECK(test::window_mismatches(part, w, whole.tile) == 0);
    CHECK(tile::verify_tile(bytes.data(), bytes.size(), storage).ok());
}

TEST_CASE("cell averaging keeps land land") {
    const TileContent content = analytic_content();
    BudgetedRepresentation r = tidal_two_modes(0.003);
    r.spatial_factor = 3;
    const LoadedTile decoded = load_tile_bytes(encode_budgeted(fit_budgeted(content, r), 0.003), "budgeted");
    CHECK(decoded.tile.header.nx == 6);
    CHECK(decoded.tile.header.spacing_m == doctest::Approx(3 * kSpacingM));
    const TileCurrentModel model(decoded.tile, InterpolationMethods{});
    for (std::size_t y = 0; y < kNy; ++y) {
        for (std::size_t x = 0; x < kNx; ++x) {
            if (content.valid_levels[y * kNx + x] != 0) continue;
            const CurrentSample s = model.sample(content.origin_x_m + x * kSpacingM, content.origin_y_m + y * kSpacingM, 0.0,
                                                 static_cast<double>(kStartUtcS));
            CHECK(s.status != SampleStatus::ok);
        }
    }
}

TEST_CASE("the budget search fits the budget and is at least as faithful as a hand-picked representation") {
    const TileContent content = analytic_content();
    const std::size_t budget = 3000;
    const BudgetedTile chosen = make_budgeted_tile(content, budget);
    CHECK(chosen.bytes.size() <= budget);
    const LoadedTile decoded = load_tile_bytes(chosen.bytes, "chosen");
    // The header records the measured error.
    CHECK(decoded.tile.header.max_quantisation_error_m_s == doctest::Approx(chosen.fidelity.max_error_m_s));
    CHECK(decoded.tile.header.rms_quantisation_error_m_s == doctest::Approx(chosen.fidelity.rms_error_m_s));
    const TileFidelity again = measure_fidelity(content, decoded.tile);
    CHECK(again.rms_error_m_s == doctest::Approx(chosen.fidelity.rms_error_m_s));
    // Three-hourly hats (linear interpolation in time) on one depth mode, the
    // finest step that fits the same budget.
    BudgetedRepresentation hand;
    hand.mode_count = 1;
    hand.knot_spacing_s = 3 * 3600;
    hand.block_cells = 18;
    const BudgetedFit fit = fit_budgeted(content, hand);
    double step = 0.001;
    std::vector<std::uint8_t> bytes = encode_budgeted(fit, step);
    while (bytes.size() > budget && step < 0.5) bytes = encode_budgeted(fit, step *= 1.25);
    REQUIRE(bytes.size() <= budget);
    const TileFidelity hand_fidelity = measure_fidelity(content, load_tile_bytes(bytes, "hand").tile);
    MESSAGE("chosen " << chosen.representation.describe() << ": rms " << chosen.fidelity.rms_error_m_s << " m/s; hand-picked rms "
                      << hand_fidelity.rms_error_m_s);
    CHECK(chosen.fidelity.rms_error_m_s <= hand_fidelity.rms_error_m_s);
    CHECK(chosen.fidelity.rms_error_m_s < 0.01);
}

TEST_CASE("a coast where no averaged cell is wholly water still gets a budgeted tile, at full resolution") {
    // Water only in channels one cell wide (fjords): any averaging of cells
    // leaves no coarse cell wholly water, so those candidates are skipped.
    TileContent content = analytic_content();
    for (std::size_t y = 0; y < kNy; ++y) {
        for (std::size_t x = 0; x < kNx; ++x) {
            if (x % 2 == 1 || y % 2 == 1) continue;
            content.valid_levels[y * kNx + x] = 0;
            for (std::size_t t = 0; t < kSteps; ++t) {
                for (std::size_t z = 0; z < content.nz(); ++z) {
                    for (std::size_t c = 0; c < 2; ++c) {
                        content.samples[tile::sample_index(t, z, y, x, c, kNx, kNy, content.nz())] = tile::kNoDataSample;
                    }
                }
            }
        }
    }
    const BudgetedTile chosen = make_budgeted_tile(content, 3000);
    CHECK(chosen.bytes.size() <= 3000);
    CHECK(chosen.representation.spatial_factor == 1);
    CHECK(chosen.fidelity.covered_fraction() == doctest::Approx(1.0));
}

TEST_CASE("a budget nothing fits is refused by name") {
    const TileContent content = analytic_content();
    CHECK_THROWS_WITH_AS(make_budgeted_tile(content, 300), doctest::Contains("--max-bytes 300"), InputError);
}

namespace {

// The analytic content as a later forecast run: the tide later by
// `shift_h` hours and stronger by `scale`.
TileContent later_run(double shift_h, double scale) {
    TileContent c = analytic_content();
    for (std::size_t t = 0; t < c.nt(); ++t) {
        for (std::size_t z = 0; z < c.nz(); ++z) {
            for (std::size_t y = 0; y < kNy; ++y) {
                for (std::size_t x = 0; x < kNx; ++x) {
                    if (c.valid_levels[y * kNx + x] <= z) continue;
                    double u = 0.0, v = 0.0;
                    analytic(c.origin_x_m + x * kSpacingM, c.origin_y_m + y * kSpacingM, kDepths[z],
                             static_cast<double>(c.times_utc_s[t]) + 3600.0 * shift_h, u, v);
                    c.samples[tile::sample_index(t, z, y, x, 0, kNx, kNy, c.nz())] = static_cast<std::int16_t>(std::lround(scale * u * 512.0));
                    c.samples[tile::sample_index(t, z, y, x, 1, kNx, kNy, c.nz())] = static_cast<std::int16_t>(std::lround(scale * v * 512.0));
                }
            }
        }
    }
    return c;
}

}  // namespace

TEST_CASE("an update built on the host and applied on board gives the tile the host built, verified") {
    const std::vector<std::uint8_t> base = encode_budgeted(fit_budgeted(analytic_content(), tidal_two_modes(0.002)), 0.002);
    const TileContent newer = later_run(0.7, 1.1);
    const TileUpdate update = make_tile_update(base, newer, 64 * 1024);
    CHECK(update.chunks_sent > 0);
    CHECK(update.bytes.size() < update.result.size() + 600);
    CHECK(update.result_fidelity.rms_error_m_s < 0.5 * update.stale_fidelity.rms_error_m_s);
    tile::TileHeader result_header;
    std::size_t result_size = 0;
    REQUIRE(update_result_header(update.bytes.data(), update.bytes.size(), result_size, result_header));
    CHECK(result_size == update.result.size());
    std::vector<std::int64_t> scratch((tile::tile_scratch_bytes(result_header) + 7) / 8);
    tile::TileStorage verify;
    verify.scratch = reinterpret_cast<std::uint8_t*>(scratch.data());
    verify.scratch_capacity = scratch.size() * 8;
    std::vector<std::uint8_t> result(result_size);
    const UpdateOutcome applied =
        apply_tile_update(base.data(), base.size(), update.bytes.data(), update.bytes.size(), result.data(), result.size(), verify);
    CHECK(applied.ok());
    CHECK(result == update.result);

    SUBCASE("made for another tile") {
        std::vector<std::uint8_t> other = base;
        other[other.size() - 1] ^= 1u;
        CHECK(apply_tile_update(other.data(), other.size(), update.bytes.data(), update.bytes.size(), result.data(), result.size(), verify)
                  .status == UpdateStatus::wrong_base);
    }
    SUBCASE("damaged or cut short") {
        std::vector<std::uint8_t> damaged = update.bytes;
        damaged[damaged.size() / 2] ^= 0x10u;
        CHECK(apply_tile_update(base.data(), base.size(), damaged.data(), damaged.size(), result.data(), result.size(), verify).status ==
              UpdateStatus::bad_update);
        CHECK(apply_tile_update(base.data(), base.size(), update.bytes.data(), update.bytes.size() - 9, result.data(), result.size(),
                                verify)
                  .status == UpdateStatus::bad_update);
    }
    SUBCASE("a small budget sends the chunks at a coarser step, nearer the newer forecast than the base") {
        const TileUpdate small = make_tile_update(base, newer, update.bytes.size() / 2);
        CHECK(small.bytes.size() <= update.bytes.size() / 2);
        CHECK(small.step_shift > update.step_shift);
        CHECK(small.result_fidelity.rms_error_m_s > update.result_fidelity.rms_error_m_s);
        CHECK(small.result_fidelity.rms_error_m_s < 0.5 * small.stale_fidelity.rms_error_m_s);
        MESSAGE("update of " << small.bytes.size() << " bytes at step x" << (1 << small.step_shift) << ": rms "
                             << small.result_fidelity.rms_error_m_s << " m/s (base alone " << small.stale_fidelity.rms_error_m_s << ")");
    }
    SUBCASE("a budget below the header and directory is refused by name") {
        CHECK_THROWS_WITH_AS(make_tile_update(base, newer, 200), doctest::Contains("--max-bytes 200"), InputError);
    }
    SUBCASE("an update for a different grid is refused by name") {
        TileContent moved = newer;
        moved.origin_x_m += 1000.0;
        CHECK_THROWS_WITH_AS(make_tile_update(base, moved, 64 * 1024), doctest::Contains("--update-from"), InputError);
    }
}

TEST_CASE("a budget the full tile fits in gives the full tile") {
    const TileContent content = analytic_content();
    const std::size_t full_bytes = encode_tile(content).size();
    const BudgetedTile chosen = make_budgeted_tile(content, full_bytes + 10);
    CHECK(chosen.lossless);
    CHECK(chosen.bytes.size() == full_bytes);
    CHECK(load_tile_bytes(chosen.bytes, "full").tile.header.format_version == tile::kFormatVersion);
    CHECK(chosen.fidelity.max_error_m_s == 0.0);
}
