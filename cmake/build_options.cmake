# How FieldLab's own targets are compiled and linked: the warnings (a target links
# fieldlab::warnings, so that nothing else is compiled with them), lld when the toolchain has it,
# and ccache when it is installed.

add_library(fieldlab_warnings INTERFACE)
add_library(fieldlab::warnings ALIAS fieldlab_warnings)
target_compile_options(fieldlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# lld links about four times faster than ld.bfd what carries the static libraries' debugging
# information (the programs, the benchmarks, the sanitize build's suites: 100–190 MB each).
option(FIELDLAB_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(FIELDLAB_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld FIELDLAB_HAVE_LLD)
  if(FIELDLAB_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()

# ccache, unless a launcher is given: a second build of the same sources in the same directory
# (the next ./test.sh) takes the objects from its cache. A clone elsewhere misses: the commands
# name absolute paths and the suites embed their source directory. The suites' precompiled
# headers need the pch_defines and time_macros sloppiness to be cached at all.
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

# Unity builds of the libraries: each compiles its sources in batches of up to eight, so that Eigen,
# Qt and the standard library are parsed once a batch instead of once a file (measured cold, without
# ccache, on 2 cores: the core 205 → 121 processor-seconds, fieldlab_widgets 415 → 223). A source
# with its own COMPILE_OPTIONS stays alone (CMake's rule); one whose file-local types would clash
# sets SKIP_UNITY_BUILD_INCLUSION. OFF compiles file by file, as one edits and debugs.
option(FIELDLAB_UNITY_BUILD "Compile FieldLab's libraries as unity builds" ON)
# fieldlab_unity_build(TARGET...): a unity build of each target when FIELDLAB_UNITY_BUILD is on.
function(fieldlab_unity_build)
  if(FIELDLAB_UNITY_BUILD)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
