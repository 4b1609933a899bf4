# After each MCU link: prints flash and RAM use and fails when they exceed the part, or when
# anything the firmware must not contain was linked: the heap (malloc family), the printf family,
# the C++ exception runtime or operator new; with -DNO_DOUBLE=TRUE also soft double precision
# (the simulated sensors of the QEMU image compute in double, the STM32 image must not).
execute_process(COMMAND ${SIZE} -A ${ELF} OUTPUT_VARIABLE table RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SIZE} failed on ${ELF}")
endif()
set(flash 0)
set(ram_static 0)
set(stack 0)
string(REPLACE "\n" ";" lines "${table}")
foreach(line ${lines})
  if(line MATCHES "^(\\.[A-Za-z_.]+) +([0-9]+) +([0-9]+)")
    set(name ${CMAKE_MATCH_1})
    set(bytes ${CMAKE_MATCH_2})
    if(name MATCHES "^\\.(isr_vector|text|ARM\\.exidx|init_array|data)$")
      math(EXPR flash "${flash} + ${bytes}")
    endif()
    if(name MATCHES "^\\.(data|bss|noinit)$")
      math(EXPR ram_static "${ram_static} + ${bytes}")
    endif()
    if(name STREQUAL ".stack")
      set(stack ${bytes})
    endif()
  endif()
endforeach()
math(EXPR ram "${ram_static} + ${stack}")
math(EXPR flash_pct "${flash} * 100 / ${FLASH_LIMIT}")
math(EXPR ram_pct "${ram} * 100 / ${RAM_LIMIT}")
get_filename_component(image ${ELF} NAME_WE)
message(STATUS "${image} (${PART}): flash ${flash} / ${FLASH_LIMIT} B (${flash_pct} %), "
               "RAM ${ram} / ${RAM_LIMIT} B (${ram_pct} %: ${ram_static} static + ${stack} stack)")
if(flash GREATER FLASH_LIMIT OR ram GREATER RAM_LIMIT)
  message(FATAL_ERROR "${image} does not fit ${PART}")
endif()

# Symbols that must not be in the image.
execute_process(COMMAND ${NM} --defined-only ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
set(forbidden
  malloc _malloc_r free _free_r calloc _calloc_r realloc _realloc_r memalign _memalign_r
  printf _printf_r sprintf _sprintf_r snprintf _snprintf_r vsnprintf _vsnprintf_r vfprintf
  _vfprintf_r fprintf _fprintf_r _svfprintf_r _vfiprintf_r iprintf puts _puts_r fputs _fputs_r
  __cxa_throw __cxa_allocate_exception __cxa_begin_catch __gxx_personality_v0
  _Unwind_RaiseException _Unwind_Resume __aeabi_unwind_cpp_pr0 _Znwj _Znaj _ZdlPv _ZdaPv)
if(NO_DOUBLE)
  list(APPEND forbidden __aeabi_dadd __aeabi_dsub __aeabi_dmul __aeabi_ddiv __aeabi_f2d __aeabi_d2f
       __aeabi_i2d __aeabi_ui2d __aeabi_l2d __aeabi_ul2d __aeabi_d2iz __aeabi_d2uiz __aeabi_d2lz
       __aeabi_d2ulz __aeabi_dcmpeq __aeabi_dcmplt __aeabi_dcmpgt)
endif()
set(found "")
foreach(sym ${forbidden})
  if(symbols MATCHES "[ \t][TtWwDd] ${sym}\n")
    list(APPEND found ${sym})
  endif()
endforeach()
# And in the link map: no archive member from newlib's allocator, stdio or libsupc++'s EH.
file(READ ${MAP} map)
string(REGEX MATCHALL "lib[a-z_]+\\.a\\([^)]*(malloc|mallocr|printf|vfprintf|eh_[a-z_]+|unwind)[^)]*\\)" members "${map}")
list(REMOVE_DUPLICATES members)
if(found OR members)
  message(FATAL_ERROR "${image} links what the firmware must not use: ${found} ${members}")
endif()
message(STATUS "${image}: no heap, printf or exception runtime linked")
