# What `cmake --install` puts where, and the Debian package (`./scripts/package` runs
# `cpack -G DEB`): the three programs, the magnetic model (found relative to the programs, see
# core/geo/wmm.cpp), man pages rendered from the programs' --help, desktop entry, icons, AppStream
# metainfo, udev rule examples and the Debian docs. Included after the rooms so their targets exist.

set(IMU_PACKAGING_SOURCE ${CMAKE_SOURCE_DIR}/resources)
set(IMU_PACKAGING_BINARY ${CMAKE_BINARY_DIR}/packaging)
set(IMU_PACKAGE_MAINTAINER
    "Imustation maintainers <maintainers@users.noreply.imustation.example>")

# Installing (and so cpack) never starts a build: scripts/package builds first, and the package
# test runs cpack on the tree ctest was given.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# The changelog and the metainfo name the version: they must agree with project().
file(STRINGS ${IMU_PACKAGING_SOURCE}/packaging/changelog _changelog_top LIMIT_COUNT 1)
file(READ ${IMU_PACKAGING_SOURCE}/desktop/imustation.metainfo.xml _metainfo)
if(NOT _changelog_top MATCHES "^imustation \\(${PROJECT_VERSION}\\) ")
  message(FATAL_ERROR "resources/packaging/changelog starts with '${_changelog_top}', "
                      "not version ${PROJECT_VERSION}: add an entry for it")
endif()
if(NOT _metainfo MATCHES "<release version=\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "resources/desktop/imustation.metainfo.xml has no <release> for version "
                      "${PROJECT_VERSION}")
endif()

# Programs and their man pages (gzip -9n, as Debian installs them).
set(_man_pages)
foreach(program imustation imustation-cli imu-sitl)
  if(NOT TARGET ${program})
    continue()
  endif()
  install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(_page ${IMU_PACKAGING_BINARY}/man/${program}.1)
  add_custom_command(
    OUTPUT ${_page} ${_page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${IMU_PACKAGING_BINARY}/man
    COMMAND ${IMU_PACKAGING_SOURCE}/man/render-man-page $<TARGET_FILE:${program}>
            ${IMU_PACKAGING_SOURCE}/man/${program}.1.in ${_page} ${PROJECT_VERSION}
    DEPENDS ${program} ${IMU_PACKAGING_SOURCE}/man/${program}.1.in
            ${IMU_PACKAGING_SOURCE}/man/render-man-page ${IMU_PACKAGING_SOURCE}/man/help2roff.awk
    COMMENT "Rendering the man page of ${program}"
    VERBATIM)
  list(APPEND _man_pages ${_page}.gz)
  install(FILES ${_page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endforeach()

# The magnetic model: the files resources/CMakeLists.txt copies into the build tree.
install(FILES ${IMU_MAGNETIC_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/imustation/magnetic)

# Desktop integration.
install(FILES ${IMU_PACKAGING_SOURCE}/desktop/imustation.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${IMU_PACKAGING_SOURCE}/desktop/imustation.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${IMU_PACKAGING_SOURCE}/icons/imustation.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 48 128 256)
  install(FILES ${IMU_PACKAGING_SOURCE}/icons/imustation-${size}.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME imustation.png)
endforeach()

# Documentation: README, the Debian copyright and changelog, the udev rule examples (whatever
# resources/udev/ holds; the glob is checked again at every build). The package is native (its
# version has no Debian revision), so lintian wants the Debian changelog as changelog.gz.
set(_changelog ${IMU_PACKAGING_BINARY}/changelog.gz)
add_custom_command(
  OUTPUT ${_changelog}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${IMU_PACKAGING_BINARY}
  COMMAND ${CMAKE_COMMAND} -E copy ${IMU_PACKAGING_SOURCE}/packaging/changelog
          ${IMU_PACKAGING_BINARY}/changelog
  COMMAND gzip -9nf ${IMU_PACKAGING_BINARY}/changelog
  DEPENDS ${IMU_PACKAGING_SOURCE}/packaging/changelog
  VERBATIM)
add_custom_target(imu_package_files ALL DEPENDS ${_man_pages} ${_changelog})
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${IMU_PACKAGING_SOURCE}/packaging/copyright
              ${_changelog}
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
file(GLOB _udev_examples CONFIGURE_DEPENDS ${IMU_PACKAGING_SOURCE}/udev/*)
if(_udev_examples)
  install(FILES ${_udev_examples} DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
endif()

# The package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME imustation)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT ${IMU_PACKAGE_MAINTAINER})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ground station for a GY-85 attitude sensor over MAVLink")
# Debian wants extended description lines under 80 characters; "." separates paragraphs.
set(CPACK_PACKAGE_DESCRIPTION
    "Desktop ground station and firmware simulator for a low-cost attitude
sensor: a GY-85 board (gyro, accelerometer, magnetometer) and a u-blox GPS
on a microcontroller running a 10-state extended Kalman filter at 100 Hz,
streaming MAVLink v2.
.
imustation shows the board in 3D, an artificial horizon, GPS, sensor
plots, messages and parameters, and guides the magnetometer calibration.
imustation-cli does the same from scripts: link statistics, recording,
export, EKF replay, simulation and calibration. imu-sitl runs the
firmware on a simulated board (imustation --demo starts it).")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER ${IMU_PACKAGE_MAINTAINER})
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
