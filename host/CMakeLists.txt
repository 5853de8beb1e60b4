# Host tools, one folder per pipeline stage (docs/layout.md): common
# values, ingest (netCDF-C and PROJ), model, plan, sim, outputs, cli. A stage
# includes only itself and earlier stages (tests/host/layering_test.cpp).
add_library(glidepath_host STATIC
  common/atomic_file.cpp
  common/command_line_values.cpp
  common/utc_time.cpp
  common/geo_types.cpp
  common/interpolation_methods.cpp
  common/axis_interpolation.cpp
  ingest/cf_time.cpp
  ingest/cf_coordinates.cpp
  ingest/cf_units.cpp
  ingest/remote_file.cpp
  ingest/forecast_source.cpp
  ingest/forecast_aggregation.cpp
  ingest/gridded_currents.cpp
  ingest/horizontal_locator.cpp
  ingest/netcdf_file.cpp
  ingest/proj_transform.cpp
  ingest/tile_builder.cpp
  ingest/cell_sampling.cpp
  ingest/tile_encoder.cpp
  ingest/plane_coder.cpp
  ingest/budgeted_tile_encoder.cpp
  ingest/tile_fidelity.cpp
  ingest/tile_budget.cpp
  ingest/unstructured_mesh.cpp
  ingest/roms_staggered_grid.cpp
  ingest/cf_grid_mapping.cpp
  ingest/fvcom_mesh.cpp
  ingest/terrain_following_levels.cpp
  ingest/tile_update_encoder.cpp
  ingest/tile_file.cpp
  ingest/tile_summary.cpp
  ingest/lz4_blocks.cpp
  ingest/gshhg_coastline.cpp
  ingest/slocum_data_file.cpp
  ingest/slocum_sensor_list.cpp
  ingest/slocum_text.cpp
  ingest/slocum_dives.cpp
  model/gridded_current_model.cpp
  ingest/forecast_loading.cpp
  plan/mission.cpp
  plan/flown_plan.cpp
  plan/mission_planner.cpp
  plan/mission_coastline.cpp
  plan/mission_legs.cpp
  plan/pilot_goto_list.cpp
  plan/region_growth.cpp
  plan/onboard_mission_plan.cpp
  plan/route_candidates.cpp
  plan/route_lists.cpp
  sim/glider_simulator.cpp
  sim/progress_watch.cpp
  sim/coastline_grounding.cpp
  sim/mission_simulation.cpp
  sim/truth_perturbation.cpp
  sim/dive_replay.cpp
  outputs/output_folder.cpp
  outputs/plan_map.cpp
  outputs/plan_page.cpp
  outputs/plan_outputs.cpp
  outputs/sim_report.cpp
  outputs/glider_outputs.cpp
  study/study_spec.cpp
  study/study_engine.cpp
  study/study_results.cpp
  study/closed_loop_summary.cpp
)
target_include_directories(glidepath_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# UDUNITS-2 (Debian libudunits2-dev): CF unit strings (ingest/cf_units.hpp).
find_path(UDUNITS2_INCLUDE_DIR udunits2.h PATH_SUFFIXES udunits2 REQUIRED)
find_library(UDUNITS2_LIBRARY udunits2 REQUIRED)
# libcurl (libnetcdf-dev depends on a libcurl dev package): forecasts over HTTP.
find_package(CURL REQUIRED)
target_include_directories(glidepath_host SYSTEM PRIVATE ${UDUNITS2_INCLUDE_DIR} ${EIGEN3_INCLUDE_DIR})
# liblz4 (Debian liblz4-dev): Slocum G3 compressed data files (ingest/lz4_blocks.hpp).
find_path(LZ4_INCLUDE_DIR lz4.h REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)
find_package(Threads REQUIRED)  # sim flies its scenarios side by side (std::async)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
target_link_libraries(glidepath_host PUBLIC glidepath_onboard netCDF::netcdf PROJ::proj Threads::Threads
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ${UDUNITS2_LIBRARY} ${LZ4_LIBRARY} CURL::libcurl)
target_compile_options(glidepath_host PRIVATE -Wall -Wextra)

add_executable(glidepath cli/main.cpp cli/tiles_command.cpp cli/info_command.cpp cli/plan_command.cpp cli/sim_command.cpp cli/study_command.cpp
  cli/glider_command.cpp)
target_link_libraries(glidepath PRIVATE glidepath_host CLI11::CLI11)
target_compile_options(glidepath PRIVATE -Wall -Wextra)
