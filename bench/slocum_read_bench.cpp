// The Slocum data reader (issue 36): decoding speed with a warm cache (MB of
// input per second, each file read REPEATS times after one warm-up read) and
// peak heap memory per file against the file's (decompressed) size, counted by this
// program's own operator new. Prints "bench slocum_read ..." lines.
// Usage: slocum_read_bench FOLDER [REPEATS]   (its .?bd/.?cd files; caches
//        in FOLDER, FOLDER/cache and FOLDER/../{cache,cac,config})
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "common/input_error.hpp"
#include "ingest/slocum_data_file.hpp"

namespace {

std::size_t g_in_use = 0, g_peak = 0;

}  // namespace

void* operator new(std::size_t size) {
    void* p = std::malloc(size + 16);
    if (p == nullptr) throw std::bad_alloc();
    *static_cast<std::size_t*>(p) = size;
    g_in_use += size;
    g_peak = std::max(g_peak, g_in_use);
    return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
    if (p == nullptr) return;
    char* block = static_cast<char*>(p) - 16;
    g_in_use -= *reinterpret_cast<std::size_t*>(block);
    std::free(block);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    if (argc < 2) {
        std::fprintf(stderr, "usage: slocum_read_bench FOLDER [REPEATS]\n");
        return 2;
    }
    const fs::path folder = argv[1];
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
    const std::vector<std::string> caches = {folder.string(), (folder / "cache").string(),
                                             (folder.parent_path() / "cache").string(), (folder.parent_path() / "cac").string(),
                                             (folder.parent_path() / "config").string(), (folder.parent_path().parent_path() / "config").string()};
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.is_regular_file() && glidepath::slocum::is_data_file_name(entry.path().string())) {
            files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    double input_bytes = 0, seconds = 0, worst_ratio = 0, cycles = 0, worst_small_bytes = 0;
    std::string worst;
    std::vector<double> ratios;  // files of at least 64 KiB
    std::size_t refused = 0;
    for (const std::string& path : files) {
        const double size = static_cast<double>(fs::file_size(path));
        try {
            const std::size_t before = g_in_use;
            g_peak = g_in_use;
            double plain = size;
            {
                const glidepath::slocum::DataFile warm = glidepath::slocum::read_data_file(path, caches);
                cycles += static_cast<double>(warm.cycle_count);
                plain = static_cast<double>(warm.plain_bytes);
            }
            // Against the plain (decompressed) size: the data's own size.
            const double ratio = static_cast<double>(g_peak - before) / plain;
            if (size < 65536) {
                worst_small_bytes = std::max(worst_small_bytes, static_cast<double>(g_peak - before));
            } else {
                ratios.push_back(ratio);
            }
            if (size >= 65536 && ratio > worst_ratio) {
                worst_ratio = ratio;
                worst = path;
            }
            const auto start = std::chrono::steady_clock::now();
            for (int r = 0; r < repeats; ++r) glidepath::slocum::read_data_file(path, caches);
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            input_bytes += size * repeats;
        } catch (const glidepath::InputError&) {
            ++refused;
        }
    }
    const std::string name = (folder.parent_path().filename() / folder.filename()).string();
    std::printf("bench slocum_read folder=%s files=%zu refused=%zu cycles=%.0f input_mb=%.1f mb_per_s=%.1f\n",
                name.c_str(), files.size(), refused, cycles, input_bytes / repeats / 1e6,
                input_bytes / 1e6 / seconds);
    std::sort(ratios.begin(), ratios.end());
    std::printf("bench slocum_read folder=%s files_of_64kib_or_more=%zu peak_heap_over_plain_size_median=%.2f "
                "worst=%.2f worst_file=%s smaller_files_peak_heap_kib_worst=%.0f\n",
                name.c_str(), ratios.size(), ratios.empty() ? 0.0 : ratios[ratios.size() / 2],
                worst_ratio, worst.empty() ? "-" : fs::path(worst).filename().string().c_str(), worst_small_bytes / 1024);
    return 0;
}
