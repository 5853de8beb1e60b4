#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "host/netcdf_builder.hpp"

using namespace glidepath;

TEST_CASE("an atomic write replaces the file whole or not at all") {
    const test::TemporaryFolder folder;
    const std::string path = folder.path("out.bin");
    write_file_atomically(path, "first version");
    write_file_atomically(path, "second");
    CHECK(read_file_bytes(path) == std::vector<std::uint8_t>{'s', 'e', 'c', 'o', 'n', 'd'});
    // No temporary files are left behind.
    std::size_t entries = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder.path())) entries += entry.is_regular_file();
    CHECK(entries == 1);
}

TEST_CASE("a missing or read-only folder is a clear error and the old file survives") {
    const test::TemporaryFolder folder;
    CHECK_THROWS_WITH_AS(write_file_atomically(folder.path("no/such/dir/out.bin"), "x"),
                         doctest::Contains("no/such/dir/out.bin"), InputError);
    if (geteuid() == 0) {
        MESSAGE("running as root: permission bits do not stop writes; read-only case checked by the missing folder only");
        return;
    }
    const std::string path = folder.path("keep.bin");
    write_file_atomically(path, "precious");
    std::filesystem::permissions(folder.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
    CHECK_THROWS_AS(write_file_atomically(path, "clobber"), InputError);
    std::filesystem::permissions(folder.path(), std::filesystem::perms::owner_all);
    CHECK(read_file_bytes(path).size() == 8);
}

TEST_CASE("a failed rename leaves no temporary file and the destination as it was") {
    const test::TemporaryFolder folder;
    const std::string path = folder.path("a_directory");
    std::filesystem::create_directory(path);
    std::ofstream(path + "/inside.txt") << "keep";
    CHECK_THROWS_WITH_AS(write_file_atomically(path, "data"), doctest::Contains("a_directory"), InputError);
    CHECK(std::filesystem::is_directory(path));
    CHECK(std::filesystem::exists(path + "/inside.txt"));
    std::size_t entries = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder.path())) entries += entry.is_regular_file();
    CHECK(entries == 0);
}
