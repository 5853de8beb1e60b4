# The onboard library: standard library and Eigen (fixed-size matrices,
# EIGEN_NO_MALLOC) only, no heap after setup, no exceptions, no RTTI. Never
# includes host headers.
add_library(glidepath_onboard STATIC
  commanded_displacement.cpp
  dac_history.cpp
  file_replacement.cpp
  forecast_error_estimate.cpp
  dive_profiles.cpp
  glider_flight.cpp
  gliderdos_files.cpp
  held_track_bound.cpp
  lattice_stencil.cpp
  planner.cpp
  planner_goal_bound.cpp
  planner_smoothing.cpp
  planning_space.cpp
  replan_inputs.cpp
  replanner.cpp
  replan_window.cpp
  text_lines.cpp
  tile_current_model.cpp
  tile_reader.cpp
  tile_chunk_decoder.cpp
  tile_update.cpp
  transverse_mercator.cpp
  travel_time.cpp
)
target_include_directories(glidepath_onboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Eigen is header-only and architecture-independent: the host's headers serve
# the cross builds too (only its own folder is put on the include path).
find_path(EIGEN3_INCLUDE_DIR Eigen/Dense PATHS /usr/include/eigen3 PATH_SUFFIXES eigen3 REQUIRED)
target_include_directories(glidepath_onboard SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
target_link_libraries(glidepath_onboard PUBLIC glidepath_shared)
target_compile_options(glidepath_onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})

# The replanner binary a glider runs after each surfacing.
add_executable(glidepath-onboard replanner_main.cpp)
target_link_libraries(glidepath-onboard PRIVATE glidepath_onboard)
target_compile_options(glidepath-onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})
