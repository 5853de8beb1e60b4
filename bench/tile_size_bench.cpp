// Benchmark: tile size and conversion time against the same resampled subset
// written as float32 netCDF-4 and compressed with `nccopy -d 4 -s`.
// Prints one line per figure: "bench tile_size <key>=<value>".
#include <CLI/CLI.hpp>
#include <netcdf.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

#include "common/command_line_values.hpp"
#include "ingest/forecast_source.hpp"
#include "common/input_error.hpp"
#include "ingest/tile_builder.hpp"
#include "ingest/tile_encoder.hpp"
#include "ingest/tile_file.hpp"

namespace {

void check(int code, const char* what) {
    if (code != NC_NOERR) {
        std::fprintf(stderr, "netCDF error in %s: %s\n", what, nc_strerror(code));
        std::exit(3);
    }
}

long file_size(const std::string& path) {
    struct stat info {};
    return stat(path.c_str(), &info) == 0 ? static_cast<long>(info.st_size) : -1;
}

// Writes u/v plane values as float32 (time, depth, y, x) with NaN fill.
void write_float32_subset(const std::string& path, const glidepath::TileContent& content, const std::vector<float>& values) {
    int ncid, dims[4], u_id, v_id;
    check(nc_create(path.c_str(), NC_CLOBBER | NC_NETCDF4, &ncid), "create");
    check(nc_def_dim(ncid, "time", content.nt(), &dims[0]), "dim");
    check(nc_def_dim(ncid, "depth", content.nz(), &dims[1]), "dim");
    check(nc_def_dim(ncid, "y", content.ny, &dims[2]), "dim");
    check(nc_def_dim(ncid, "x", content.nx, &dims[3]), "dim");
    check(nc_def_var(ncid, "u", NC_FLOAT, 4, dims, &u_id), "var");
    check(nc_def_var(ncid, "v", NC_FLOAT, 4, dims, &v_id), "var");
    const float fill = std::nanf("");
    check(nc_def_var_fill(ncid, u_id, 0, &fill), "fill");
    check(nc_def_var_fill(ncid, v_id, 0, &fill), "fill");
    check(nc_enddef(ncid), "enddef");
    std::vector<float> u(values.size() / 2), v(values.size() / 2);
    for (std::size_t k = 0; k < u.size(); ++k) {
        u[k] = values[2 * k];
        v[k] = values[2 * k + 1];
    }
    check(nc_put_var_float(ncid, u_id, u.data()), "put u");
    check(nc_put_var_float(ncid, v_id, v.data()), "put v");
    check(nc_close(ncid), "close");
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"tile size and conversion-time benchmark"};
    std::vector<std::string> inputs;
    std::string region, depth = "0,1000", name = "subset", work = "/tmp";
    double spacing_m = 2000.0;
    app.add_option("forecast", inputs)->required();
    app.add_option("--region", region);
    app.add_option("--depth", depth);
    app.add_option("--spacing", spacing_m);
    app.add_option("--name", name, "label for the printed lines");
    app.add_option("--work", work, "folder for the temporary netCDF files");
    CLI11_PARSE(app, argc, argv);
    try {
        const auto started = std::chrono::steady_clock::now();
        const glidepath::ForecastSource source = glidepath::open_forecast(inputs, {});
        glidepath::TileRequest request;
        if (!region.empty()) request.region = glidepath::parse_region(region, "--region");
        const auto d = glidepath::parse_number_list(depth, 2, "--depth");
        request.depth_min_m = d[0];
        request.depth_max_m = d[1];
        request.spacing_m = spacing_m;
        request.keep_plane_values = true;
        glidepath::TileBuildReport report;
        const glidepath::TileContent content = glidepath::build_tile(source, request, report);
        const std::vector<std::uint8_t> bytes = glidepath::encode_tile(content);
        const double convert_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const auto decode_started = std::chrono::steady_clock::now();
        const glidepath::LoadedTile loaded = glidepath::load_tile_bytes(bytes, "benchmark tile");
        const double decode_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - decode_started).count();

        const std::string raw = work + "/glidepath_bench_" + name + "_f32.nc";
        const std::string deflated = work + "/glidepath_bench_" + name + "_f32_d4s.nc";
        write_float32_subset(raw, content, report.plane_values_m_s);
        const std::string command = "nccopy -d 4 -s " + raw + " " + deflated;
        if (std::system(command.c_str()) != 0) {
            std::fprintf(stderr, "'%s' failed\n", command.c_str());
            return 3;
        }
        const long nccopy_bytes = file_size(deflated);
        const double int16_bytes = static_cast<double>(content.samples.size()) * 2.0;
        std::printf("bench tile_size name=%s cells=%ux%u levels=%zu steps=%zu\n", name.c_str(), content.nx, content.ny,
                    content.nz(), content.nt());
        std::printf("bench tile_size name=%s tile_bytes=%zu nccopy_d4s_float32_bytes=%ld ratio_tile_to_nccopy=%.3f\n",
                    name.c_str(), bytes.size(), nccopy_bytes, static_cast<double>(bytes.size()) / nccopy_bytes);
        std::printf("bench tile_size name=%s plain_int16_bytes=%.0f ratio_int16_to_nccopy=%.3f\n", name.c_str(),
                    int16_bytes, int16_bytes / nccopy_bytes);
        std::printf("bench tile_size name=%s max_quantisation_error_mm_s=%.3f rms_quantisation_error_mm_s=%.3f\n",
                    name.c_str(), content.max_quantisation_error_m_s * 1000, content.rms_quantisation_error_m_s * 1000);
        std::printf("bench tile_size name=%s convert_s=%.3f decode_s=%.4f\n", name.c_str(), convert_s, decode_s);
        std::remove(raw.c_str());
        std::remove(deflated.c_str());
    } catch (const glidepath::InputError& error) {
        std::fprintf(stderr, "error: %s\n", error.what());
        return 2;
    }
    return 0;
}
