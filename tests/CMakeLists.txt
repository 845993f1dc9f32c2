# Qt Test suites, run by ctest under the offscreen platform.

# Every suite compiles against one of a few precompiled headers (Qt Test, Eigen, the standard
# library and, for the suites of the window, Qt Widgets): parsing them once per kind of suite instead
# of once per suite saves about half of a suite's compile time. GCC uses a precompiled header only
# where every macro it depends on is defined the same way, so the suites do not take Qt Test's
# per-directory QT_TESTCASE_BUILDDIR/SOURCEDIR (only QFINDTESTDATA reads them; no suite does) but
# one pair for all; what a suite links chooses its kind.
option(FIELDLAB_TEST_PCH "Compile the test suites against shared precompiled headers" ON)
set(FIELDLAB_TEST_DEFINITIONS QT_TESTLIB_LIB QT_TESTCASE_BUILDDIR="${CMAKE_CURRENT_BINARY_DIR}"
    QT_TESTCASE_SOURCEDIR="${CMAKE_CURRENT_SOURCE_DIR}")

# fieldlab_test_usage(TARGET): Qt Test and the core as the suites use them (see above).
function(fieldlab_test_usage target)
  target_link_libraries(${target} PRIVATE Qt6::Core $<LINK_ONLY:Qt6::Test> fieldlab::core fieldlab::warnings)
  target_include_directories(${target} SYSTEM PRIVATE $<TARGET_PROPERTY:Qt6::Test,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(${target} PRIVATE ${FIELDLAB_TEST_DEFINITIONS})
endfunction()

# The precompiled header of the suites that link LIBS (a list; empty for the core's suites).
function(fieldlab_test_pch_name out libs)
  string(MAKE_C_IDENTIFIER "fieldlab_test_pch_${libs}" name)
  set(${out} ${name} PARENT_SCOPE)
endfunction()

function(fieldlab_add_test_pch)
  fieldlab_test_pch_name(name "${ARGN}")
  add_library(${name} OBJECT ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support/precompiled.cpp)
  fieldlab_test_usage(${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  set(headers <QTest> <QSignalSpy> <QTemporaryDir> <QFile> <QDir> <QProcess> <QRegularExpression>
      <QJsonDocument> <QJsonObject> <QJsonArray> <Eigen/Dense> <Eigen/Sparse>
      <algorithm> <cmath> <cstdint> <cstdio> <functional> <limits> <map> <memory> <numbers>
      <optional> <string> <vector>)
  if(ARGN)
    list(APPEND headers <QtGui>)
  endif()
  if(fieldlab_widgets IN_LIST ARGN)
    list(APPEND headers <QtWidgets>)
  endif()
  target_precompile_headers(${name} PRIVATE ${headers})
endfunction()

if(FIELDLAB_TEST_PCH)
  fieldlab_add_test_pch()
  fieldlab_add_test_pch(Qt6::Gui)
  fieldlab_add_test_pch(fieldlab_render)
  fieldlab_add_test_pch(fieldlab_widgets)
  fieldlab_add_test_pch(fieldlab_cli_lib)
endif()

# The suites' executables are linked without the static libraries' debugging information (-g still
# compiles it into the objects): with it each suite of the window weighs about 190 MB, the build
# directory 19 GB, and the link takes 1.3 s; without it 4.5 MB and 0.3 s. A failing suite is debugged
# by configuring with FIELDLAB_TEST_DEBUG_INFO=ON; the sanitize preset turns it on, its reports
# naming file and line.
option(FIELDLAB_TEST_DEBUG_INFO "Keep the debugging information in the test suites' executables" OFF)

# fieldlab_add_qtest(NAME SOURCES... [LIBS ...]): one Qt Test executable, one ctest entry labelled
# with its folder (core, cli, scene, particles, ui, analysis, ...: `ctest -L ui`).
function(fieldlab_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  fieldlab_test_usage(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT FIELDLAB_TEST_DEBUG_INFO)
    target_link_options(${name} PRIVATE -Wl,--strip-debug)
  endif()
  # moc for the suite's own Q_OBJECT class, which its source includes as "<stem>.moc". Not AUTOMOC:
  # it hands moc every include directory, and moc then reads Qt Test and Eigen through before it
  # reaches the class (about 1 s a suite; 0.02 s without them, for the same output, the class and
  # its macros being in the suite's own file).
  set(moc_dir ${CMAKE_CURRENT_BINARY_DIR}/${name}_moc)
  file(MAKE_DIRECTORY ${moc_dir})
  target_include_directories(${name} PRIVATE ${moc_dir})
  foreach(source IN LISTS ARG_SOURCES)
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE path)
    file(STRINGS ${path} declares REGEX "Q_OBJECT")
    if(declares)
      cmake_path(GET path STEM stem)
      add_custom_command(OUTPUT ${moc_dir}/${stem}.moc
                         COMMAND Qt6::moc ${path} -o ${moc_dir}/${stem}.moc
                         DEPENDS ${path} Qt6::moc COMMENT "moc ${stem}.cpp" VERBATIM)
      target_sources(${name} PRIVATE ${moc_dir}/${stem}.moc)
      set_property(SOURCE ${path} APPEND PROPERTY OBJECT_DEPENDS ${moc_dir}/${stem}.moc)
    endif()
  endforeach()
  if(FIELDLAB_TEST_PCH)
    fieldlab_test_pch_name(pch "${ARG_LIBS}")
    if(NOT TARGET ${pch})
      message(FATAL_ERROR "${name}: no precompiled header for the suites that link '${ARG_LIBS}': add fieldlab_add_test_pch(${ARG_LIBS}) in tests/CMakeLists.txt")
    endif()
    target_precompile_headers(${name} REUSE_FROM ${pch})
  endif()
  add_test(NAME ${name} COMMAND ${name})
  cmake_path(GET CMAKE_CURRENT_SOURCE_DIR FILENAME folder)
  # XDG_CONFIG_HOME: the windows under test remember their settings in the build tree, never in
  # the settings of whoever runs the tests.
  set_tests_properties(${name} PROPERTIES LABELS ${folder} TIMEOUT 600
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/tests/config")
endfunction()

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(scene)
add_subdirectory(particles)
add_subdirectory(precision)
add_subdirectory(stability)
add_subdirectory(analysis)
add_subdirectory(ui)
add_subdirectory(soak)
add_subdirectory(install)
add_subdirectory(docs)

# The core never includes a Qt header (DEVELOPERS.md: "No Qt" in core/).
add_test(NAME core_has_no_qt
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_has_no_qt.cmake)
# Each core library includes only its own headers and those of the libraries it links.
get_property(core_layers GLOBAL PROPERTY FIELDLAB_CORE_LAYERS)
string(REPLACE ";" "|" core_layers "${core_layers}")
add_test(NAME core_layers
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core "-DLAYERS=${core_layers}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.cmake)
set_tests_properties(core_has_no_qt core_layers PROPERTIES LABELS core)

# fieldlab-cli draws its pictures with fieldlab_render (QtGui) and links no Qt Widgets.
add_test(NAME cli_has_no_widgets
         COMMAND ${CMAKE_COMMAND} -DEXECUTABLE=$<TARGET_FILE:fieldlab-cli>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_has_no_widgets.cmake)
set_tests_properties(cli_has_no_widgets PROPERTIES LABELS cli)

if(FIELDLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
