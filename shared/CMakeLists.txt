# Definitions both sides include: the tile format, status codes, checksums, units.
add_library(glidepath_shared STATIC glidepath/assert.cpp glidepath/status.cpp)
target_include_directories(glidepath_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(glidepath_shared PRIVATE ${GLIDEPATH_ONBOARD_FLAGS})
