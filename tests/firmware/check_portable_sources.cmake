# Fails if a portable firmware header (anything outside port/host/) uses what a bare-metal
# Cortex-M build cannot have: heap, exceptions, RTTI, threads, clocks, streams, OS calls.
file(GLOB_RECURSE sources ${FIRMWARE_DIR}/*.hpp ${FIRMWARE_DIR}/*.cpp ${FIRMWARE_DIR}/*.h)
set(forbidden
  "#include <iostream>" "#include <fstream>" "#include <sstream>" "#include <thread>"
  "#include <chrono>" "#include <mutex>" "#include <vector>" "#include <string>"
  "#include <memory>" "#include <map>" "#include <functional>" "#include <cstdio>"
  "#include <unistd.h>" "malloc(" "free(" "= new " "return new " "operator new" "delete[]" "throw " "try {" "dynamic_cast" "typeid")
set(bad 0)
foreach(source ${sources})
  if(source MATCHES "/port/host/")
    continue()
  endif()
  file(READ ${source} text)
  foreach(pattern ${forbidden})
    string(FIND "${text}" "${pattern}" where)
    if(NOT where EQUAL -1)
      message(SEND_ERROR "${source}: uses '${pattern}' (not allowed outside firmware/port/host/)")
      set(bad 1)
    endif()
  endforeach()
endforeach()
list(LENGTH sources count)
if(bad)
  message(FATAL_ERROR "portable firmware check failed")
endif()
message(STATUS "checked ${count} firmware files")
