#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "allocation_counter.hpp"
#include "analytic_flow.hpp"
#include "fixture_paths.hpp"
#include "flow_comparison.hpp"
#include "glidepath/crc32.hpp"
#include "glidepath/little_endian.hpp"
#include "ocean/tile_current_model.hpp"
#include "onboard/tile_test_support.hpp"

using namespace glidepath;
using namespace glidepath::test;

namespace {

constexpr double kFixtureResolutionDeg = 0.05;  // glidepath-fixture's default grid

// The analytic flow a committed fixture tile was made from (fixtures/regenerate.sh).
fixtures::AnalyticFlow flow_of(const std::string& name) {
    fixtures::FlowParameters p;
    if (name == "uniform_4km") {
        p.kind = fixtures::FlowKind::uniform;
        p.speed_m_s = 0.25;
        p.direction_deg = 60.0;
    } else if (name == "tidal_jet_4km") {
        p.kind = fixtures::FlowKind::tidal_jet;
        p.speed_m_s = 0.3;
    } else {
        p.kind = fixtures::FlowKind::depth_shear;
        p.speed_m_s = 0.3;
    }
    return fixtures::AnalyticFlow(p, fixtures::FixtureBox{});
}

// Compares the tile with the flow; times relative to the tile's first step.
FlowComparison compare_with_flow(const OwnedTile& owned, const fixtures::AnalyticFlow& flow) {
    return test::compare_with_flow(owned.tile, flow, kFixtureResolutionDeg);
}

bool near_boundary(const fixtures::AnalyticFlow& flow, double lat, double lon, double depth) {
    return test::near_boundary(flow, lat, lon, depth, kFixtureResolutionDeg);
}

std::vector<std::uint8_t> fixture_bytes(const std::string& name) {
    const std::vector<std::uint8_t> bytes = read_bytes(fixture_tile(name));
    REQUIRE_MESSAGE(!bytes.empty(), "missing fixture " << fixture_tile(name) << " (run fixtures/regenerate.sh)");
    return bytes;
}

// Rewrites the header CRC after a deliberate header edit.
void reseal_header(std::vector<std::uint8_t>& bytes) {
    le::store_u32(bytes.data() + tile::offset::header_crc, crc32(bytes.data(), tile::kHeaderCrcOffset));
}

}  // namespace

TEST_CASE("committed fixture tiles load and describe their grid") {
    const OwnedTile owned = load_owned(fixture_bytes("uniform_4km"));
    REQUIRE(owned.error.ok());
    const tile::TileHeader& h = owned.tile.header;
    CHECK(h.format_version == 1);
    CHECK(h.spacing_m == 4000.0);
    CHECK(h.nz == 7);  // 0..200 m of 0,10,20,50,100,150,200,300
    CHECK(h.nt == 3);  // 6 h at 3-hourly steps
    CHECK(owned.tile.depths_m[0] == 0.0f);
    CHECK(owned.tile.depths_m[6] == 200.0f);
    CHECK(owned.tile.times_utc_s[0] == 1704067200);  // 2024-01-01T00:00:00Z
    CHECK(owned.tile.times_utc_s[2] - owned.tile.times_utc_s[0] == 6 * 3600);
    CHECK(h.max_quantisation_error_m_s <= 0.5 * h.velocity_step_m_s + 1e-9);
    CHECK(h.max_quantisation_error_m_s <= 0.001);
}

TEST_CASE("uniform fixture round trip agrees with the analytic flow to quantisation accuracy") {
    const OwnedTile owned = load_owned(fixture_bytes("uniform_4km"));
    REQUIRE(owned.error.ok());
    const FlowComparison c = compare_with_flow(owned, flow_of("uniform_4km"));
    CHECK(c.compared > 10000);
    // Half a quantum plus float32 storage in the netCDF fixture.
    CHECK(c.worst_m_s <= 0.5 * owned.tile.header.velocity_step_m_s + 1e-6);
}

TEST_CASE("depth-shear fixture keeps surface and deep currents opposite") {
    const OwnedTile owned = load_owned(fixture_bytes("depth_shear_4km"));
    REQUIRE(owned.error.ok());
    const FlowComparison c = compare_with_flow(owned, flow_of("depth_shear_4km"));
    CHECK(c.compared > 10000);
    CHECK(c.worst_m_s <= 0.5 * owned.tile.header.velocity_step_m_s + 1e-6);
}

