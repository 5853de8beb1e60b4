// The doctest runner shared by every test binary. Tests that read
// ../shared/data are in the test suite "shared_data": where that folder is
// missing outside CI they are skipped, with a line naming the folder, and
// doctest's closing summary counts them as skipped; with CI=true they run,
// and fail naming the missing file.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "fixture_paths.hpp"

int main(int argc, char** argv) {
    doctest::Context context;
    context.applyCommandLine(argc, argv);
    const char* ci = std::getenv("CI");
    const bool in_ci = ci != nullptr && std::strcmp(ci, "true") == 0;
    std::error_code error;
    if (!in_ci && !std::filesystem::is_directory(glidepath::test::shared_data_dir(), error)) {
        std::cout << "skipping the test suite shared_data: " << glidepath::test::shared_data_dir()
                  << " is missing (outside CI; with CI=true these tests fail instead)\n";
        context.addFilter("test-suite-exclude", "shared_data");
    }
    return context.run();
}
