# The Debian package built from this tree (cpack into a temporary folder, a few seconds): its file
# list, Depends, and the unpacked programs finding their model and imu-sitl. Needs the programs and
# imu_package_files built (scripts/test builds everything first).
if(TARGET imustation AND TARGET imustation-cli AND TARGET imu-sitl)
  add_test(NAME PackageDeb.FilesAndUnpackedRun
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-package ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(PackageDeb.FilesAndUnpackedRun PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
