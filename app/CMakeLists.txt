# imustation-cli: one file per sub-command (cmd_*.cpp), each registers itself with the dispatcher.
file(GLOB IMU_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(imustation-cli ${IMU_CLI_SOURCES})
target_link_libraries(imustation-cli PRIVATE imucore nlohmann_json::nlohmann_json)
target_include_directories(imustation-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt AND IMU_BUILD_GUI)
  add_subdirectory(gui)
endif()
