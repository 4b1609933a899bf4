# libFuzzer harnesses: a project of their own, built with clang into build-fuzz/ by scripts/fuzz
# (the normal gcc build does not see this folder). Each target takes bytes from the fuzzer,
# feeds them to one parser or the EKF and aborts when an invariant the README states breaks;
# AddressSanitizer and UndefinedBehaviorSanitizer (no recovery) turn memory errors and undefined
# behaviour into findings too.
cmake_minimum_required(VERSION 3.25)
project(imustation_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz does)")
endif()

set(IMU_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

set(IMU_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(-Wall -Wextra -Werror -g -O2 ${IMU_SANITIZE} -fsanitize=fuzzer-no-link)
add_link_options(${IMU_SANITIZE})

# The parts of imucore the harnesses reach (the rest needs GeographicLib, libserialport, threads).
add_library(fuzzcore STATIC
  ${IMU_ROOT}/core/calibration/cal_json.cpp
  ${IMU_ROOT}/core/calibration/ellipsoid_fit.cpp
  ${IMU_ROOT}/core/calibration/heading_error.cpp
  ${IMU_ROOT}/core/calibration/mag_calibration.cpp
  ${IMU_ROOT}/core/calibration/sphere_coverage.cpp
  ${IMU_ROOT}/core/io/csv_lines.cpp
  ${IMU_ROOT}/core/io/imu_csv.cpp
  ${IMU_ROOT}/core/io/text_format.cpp
  ${IMU_ROOT}/core/link/link_spec.cpp
  ${IMU_ROOT}/core/log/tlog_export.cpp
  ${IMU_ROOT}/core/log/tlog_reader.cpp)
target_include_directories(fuzzcore PUBLIC ${IMU_ROOT}/core ${IMU_ROOT}/firmware)
target_link_libraries(fuzzcore PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

set(IMU_FUZZ_TARGETS mavlink nmea param_storage tlog imu_csv cal_json link_spec ekf ekf_recovery)
set(one_source_targets ${IMU_FUZZ_TARGETS})
list(REMOVE_ITEM one_source_targets ekf_recovery)
foreach(target ${one_source_targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzzcore)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Known failures, run by scripts/fuzz only when named: set(IMU_FUZZ_KNOWN_FAILING TARGET...) with
# the issue that tracks them, their inputs in known/TARGET/. None now: ekf_recovery's fourteen
# findings (issue #15) meet the bound and are seeds in corpus/ekf/.
set(IMU_FUZZ_KNOWN_FAILING)
# The EKF's recovery after garbage: fuzz_ekf.cpp with the tilt bound after the clean data.
add_executable(fuzz_ekf_recovery fuzz_ekf.cpp)
target_compile_definitions(fuzz_ekf_recovery PRIVATE IMU_FUZZ_EKF_RECOVERY)
target_link_libraries(fuzz_ekf_recovery PRIVATE fuzzcore)
target_link_options(fuzz_ekf_recovery PRIVATE -fsanitize=fuzzer)

# The seed corpora's generator (not a fuzz target): build-fuzz/make_corpus fuzz/corpus
add_executable(make_corpus EXCLUDE_FROM_ALL make_corpus.cpp
  ${IMU_ROOT}/core/log/synthetic_tlog.cpp
  ${IMU_ROOT}/core/hostekf/host_ekf_replay.cpp
  ${IMU_ROOT}/core/sim/gps_fix.cpp
  ${IMU_ROOT}/firmware/port/host/nmea_generator.cpp)
target_link_libraries(make_corpus PRIVATE fuzzcore)
