# Host tools: netCDF and PROJ on the input side, the onboard library for
# everything a glider also runs.
add_library(glidepath_host STATIC
  atomic_file.cpp
  axis_interpolation.cpp
  glider_simulator.cpp
  gridded_current_model.cpp
  parallel_leg_cost.cpp
  thread_pool.cpp
  cf_time.cpp
  command_line_values.cpp
  forecast_loading.cpp
  forecast_source.cpp
  horizontal_locator.cpp
  mission.cpp
  mission_planner.cpp
  mission_simulation.cpp
  output_folder.cpp
  plan_map.cpp
  plan_outputs.cpp
  netcdf_file.cpp
  proj_transform.cpp
  tile_builder.cpp
  tile_encoder.cpp
  tile_file.cpp
  tile_summary.cpp
)
target_include_directories(glidepath_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
target_link_libraries(glidepath_host PUBLIC glidepath_onboard netCDF::netcdf PROJ::proj Threads::Threads
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_options(glidepath_host PRIVATE -Wall -Wextra)

add_executable(glidepath main.cpp tiles_command.cpp info_command.cpp plan_command.cpp sim_command.cpp)
target_link_libraries(glidepath PRIVATE glidepath_host CLI11::CLI11)
target_compile_options(glidepath PRIVATE -Wall -Wextra)
