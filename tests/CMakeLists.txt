# Qt Test suites, run by ctest under the offscreen platform.

# fieldlab_add_qtest(NAME SOURCES... [LIBS ...]): one Qt Test executable, one ctest entry.
function(fieldlab_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test fieldlab::core ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  set_target_properties(${name} PROPERTIES AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name})
  # XDG_CONFIG_HOME: the windows under test remember their settings in the build tree, never in
  # the settings of whoever runs the tests.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/tests/config" TIMEOUT 600)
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

if(FIELDLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
