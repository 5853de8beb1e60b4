# Benchmarks: run by hand (scripts/bench.sh), never as timed tests.
add_executable(onboard_cost_bench onboard_cost_bench.cpp)
target_link_libraries(onboard_cost_bench PRIVATE glidepath_onboard)
target_compile_definitions(onboard_cost_bench PRIVATE GLIDEPATH_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/fixtures")

if(NOT GLIDEPATH_ONBOARD_ONLY)
  add_executable(tile_size_bench tile_size_bench.cpp)
  target_link_libraries(tile_size_bench PRIVATE glidepath_host CLI11::CLI11)
  add_executable(current_sample_bench current_sample_bench.cpp)
  target_link_libraries(current_sample_bench PRIVATE glidepath_host)
endif()
