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

# fieldlab_add_qtest(NAME SOURCES... [LIBS ...]): one Qt Test executable, one ctest entry labelled
# with its folder (core, cli, scene, particles, ui, analysis, ...: `ctest -L ui`).
function(fieldlab_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  fieldlab_test_usage(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  set_target_properties(${name} PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(FIELDLAB_TEST_PCH)
    fieldlab_test_pch_name(pch "${ARG_LIBS}")
    if(NOT TARGET ${pch})
      message(FATAL_ERROR "${name}: no precompiled header for the suites that link '${ARG_LIBS}': add fieldlab_add_test_pch(${ARG_LIBS}) in tests/CMakeLists.txt")
    endif()
    target_precompile_headers(${name} REUSE_FROM ${pch})
    # AUTOMOC's file is empty for most suites: loading the header (several hundred MB with the
    # debug information) would cost it more than it saves.
    set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
                                PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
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

# fieldlab-cli draws its pictures with fieldlab_render (QtGui) and links no Qt Widgets.
add_test(NAME cli_has_no_widgets
         COMMAND ${CMAKE_COMMAND} -DEXECUTABLE=$<TARGET_FILE:fieldlab-cli>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_has_no_widgets.cmake)
set_tests_properties(cli_has_no_widgets PROPERTIES LABELS cli)

if(FIELDLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
