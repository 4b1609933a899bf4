# Runtime data. Copied into the build tree (build/resources/...) so binaries in build/ find it, and
# installed to <prefix>/share/imustation/... by cmake/packaging.cmake (see core/geo/wmm.cpp for the
# search order).
set(IMU_MAGNETIC_FILES wmm2025.wmm wmm2025.wmm.cof)
foreach(file ${IMU_MAGNETIC_FILES})
  configure_file(magnetic/${file} ${CMAKE_BINARY_DIR}/resources/magnetic/${file} COPYONLY)
endforeach()
list(TRANSFORM IMU_MAGNETIC_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/magnetic/)
set(IMU_MAGNETIC_FILES ${IMU_MAGNETIC_FILES} PARENT_SCOPE)
