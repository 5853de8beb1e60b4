# Fuzz targets (tests/fuzz/fuzz_*.cpp, one LLVMFuzzerTestOneInput each).
# With GLIDEPATH_FUZZ (clang, scripts/fuzz.sh) each becomes a libFuzzer
# binary fuzz_NAME too; in every build each is also replay_NAME, which
# replays the seed corpus and the regression inputs as an ordinary test.
set(GLIDEPATH_ONBOARD_FUZZ_TARGETS tile_reader mission_plan surfacing_state)
set(GLIDEPATH_HOST_FUZZ_TARGETS mission_file slocum_data_file)
set(targets ${GLIDEPATH_ONBOARD_FUZZ_TARGETS})
if(NOT GLIDEPATH_ONBOARD_ONLY)
  list(APPEND targets ${GLIDEPATH_HOST_FUZZ_TARGETS})
endif()

foreach(name IN LISTS targets)
  if(name IN_LIST GLIDEPATH_HOST_FUZZ_TARGETS)
    set(library glidepath_host)
  else()
    set(library glidepath_onboard)
  endif()
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  add_test(NAME fuzz_replay_${name} COMMAND replay_${name}
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set(binaries replay_${name})
  if(GLIDEPATH_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND binaries fuzz_${name})
  endif()
  foreach(binary IN LISTS binaries)
    target_link_libraries(${binary} PRIVATE ${library})
    target_include_directories(${binary} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../onboard)
    target_compile_options(${binary} PRIVATE -Wall -Wextra -Werror)
  endforeach()
endforeach()
