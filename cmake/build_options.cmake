# How FieldLab's own targets are compiled and linked: the warnings (a target links
# fieldlab::warnings, so that nothing else is compiled with them), lld when the toolchain has it,
# and ccache when it is installed.

add_library(fieldlab_warnings INTERFACE)
add_library(fieldlab::warnings ALIAS fieldlab_warnings)
target_compile_options(fieldlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# lld links the suites about four times faster than ld.bfd (each one carries the static libraries'
# debug information: about 140 MB).
option(FIELDLAB_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(FIELDLAB_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld FIELDLAB_HAVE_LLD)
  if(FIELDLAB_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# ccache, unless a launcher is given: a second build of the same sources (the next ./test.sh, a
# fresh clone) takes the objects from its cache. The suites' precompiled headers need the
# pch_defines and time_macros sloppiness to be cached at all.
option(FIELDLAB_USE_CCACHE "Compile through ccache when it is installed" ON)
if(FIELDLAB_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(FIELDLAB_CCACHE ccache)
  if(FIELDLAB_CCACHE)
    # ccache fails the compile when it cannot write its cache: use it only where it can.
    execute_process(COMMAND ${FIELDLAB_CCACHE} --get-config cache_dir
                    OUTPUT_VARIABLE ccache_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE ccache_status)
    set(ccache_writable FALSE)
    if(ccache_status EQUAL 0 AND NOT ccache_dir STREQUAL "")
      execute_process(COMMAND ${CMAKE_COMMAND} -E make_directory ${ccache_dir} RESULT_VARIABLE mkdir_status
                      ERROR_QUIET)
      execute_process(COMMAND ${CMAKE_COMMAND} -E touch ${ccache_dir}/.fieldlab-writable RESULT_VARIABLE touch_status
                      ERROR_QUIET)
      if(mkdir_status EQUAL 0 AND touch_status EQUAL 0)
        set(ccache_writable TRUE)
        file(REMOVE ${ccache_dir}/.fieldlab-writable)
      endif()
    endif()
    if(ccache_writable)
      set(CMAKE_CXX_COMPILER_LAUNCHER
          ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
          ${FIELDLAB_CCACHE})
    else()
      message(STATUS "ccache not used: its cache directory '${ccache_dir}' cannot be written")
    endif()
  endif()
endif()
