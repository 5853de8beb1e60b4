// Benchmark: a current sample from a tile (fixed point, bilinear x/y, linear
// depth and time) against the same interpolation done in double precision
// on the netCDF arrays, in the same run. Prints "bench current_sample ...".
// Usage: current_sample_bench FORECAST.nc [--samples N]
#include <netcdf.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ingest/forecast_source.hpp"
#include "common/input_error.hpp"
#include "ingest/tile_builder.hpp"
#include "ocean/tile_current_model.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"
#include "base/transverse_mercator.hpp"
#include "tiles/tile_frame.hpp"

using namespace glidepath;

namespace {

// The baseline: u/v as doubles on the file's lon/lat grid, NaN for fill,
// interpolated bilinearly in lon/lat, then linearly in depth and time.
struct NetcdfArrays {
    std::vector<double> lon, lat, depth, time, u, v;
    std::size_t nx = 0, ny = 0, nz = 0, nt = 0;

    double at(const std::vector<double>& a, std::size_t t, std::size_t z, std::size_t j, std::size_t i) const {
        return a[((t * nz + z) * ny + j) * nx + i];
    }
    static void bracket(const std::vector<double>& axis, double p, std::size_t& k, double& w) {
        if (p <= axis.front()) { k = 0; w = 0; return; }
        if (p >= axis.back()) { k = axis.size() - 2; w = 1; return; }
        std::size_t lo = 0, hi = axis.size() - 1;
        while (hi - lo > 1) { const std::size_t mid = (lo + hi) / 2; (axis[mid] <= p ? lo : hi) = mid; }
        k = lo;
        w = (p - axis[lo]) / (axis[hi] - axis[lo]);
    }
    double layer(const std::vector<double>& a, std::size_t t, std::size_t z, std::size_t j, double wj, std::size_t i,
                 double wi) const {
        double sum = 0, weights = 0;
        for (int dj = 0; dj < 2; ++dj) {
            for (int di = 0; di < 2; ++di) {
                const double value = at(a, t, z, j + dj, i + di);
                const double weight = (dj ? wj : 1 - wj) * (di ? wi : 1 - wi);
                if (std::isnan(value) || weight <= 0) continue;
                sum += weight * value;
                weights += weight;
            }
        }
        return weights > 0 ? sum / weights : std::nan("");
    }
    double sample(const std::vector<double>& a, double lat_deg, double lon_deg, double d, double t_s) const {
        std::size_t i, j, z, t;
        double wi, wj, wz, wt;
        bracket(lon, lon_deg, i, wi);
        bracket(lat, lat_deg, j, wj);
        bracket(depth, d, z, wz);
        bracket(time, t_s, t, wt);
        const double a0 = layer(a, t, z, j, wj, i, wi) * (1 - wz) + layer(a, t, z + 1, j, wj, i, wi) * wz;
        const double a1 = layer(a, t + 1, z, j, wj, i, wi) * (1 - wz) + layer(a, t + 1, z + 1, j, wj, i, wi) * wz;
        return a0 * (1 - wt) + a1 * wt;
    }
};

NetcdfArrays read_arrays(const ForecastSource& source) {
    NetcdfArrays n;
    n.lon = source.u.grid.lon_deg;
    n.lat = source.u.grid.lat_deg;
    n.depth = source.depths_m;
    n.time = source.times_utc_s;
    n.nx = n.lon.size();
    n.ny = n.lat.size();
    n.nz = n.depth.size();
    n.nt = n.time.size();
    for (std::size_t t = 0; t < n.nt; ++t) {
        for (std::size_t z = 0; z < n.nz; ++z) {
            GridWindow all{0, n.ny, 0, n.nx};
            const std::vector<double> u = source.u.read_slab(t, z, all), v = source.v.read_slab(t, z, all);
            n.u.insert(n.u.end(), u.begin(), u.end());
            n.v.insert(n.v.end(), v.begin(), v.end());
        }
    }
    return n;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FORECAST.nc [--samples N]\n", argv[0]);
        return 2;
    }
    long samples = 2000000;
    for (int i = 2; i + 1 < argc; ++i) {
        if (!std::strcmp(argv[i], "--samples")) samples = std::atol(argv[i + 1]);
    }
    try {
        const ForecastSource source = open_forecast({argv[1]}, {});
        if (source.u.grid.curvilinear || source.depths_m.size() < 2 || source.times_utc_s.size() < 2) {
            std::fprintf(stderr, "the baseline needs a rectilinear grid with several levels and steps\n");
            return 2;
        }
        TileRequest request;
        request.spacing_m = 2000;
        request.depth_max_m = 200;
        TileBuildReport report;
        const LoadedTile loaded = load_tile_bytes(encode_tile(build_tile(source, request, report)), "bench");
        const TileCurrentModel model(loaded.tile, InterpolationMethods{});
        const NetcdfArrays arrays = read_arrays(source);
        const tile::TileHeader& h = loaded.tile.header;
        const TransverseMercator tm = tile_frame(h);

        std::mt19937 random(42);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const std::size_t points = 4096;
        std::vector<double> px(points), py(points), plat(points), plon(points), pd(points), pt(points);
        for (std::size_t k = 0; k < points; ++k) {
            px[k] = h.origin_x_m + 0.9 * (h.nx - 1) * h.spacing_m * unit(random) + 0.05 * (h.nx - 1) * h.spacing_m;
            py[k] = h.origin_y_m + 0.9 * (h.ny - 1) * h.spacing_m * unit(random) + 0.05 * (h.ny - 1) * h.spacing_m;
            const GeoPoint g = tm.inverse(PlanePoint{px[k], py[k]});
            plat[k] = g.lat_deg;
            plon[k] = g.lon_deg;
            pd[k] = 190 * unit(random);
            pt[k] = arrays.time.front() + (arrays.time.back() - arrays.time.front()) * unit(random);
        }
        double checksum_tile = 0, checksum_double = 0;
        const auto tile_start = std::chrono::steady_clock::now();
        for (long k = 0; k < samples; ++k) {
            const std::size_t i = static_cast<std::size_t>(k) & (points - 1);
            const CurrentSample c = model.sample(px[i], py[i], pd[i], pt[i]);
            checksum_tile += c.u_m_s + c.v_m_s;
        }
        const double tile_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tile_start).count();
        const auto double_start = std::chrono::steady_clock::now();
        for (long k = 0; k < samples; ++k) {
            const std::size_t i = static_cast<std::size_t>(k) & (points - 1);
            checksum_double += arrays.sample(arrays.u, plat[i], plon[i], pd[i], pt[i]) +
                               arrays.sample(arrays.v, plat[i], plon[i], pd[i], pt[i]);
        }
        const double double_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - double_start).count();
        std::printf("bench current_sample samples=%ld tile_ns_per_sample=%.1f netcdf_double_ns_per_sample=%.1f "
                    "ratio_tile_to_double=%.3f\n",
                    samples, 1e9 * tile_s / samples, 1e9 * double_s / samples, tile_s / double_s);
        std::printf("bench current_sample checksum_tile=%.3f checksum_double=%.3f\n", checksum_tile, checksum_double);
    } catch (const InputError& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 2;
    }
    return 0;
}
