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

if(NOT GLIDEPATH_ONBOARD_ONLY)
  add_executable(search_bench search_bench.cpp ${CMAKE_SOURCE_DIR}/fixtures/generator/analytic_flow.cpp)
  target_include_directories(search_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/tests/onboard
    ${CMAKE_SOURCE_DIR}/fixtures/generator)
  target_link_libraries(search_bench PRIVATE glidepath_onboard)
  # The Boost Graph Library baseline, when installed (scripts/bench.sh installs it).
  find_package(Boost 1.70 QUIET)
  if(Boost_FOUND AND EXISTS ${Boost_INCLUDE_DIRS}/boost/graph/dijkstra_shortest_paths.hpp)
    target_compile_definitions(search_bench PRIVATE GLIDEPATH_HAVE_BOOST_GRAPH)
    target_include_directories(search_bench SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
  endif()
endif()

if(NOT GLIDEPATH_ONBOARD_ONLY)
  add_executable(slocum_read_bench slocum_read_bench.cpp)
  target_link_libraries(slocum_read_bench PRIVATE glidepath_host)
endif()

# A QEMU plugin counting guest instructions (the ARM replan counts,
# scripts/bench.sh): built for the machine that runs qemu, not the glider.
if(NOT CMAKE_CROSSCOMPILING)
  add_library(qemu_instruction_count MODULE qemu_instruction_count.cpp)
  set_target_properties(qemu_instruction_count PROPERTIES PREFIX "lib")
endif()

if(NOT GLIDEPATH_ONBOARD_ONLY)
  add_executable(coastline_bench coastline_bench.cpp)
  target_link_libraries(coastline_bench PRIVATE glidepath_host)
endif()
