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
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${FIELDLAB_CCACHE})
  endif()
endif()
