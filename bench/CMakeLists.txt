# Benchmarks are executables, not tests: ./scripts/bench runs everything in build/bench/.
# IMU_BUILD_BENCH=OFF leaves them out (scripts/sanitize does not need them).
if(NOT IMU_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)

# imu_add_bench(NAME SOURCES... [LIBS ...] [GBENCH]): GBENCH links Google Benchmark's main.
function(imu_add_bench name)
  cmake_parse_arguments(ARG "GBENCH" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  if(ARG_GBENCH)
    target_link_libraries(${name} PRIVATE benchmark::benchmark benchmark::benchmark_main)
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

file(GLOB _bench_rooms LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_bench_rooms})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
