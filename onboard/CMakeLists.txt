# The onboard library: standard library and Eigen (fixed-size matrices,
# EIGEN_NO_MALLOC) only, no heap after setup, no exceptions, no RTTI. Never
# includes host headers. Folders from the bottom up (each includes only its own
# and those before it; docs/layout.md): base, tiles, ocean, flight, search,
# replan.
add_library(glidepath_onboard STATIC
  base/current_field.cpp
  base/file_replacement.cpp
  base/gliderdos_files.cpp
  base/text_lines.cpp
  base/transverse_mercator.cpp
  base/glider_frame.cpp
  base/whole_files.cpp
  tiles/tile_chunk_decoder.cpp
  tiles/tile_reader.cpp
  tiles/tile_header_parse.cpp
  tiles/tile_update.cpp
  tiles/tile_update_application.cpp
  ocean/dive_history.cpp
  ocean/dive_residual_field.cpp
  ocean/forecast_error_estimate.cpp
  ocean/tile_current_model.cpp
  flight/dive_profiles.cpp
  flight/glider_flight.cpp
  flight/travel_time.cpp
  search/coastline_clearance.cpp
  search/held_track_bound.cpp
  search/lattice_stencil.cpp
  search/planner.cpp
  search/planner_goal_bound.cpp
  search/plan_result_names.cpp
  search/planner_smoothing.cpp
  search/planning_space.cpp
  replan/commanded_displacement.cpp
  replan/dac_history.cpp
  replan/progress_watch.cpp
  replan/replan_inputs.cpp
  replan/replan_window.cpp
  replan/replanner.cpp
  replan/replanner_held.cpp
  replan/replanner_folder.cpp
  replan/replanner_setup.cpp
)
target_include_directories(glidepath_onboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Eigen is header-only and architecture-independent: the host's headers serve
# the cross builds too (only its own folder is put on the include path).
find_path(EIGEN3_INCLUDE_DIR Eigen/Dense PATHS /usr/include/eigen3 PATH_SUFFIXES eigen3 REQUIRED)
target_include_directories(glidepath_onboard SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
target_link_libraries(glidepath_onboard PUBLIC glidepath_shared)
target_compile_options(glidepath_onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})

# The replanner binary a glider runs after each surfacing.
add_executable(glidepath-onboard replan/replanner_main.cpp)
target_link_libraries(glidepath-onboard PRIVATE glidepath_onboard)
target_compile_options(glidepath-onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})
