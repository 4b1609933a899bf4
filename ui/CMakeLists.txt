# imuui: the Qt widgets of the ground station. Qt3D is used by attitude_view_3d.cpp only.
if(NOT IMU_BUILD_GUI)
  return()
endif()

set(CMAKE_AUTOMOC ON)
find_package(Qt6 REQUIRED COMPONENTS
  Widgets Gui PrintSupport 3DCore 3DRender 3DExtras 3DInput 3DLogic Test)
# Debian ships QCustomPlot twice: the "QCustomPlot" config is the Qt5 build (libQCustomPlot.so,
# links Qt5::Widgets); the Qt6 build has its own config and target.
find_package(QCustomPlotQt6 REQUIRED)

add_library(imuui STATIC
  artificial_horizon.cpp
  attitude_freshness.cpp
  attitude_panel.cpp
  attitude_view_3d.cpp
  scene_mesh.cpp
  connection_toolbar.cpp
  gps_panel.cpp
  heading_indicator.cpp
  link_state_view.cpp
  link_status_bar.cpp
  live_label.cpp
  main_window.cpp
  message_inspector.cpp
  parameter_editor.cpp
  plot_panel.cpp
  screenshot.cpp
  sitl_launcher.cpp)
# The guided magnetometer calibration wizard (issue 6).
target_sources(imuui PRIVATE
  calibration_wizard.cpp calibration_wizard_collect.cpp calibration_wizard_prepare.cpp
  calibration_wizard_result.cpp calibration_wizard_transport.cpp calibration_wizard_verify.cpp
  calibration_wizard_widgets.cpp calibration_wizard_write.cpp)
# Logs (issue 7): recording every connection, replay of a .tlog, export.
target_sources(imuui PRIVATE
  export_dialog.cpp log_settings.cpp recording_controller.cpp replay_panel.cpp)
# Connection states and MAVLink forwarding (issue 14).
target_sources(imuui PRIVATE forward_dialog.cpp)
# SIGTERM/SIGINT/SIGHUP end the window as closing it does (issue 15).
target_sources(imuui PRIVATE termination_signals.cpp)
# Host EKF beside the firmware's (issue 7).
target_sources(imuui PRIVATE host_ekf_panel.cpp)
target_include_directories(imuui PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(imuui PUBLIC QCUSTOMPLOT_USE_LIBRARY)
target_link_libraries(imuui
  PUBLIC imucore Qt6::Widgets Qt6::Gui QCustomPlotQt6::QCustomPlotQt6
  PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic)
