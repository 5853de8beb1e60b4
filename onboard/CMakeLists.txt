# The onboard library: standard library only, no heap after setup,
# no exceptions, no RTTI. Never includes host headers.
add_library(glidepath_onboard STATIC
  file_replacement.cpp
  dive_profiles.cpp
  glider_flight.cpp
  gliderdos_files.cpp
  lattice_stencil.cpp
  planner.cpp
  planner_smoothing.cpp
  planning_space.cpp
  replan_inputs.cpp
  replanner.cpp
  tile_current_model.cpp
  tile_reader.cpp
  transverse_mercator.cpp
  travel_time.cpp
)
target_include_directories(glidepath_onboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glidepath_onboard PUBLIC glidepath_shared)
target_compile_options(glidepath_onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})

# The replanner binary a glider runs after each surfacing.
add_executable(glidepath-onboard replanner_main.cpp)
target_link_libraries(glidepath-onboard PRIVATE glidepath_onboard)
target_compile_options(glidepath-onboard PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})
