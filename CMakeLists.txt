cmake_minimum_required(VERSION 3.25)
project(imustation VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings everywhere; errors when CI is set (or IMU_WERROR=ON).
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(IMU_WERROR "Treat warnings as errors" ${_werror_default})
add_compile_options(-Wall -Wextra)
if(IMU_WERROR)
  add_compile_options(-Werror)
endif()

option(IMU_BUILD_TESTS "Build the tests" ON)
option(IMU_BUILD_BENCH "Build the benchmarks" ON)
option(IMU_BUILD_GUI "Build the Qt ground station" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib 2.1 REQUIRED)
find_package(Threads REQUIRED)
# Host-side JSON (calibration files, the simulator's truth, --json output); never in firmware/.
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)

# Rooms are added only once they exist, so each can grow on its own.
foreach(room core firmware app ui bench resources)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
include(cmake/packaging.cmake)

if(IMU_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
