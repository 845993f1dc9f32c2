cmake_minimum_required(VERSION 3.25)
project(FieldLab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Vector fields and ODE integrators for the classroom")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# OFF: the core alone, without Qt (what the fuzz targets need); the suites and the benchmarks then
# cannot be built.
option(FIELDLAB_BUILD_GUI "Build the window, fieldlab-cli and their Qt libraries" ON)
option(FIELDLAB_BUILD_TESTS "Build the test suites (needs FIELDLAB_BUILD_GUI)" ON)
option(FIELDLAB_BUILD_BENCH "Build the benchmark programs (needs FIELDLAB_BUILD_TESTS)" ON)
option(FIELDLAB_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang++; the fuzz preset)" OFF)
if(NOT FIELDLAB_BUILD_GUI AND FIELDLAB_BUILD_TESTS)
  message(FATAL_ERROR "FIELDLAB_BUILD_TESTS needs FIELDLAB_BUILD_GUI (the suites are Qt Test programs): set both OFF for a core-only build")
endif()

include(cmake/build_options.cmake)

# Installed layout (GNUInstallDirs): bin/fieldlab and bin/fieldlab-cli; the gallery in
# share/fieldlab/scenes; the desktop entry, icons and metainfo under the freedesktop names of
# FIELDLAB_APP_ID; README and licence in share/doc/fieldlab. tests/install holds the list.
include(GNUInstallDirs)
set(FIELDLAB_APP_ID org.fieldlab.FieldLab)
set(FIELDLAB_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/fieldlab)
# The translations (.qm), where they are installed rather than compiled in, go here.
set(FIELDLAB_INSTALL_TRANSLATIONSDIR ${FIELDLAB_INSTALL_DATADIR}/translations)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(muparser REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# GiNaC differentiates typed fields (their exact Jacobians); Debian ships no CMake package for it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GiNaC REQUIRED IMPORTED_TARGET ginac)

add_subdirectory(core)

if(FIELDLAB_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg PrintSupport Concurrent)
  add_subdirectory(ui)
  add_subdirectory(app)
  add_subdirectory(resources)
  # share/doc/fieldlab, the Debian package's name (CMAKE_INSTALL_DOCDIR would say FieldLab).
  install(FILES README.md COPYING DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/fieldlab)
  # The guide and its pictures beside it, where the README's links find them.
  install(FILES docs/guide.md DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/fieldlab/docs)
  install(DIRECTORY docs/screenshots DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/doc/fieldlab/docs
          FILES_MATCHING PATTERN "*.png")
  include(cmake/packaging.cmake)
endif()

if(FIELDLAB_BUILD_TESTS)
  enable_testing()
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_subdirectory(tests)
endif()

if(FIELDLAB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