TEST_CASE("tidal jet fixture agrees with the analytic flow within the resampling error bound") {
    const OwnedTile owned = load_owned(fixture_bytes("tidal_jet_4km"));
    REQUIRE(owned.error.ok());
    const FlowComparison c = compare_with_flow(owned, flow_of("tidal_jet_4km"));
    CHECK(c.compared > 10000);
    // Bilinear error of U sech^2(y/w) on a source grid of h = 0.05 deg of
    // latitude (5.56 km) is at most h^2/8 |f''| = h^2 U / (4 w^2) = 10.3 mm/s
    // (U = 0.3 m/s, w = 15 km), plus half a quantum (0.98 mm/s).
    const double h = kFixtureResolutionDeg * 111195.0;
    const double bound = h * h * 0.3 / (4 * 15000.0 * 15000.0) + 0.5 * owned.tile.header.velocity_step_m_s + 1e-6;
    CHECK(c.worst_m_s <= bound);
}

TEST_CASE("land and seabed come through as valid level counts") {
    const OwnedTile owned = load_owned(fixture_bytes("uniform_4km"));
    REQUIRE(owned.error.ok());
    const tile::TileHeader& h = owned.tile.header;
    const fixtures::AnalyticFlow flow = flow_of("uniform_4km");
    const TransverseMercator tm = projection_of(h);
    std::size_t island = 0, bank = 0, open = 0;
    for (std::size_t y = 0; y < h.ny; ++y) {
        for (std::size_t x = 0; x < h.nx; ++x) {
            const GeoPoint p = tm.inverse(PlanePoint{h.origin_x_m + x * h.spacing_m, h.origin_y_m + y * h.spacing_m});
            if (near_boundary(flow, p.lat_deg, p.lon_deg, 0.0) || near_boundary(flow, p.lat_deg, p.lon_deg, 100.0)) continue;
            const std::uint8_t levels = owned.tile.valid_levels[y * h.nx + x];
            if (flow.is_land(p.lat_deg, p.lon_deg)) {
                CHECK(levels == 0);
                ++island;
            } else if (flow.seabed_depth_m(p.lat_deg, p.lon_deg) < 100.0) {
                CHECK(levels == 4);  // 0, 10, 20, 50 m lie above the 60 m bank
                ++bank;
            } else if (p.lat_deg > 47.6 && p.lat_deg < 48.9 && p.lon_deg > -52.4 && p.lon_deg < -49.6) {
                CHECK(levels == 7);
                ++open;
            }
        }
    }
    CHECK(island >= 3);  // the island is small: about 35 cells, most near its shore
    CHECK(bank > 10);
    CHECK(open > 1000);
}

TEST_CASE("a replaced block decodes to the same samples") {
    const std::vector<std::uint8_t> bytes = fixture_bytes("tidal_jet_4km");
    const OwnedTile owned = load_owned(bytes);
    REQUIRE(owned.error.ok());
    const tile::TileHeader& h = owned.tile.header;
    std::vector<std::int16_t> copy(h.sample_count(), 0);
    for (std::uint32_t block = 0; block < h.block_count(); ++block) {
        const std::uint8_t* entry = bytes.data() + h.directory_offset + tile::kDirectoryEntryBytes * block;
        const tile::TileError error = tile::decode_tile_block(h, owned.tile.valid_levels, block,
                                                              bytes.data() + le::load_u32(entry), le::load_u32(entry + 4),
                                                              copy.data());
        REQUIRE(error.ok());
    }
    CHECK(std::equal(copy.begin(), copy.end(), owned.tile.samples));
}

