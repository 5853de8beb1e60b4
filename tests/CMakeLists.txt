# Tests mirror the source tree. Onboard tests build everywhere (host, ARM
# under qemu, sanitizers); host tests only in the full host build.
set(GLIDEPATH_TEST_DEFINITIONS
  GLIDEPATH_FIXTURES_DIR="${CMAKE_SOURCE_DIR}/fixtures"
  GLIDEPATH_SHARED_DATA_DIR="${GLIDEPATH_SHARED_DATA_DIR}"
  GLIDEPATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(onboard_tests
  test_main.cpp
  allocation_counter.cpp
  onboard/tiles/bit_reader_test.cpp
  onboard/replan/commanded_displacement_test.cpp
  onboard/flight/dive_profiles_test.cpp
  onboard/replan/dac_history_test.cpp
  onboard/replan/progress_watch_test.cpp
  onboard/ocean/dive_residual_field_test.cpp
  onboard/ocean/forecast_error_estimate_test.cpp
  onboard/flight/glider_flight_test.cpp
  onboard/search/held_track_bound_test.cpp
  onboard/search/coastline_clearance_test.cpp
  onboard/search/planner_test.cpp
  onboard/replan/replanner_test.cpp
  onboard/ocean/tile_current_model_test.cpp
  onboard/flight/travel_time_test.cpp
  onboard/tiles/tile_reader_test.cpp
  onboard/base/transverse_mercator_test.cpp
  onboard/base/cycle_cosine_test.cpp
  onboard/base/glider_frame_test.cpp
  ${CMAKE_SOURCE_DIR}/fixtures/generator/analytic_flow.cpp
)
target_include_directories(onboard_tests PRIVATE ${GLIDEPATH_DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/fixtures/generator)
find_package(Threads REQUIRED)  # the column cache's per-thread test
target_link_libraries(onboard_tests PRIVATE glidepath_onboard Threads::Threads)
target_compile_definitions(onboard_tests PRIVATE ${GLIDEPATH_TEST_DEFINITIONS})
target_compile_options(onboard_tests PRIVATE -Wall -Wextra -Werror)
# Route malloc and friends through the allocation counter.
target_link_options(onboard_tests PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)
if(CMAKE_CROSSCOMPILING)
  # Under qemu the heavy oracle tests (test suite "heavy") take minutes; they
  # run in the native and sanitizer builds of the same code. The rest runs
  # as two halves of about equal time (the planner's and the estimate's
  # tests, and every other file), so that ctest -j2 keeps both cores busy.
  set(first_half "*/planner_test.cpp,*/forecast_error_estimate_test.cpp")
  add_test(NAME onboard_tests_planner_estimate COMMAND onboard_tests --test-suite-exclude=heavy --source-file=${first_half})
  add_test(NAME onboard_tests_others COMMAND onboard_tests --test-suite-exclude=heavy --source-file-exclude=${first_half})
else()
  add_test(NAME onboard_tests COMMAND onboard_tests)
endif()

# The replanner binary as a glider runs it (under qemu in cross builds).
add_test(NAME replanner_cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/onboard/replan/replanner_cli_test.sh
  ${CMAKE_SOURCE_DIR}/fixtures ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:glidepath-onboard>)

if(NOT GLIDEPATH_ONBOARD_ONLY)
  find_package(ZLIB REQUIRED)
  add_executable(host_tests
    test_main.cpp
    host/common/axis_interpolation_test.cpp
    host/common/geo_types_test.cpp
    host/common/text_helpers_test.cpp
    host/ingest/cf_time_test.cpp
    host/model/gridded_current_model_test.cpp
    host/plan/plan_test.cpp
    host/plan/region_growth_test.cpp
    host/plan/coastline_plan_test.cpp
    host/plan/pilot_goto_list_test.cpp
    host/sim/glider_simulator_test.cpp
    host/sim/mission_simulation_test.cpp
    host/sim/truth_perturbation_test.cpp
    host/sim/dive_replay_test.cpp
    host/sim/progress_watch_test.cpp
    host/study/closed_loop_summary_test.cpp
    host/ingest/crc32_zlib_test.cpp
    host/ingest/forecast_source_test.cpp
    host/ingest/slocum_data_file_test.cpp
    host/ingest/slocum_dives_test.cpp
    host/ingest/projection_test.cpp
    host/ingest/real_data_test.cpp
    host/ingest/tile_round_trip_test.cpp
    host/ingest/budgeted_tile_test.cpp
    host/ingest/terrain_following_levels_test.cpp
    host/ingest/cf_grid_mapping_test.cpp
    host/ingest/fvcom_mesh_test.cpp
    host/ingest/gshhg_coastline_test.cpp
    host/common/atomic_file_test.cpp
    host/layering_test.cpp
    host/temporary_folder.cpp
  )
  target_include_directories(host_tests PRIVATE ${GLIDEPATH_DOCTEST_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(host_tests PRIVATE glidepath_host glidepath_fixtures ZLIB::ZLIB)
  target_compile_definitions(host_tests PRIVATE ${GLIDEPATH_TEST_DEFINITIONS})
  target_compile_options(host_tests PRIVATE -Wall -Wextra)
  add_test(NAME host_tests COMMAND host_tests)

  # The command line as a user meets it.
  add_test(NAME study_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/study/study_test.sh
    $<TARGET_FILE:glidepath> $<TARGET_FILE:glidepath-fixture> ${CMAKE_SOURCE_DIR}/fixtures/demo/mission.toml)
  # Forecasts over HTTP, from real servers started on 127.0.0.1.
  add_test(NAME remote_fetch_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/ingest/remote_fetch_test.sh
    $<TARGET_FILE:glidepath> $<TARGET_FILE:glidepath-fixture>)
  add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/cli/cli_test.sh
    $<TARGET_FILE:glidepath> $<TARGET_FILE:glidepath-fixture> ${GLIDEPATH_SHARED_DATA_DIR})
  # plan.html in headless Chromium (scripts/setup.sh browser), loaded from disk.
  add_test(NAME plan_page_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/outputs/plan_page_test.sh
    $<TARGET_FILE:glidepath> $<TARGET_FILE:glidepath-fixture> ${CMAKE_CURRENT_SOURCE_DIR}/host/outputs/png_pixels.py)
  add_test(NAME iridium_tile_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/host/cli/iridium_tile_test.sh
    $<TARGET_FILE:glidepath> $<TARGET_FILE:glidepath-fixture> $<TARGET_FILE:glidepath-onboard>)
endif()
add_subdirectory(fuzz)
