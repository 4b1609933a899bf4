# imustation: the Qt ground station (widgets in ui/, library imuui).
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_executable(imustation main.cpp bench.cpp)
target_link_libraries(imustation PRIVATE imuui Qt6::Widgets)
install(TARGETS imustation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
