# Benchmarks: run by hand (scripts/bench.sh), never as timed tests.
add_executable(tile_size_bench tile_size_bench.cpp)
target_link_libraries(tile_size_bench PRIVATE glidepath_host CLI11::CLI11)
