# imu_add_test(NAME SOURCES... [LIBS ...]): one gtest executable, tests discovered by ctest.
# SERIAL: the tests run with nothing else at the same time (e.g. they read pixels back from the
# one X server all GUI tests share, where another test's window could cover theirs).
function(imu_add_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  set(_serial FALSE)
  if(ARG_SERIAL)
    set(_serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 RUN_SERIAL ${_serial})
endfunction()

# Tests that run the firmware as a child get imu-sitl's path as IMU_SITL_PATH (and build it
# first) when it is part of the build; without it they skip themselves.
function(imu_test_uses_sitl name)
  if(TARGET imu-sitl)
    target_compile_definitions(${name} PRIVATE IMU_SITL_PATH="$<TARGET_FILE:imu-sitl>")
    add_dependencies(${name} imu-sitl)
  endif()
endfunction()

file(GLOB _test_rooms LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${_test_rooms})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