TEST_CASE("corrupt tile files give their specific errors") {
    const std::vector<std::uint8_t> good = fixture_bytes("tidal_jet_4km");
    tile::TileHeader h;
    REQUIRE(tile::parse_tile_header(good.data(), good.size(), h).ok());

    const auto error_of = [](const std::vector<std::uint8_t>& bytes) { return load_owned(bytes).error; };

    SUBCASE("a flipped byte in each section is a CRC mismatch naming the section") {
        struct Case {
            std::size_t offset;
            TileSection section;
        };
        const std::uint32_t first_block_offset = le::load_u32(good.data() + h.directory_offset);
        const Case cases[] = {{tile::offset::spacing_m + 3, TileSection::header},
                              {h.axes_offset + 5, TileSection::axes},
                              {h.levels_offset + 1, TileSection::levels},
                              {h.directory_offset + 2, TileSection::directory},
                              {first_block_offset + 7, TileSection::block},
                              {good.size() - 1, TileSection::block}};
        for (const Case& c : cases) {
            std::vector<std::uint8_t> bytes = good;
            bytes[c.offset] ^= 0x10;
            const tile::TileError error = error_of(bytes);
            CAPTURE(c.offset);
            CHECK(error.status == Status::tile_crc_mismatch);
            CHECK(error.section == c.section);
        }
    }
    SUBCASE("truncation names the section it cuts into") {
        CHECK(error_of(std::vector<std::uint8_t>(good.begin(), good.begin() + 100)).status == Status::tile_truncated);
        std::vector<std::uint8_t> cut(good.begin(), good.end() - 10);
        const tile::TileError error = error_of(cut);
        CHECK(error.status == Status::tile_truncated);
        CHECK(error.section == TileSection::block);
        std::vector<std::uint8_t> cut_axes(good.begin(), good.begin() + h.axes_offset + 4);
        CHECK(error_of(cut_axes).section == TileSection::axes);
        CHECK(error_of({}).status == Status::tile_truncated);
    }
    SUBCASE("an unknown version is refused before anything else is trusted") {
        std::vector<std::uint8_t> bytes = good;
        le::store_u16(bytes.data() + tile::offset::format_version, 3);
        reseal_header(bytes);
        CHECK(error_of(bytes).status == Status::tile_unsupported_version);
    }
    SUBCASE("bad magic") {
        std::vector<std::uint8_t> bytes = good;
        bytes[0] = 'X';
        CHECK(error_of(bytes).status == Status::tile_bad_magic);
    }
    SUBCASE("inconsistent sizes in a correctly sealed header") {
        std::vector<std::uint8_t> bytes = good;
        le::store_u32(bytes.data() + tile::offset::nx, h.nx + 1);
        reseal_header(bytes);
        CHECK(error_of(bytes).status == Status::tile_inconsistent_sizes);
        std::vector<std::uint8_t> longer = good;
        longer.push_back(0);
        CHECK(error_of(longer).status == Status::tile_inconsistent_sizes);
        std::vector<std::uint8_t> zero_spacing = good;
        le::store_f64(zero_spacing.data() + tile::offset::spacing_m, 0.0);
        reseal_header(zero_spacing);
        CHECK(error_of(zero_spacing).status == Status::tile_inconsistent_sizes);
    }
    SUBCASE("a block whose CRC matches but whose bits are garbage is a corrupt block") {
        std::vector<std::uint8_t> bytes = good;
        std::uint8_t* entry = bytes.data() + h.directory_offset;
        const std::uint32_t offset = le::load_u32(entry), size = le::load_u32(entry + 4);
        REQUIRE(size > 8);
        for (std::uint32_t k = 0; k < size; ++k) bytes[offset + k] = 0xFF;  // all escapes: overruns
        le::store_u32(entry + 8, crc32(bytes.data() + offset, size));
        le::store_u32(bytes.data() + tile::offset::directory_crc, crc32(bytes.data() + h.directory_offset, h.directory_size));
        reseal_header(bytes);
        const tile::TileError error = error_of(bytes);
        CHECK(error.status == Status::tile_corrupt_block);
        CHECK(error.section == TileSection::block);
        CHECK(error.block_index == 0);
    }
    SUBCASE("storage smaller than the tile needs is refused, not overrun") {
        std::vector<std::int64_t> times(h.nt);
        std::vector<float> depths(h.nz);
        std::vector<std::uint8_t> levels(h.cell_count());
        std::vector<std::int16_t> samples(h.sample_count() - 1);
        tile::TileStorage storage{times.data(), times.size(), depths.data(), depths.size(),
                                  levels.data(), levels.size(), samples.data(), samples.size()};
        tile::Tile tile;
        CHECK(tile::load_tile(good.data(), good.size(), storage, tile).status == Status::capacity_too_small);
    }
}

