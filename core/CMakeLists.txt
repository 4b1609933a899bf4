# imucore_headers: the header-only, allocation-free part the firmware compiles too.
add_library(imucore_headers INTERFACE)
target_include_directories(imucore_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucore_headers INTERFACE Eigen3::Eigen)

# imucore: the host-side library (simulator, calibration fits, WMM, logs, links).
add_library(imucore STATIC)
# imufirmware for the firmware's parameter table (firmware/app/param_table.hpp).
target_link_libraries(imucore PUBLIC imucore_headers imufirmware ${GeographicLib_LIBRARIES}
                                     Threads::Threads)
target_include_directories(imucore PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(imucore PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(imucore PUBLIC
  IMU_RESOURCE_BUILD_DIR="${CMAKE_BINARY_DIR}/resources"
  IMU_RESOURCE_SOURCE_DIR="${CMAKE_SOURCE_DIR}/resources"
  IMU_RESOURCE_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/imustation")

# Each room lists its own sources with target_sources(imucore PRIVATE ...).
foreach(room math estimation sim calibration geo protocol log link vehicle hostekf io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()

# A static library needs at least one source file.
target_sources(imucore PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/version.cpp)