TEST_CASE("validating and decoding a tile makes no heap allocation") {
    const std::vector<std::uint8_t> bytes = fixture_bytes("tidal_jet_4km");
    tile::TileHeader h;
    REQUIRE(tile::parse_tile_header(bytes.data(), bytes.size(), h).ok());
    std::vector<std::int64_t> times(h.nt);
    std::vector<float> depths(h.nz);
    std::vector<std::uint8_t> levels(h.cell_count());
    std::vector<std::int16_t> samples(h.sample_count());
    std::vector<std::int64_t> scratch((tile::tile_scratch_bytes(h) + 7) / 8);
    const tile::TileStorage storage{times.data(),   times.size(),   depths.data(),
                                    depths.size(),  levels.data(),  levels.size(),
                                    samples.data(), samples.size(), reinterpret_cast<std::uint8_t*>(scratch.data()),
                                    scratch.size() * 8};
    tile::Tile tile;
    const test::AllocationScope scope;
    const tile::TileError error = tile::load_tile(bytes.data(), bytes.size(), storage, tile);
    const long allocations = scope.allocations();
    CHECK(error.ok());
    CHECK(allocations == 0);
    // The counter itself works: a vector allocates.
    const test::AllocationScope check_scope;
    std::vector<int> probe(10);
    CHECK(check_scope.allocations() >= 1);
}

namespace {

// `window` of the tile in `bytes`, decoded into `memory`.
tile::TileError load_window(const std::vector<std::uint8_t>& bytes, const tile::TileWindow& window,
                            std::vector<std::uint8_t>& memory, tile::Tile& part) {
    tile::TileHeader h;
    const tile::TileError parsed = tile::parse_tile_header(bytes.data(), bytes.size(), h);
    if (!parsed.ok()) return parsed;
    memory.assign(window_storage_bytes(h, window), 0);
    std::uint8_t* cursor = memory.data();
    tile::TileStorage storage;
    REQUIRE(carve_window_storage(h, window, cursor, memory.data() + memory.size(), storage));
    return tile::load_tile_window(bytes.data(), bytes.size(), window, storage, part);
}

}  // namespace

TEST_CASE("a window holds exactly the whole tile's samples of its cells and steps") {
    const std::vector<std::uint8_t> bytes = fixture_bytes("tidal_jet_4km");
    const test::OwnedTile whole = test::load_owned(bytes);
    REQUIRE(whole.error.ok());
    const tile::TileHeader& h = whole.tile.header;
    REQUIRE(h.nt >= 4);
    // Inside one block, across block edges, the last steps only, one cell.
    const tile::TileWindow windows[] = {{2, 3, 5, 4, 0, h.nt},
                                        {10, 12, 30, 20, 3, static_cast<std::uint16_t>(h.nt - 3)},
                                        {0, 0, h.nx, h.ny, static_cast<std::uint16_t>(h.nt - 1), 1},
                                        {h.nx - 1, h.ny - 1, 1, 1, 1, 2}};
    for (const tile::TileWindow& w : windows) {
        CAPTURE(w.x0);
        CAPTURE(w.t0);
        std::vector<std::uint8_t> memory;
        tile::Tile part;
        REQUIRE(load_window(bytes, w, memory, part).ok());
        CHECK(part.header.nx == w.nx);
        CHECK(part.header.nt == w.nt);
        CHECK(part.header.origin_x_m == doctest::Approx(h.origin_x_m + w.x0 * h.spacing_m));
        CHECK(part.header.forecast_end_utc_s == whole.tile.times_utc_s[h.nt - 1]);
        for (std::size_t t = 0; t < w.nt; ++t) CHECK(part.times_utc_s[t] == whole.tile.times_utc_s[w.t0 + t]);
        CHECK(window_mismatches(part, w, whole.tile) == 0);
    }
    SUBCASE("a window beyond the grid is refused") {
        std::vector<std::uint8_t> memory;
        tile::Tile part;
        CHECK(load_window(bytes, tile::TileWindow{h.nx - 2, 0, 3, 1, 0, 1}, memory, part).status == Status::invalid_parameters);
    }
}

TEST_CASE("the current model says when a window left out what was sampled") {
    const std::vector<std::uint8_t> bytes = fixture_bytes("tidal_jet_4km");
    tile::TileHeader h;
    REQUIRE(tile::parse_tile_header(bytes.data(), bytes.size(), h).ok());
    const tile::TileWindow w{10, 10, 20, 15, 2, 4};
    std::vector<std::uint8_t> memory;
    tile::Tile part;
    REQUIRE(load_window(bytes, w, memory, part).ok());
    const double inside_x = part.header.origin_x_m + 5 * h.spacing_m, inside_y = part.header.origin_y_m + 5 * h.spacing_m;
    const double first = static_cast<double>(part.times_utc_s[0]), last = static_cast<double>(part.times_utc_s[w.nt - 1]);
    {
        const TileCurrentModel model(part, InterpolationMethods{});
        (void)model.sample(inside_x, inside_y, 0.0, 0.5 * (first + last));
        CHECK_FALSE(model.sampled_beyond_window());
        (void)model.sample(h.origin_x_m, h.origin_y_m, 0.0, first);  // the file's corner: in the file, not the window
        CHECK(model.sampled_beyond_window());
    }
    {
        const TileCurrentModel model(part, InterpolationMethods{});
        (void)model.sample(h.origin_x_m - 10 * h.spacing_m, inside_y, 0.0, first);  // outside the file too: nothing left out
        CHECK_FALSE(model.sampled_beyond_window());
        (void)model.sample(inside_x, inside_y, 0.0, last + 60.0);  // after the window, before the file's end
        CHECK(model.sampled_beyond_window());
    }
    {
        const TileCurrentModel model(part, InterpolationMethods{});
        (void)model.sample(inside_x, inside_y, 0.0, first - 60.0);  // before the window, after the file's start
        CHECK(model.sampled_beyond_window());
    }
}

TEST_CASE("a budgeted tile decodes, whole or a window, without heap allocation and within the error it records") {
    const std::vector<std::uint8_t> full_bytes = fixture_bytes("tidal_jet_4km");
    const std::vector<std::uint8_t> bytes = fixture_bytes("tidal_jet_4km_budgeted");
    const test::OwnedTile full = test::load_owned(full_bytes);
    REQUIRE(full.error.ok());
    tile::TileHeader h;
    REQUIRE(tile::parse_tile_header(bytes.data(), bytes.size(), h).ok());
    REQUIRE(h.budgeted());
    REQUIRE(h.spatial_factor == 1);  // the same grid as the full tile: compare cell by cell
    std::vector<std::uint8_t> memory(tile_storage_bytes(h));
    std::uint8_t* cursor = memory.data();
    tile::TileStorage storage;
    REQUIRE(carve_tile_storage(h, cursor, memory.data() + memory.size(), storage));
    tile::Tile decoded;
    const test::AllocationScope scope;
    const tile::TileError error = tile::load_tile(bytes.data(), bytes.size(), storage, decoded);
    const tile::TileError verified = tile::verify_tile(bytes.data(), bytes.size(), storage);
    const long allocations = scope.allocations();
    REQUIRE(error.ok());
    CHECK(verified.ok());
    CHECK(allocations == 0);
    // Every sample within the recorded max error (plus the decoded sample's
    // own rounding), on this machine's arithmetic as on the host's.
    const double tolerance_m_s = h.max_quantisation_error_m_s + h.velocity_step_m_s;
    double worst_m_s = 0.0;
    for (std::size_t t = 0; t < h.nt; ++t) {
        for (std::size_t z = 0; z < h.nz; ++z) {
            for (std::size_t y = 0; y < h.ny; ++y) {
                for (std::size_t x = 0; x < h.nx; ++x) {
                    if (full.tile.valid_levels[y * h.nx + x] <= z) continue;
                    double error_m_s = 0.0;
                    for (std::size_t c = 0; c < 2; ++c) {
                        const double a = decoded.samples[tile::sample_index(t, z, y, x, c, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                        const double b = full.tile.samples[tile::sample_index(t, z, y, x, c, h.nx, h.ny, h.nz)] * h.velocity_step_m_s;
                        error_m_s += (a - b) * (a - b);
                    }
                    worst_m_s = std::fmax(worst_m_s, std::sqrt(error_m_s));
                }
            }
        }
    }
    CHECK(worst_m_s <= tolerance_m_s);
    // A window in the later steps, across the grid's middle, matches the whole decode.
    const tile::TileWindow w{20, 10, 17, 21, static_cast<std::uint16_t>(h.nt / 2), static_cast<std::uint16_t>(h.nt - h.nt / 2)};
    std::vector<std::uint8_t> window_memory;
    tile::Tile part;
    REQUIRE(load_window(bytes, w, window_memory, part).ok());
    CHECK(window_mismatches(part, w, decoded) == 0);
}
