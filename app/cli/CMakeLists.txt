# fieldlab-cli: the headless front end (solve, check, render, methods, presets, demo).
add_library(fieldlab_cli_lib STATIC
  arguments.cpp
  problem_options.cpp
  solve_command.cpp
  catalog_commands.cpp
  demo_command.cpp
  render_command.cpp
  bench_command.cpp
  offscreen_application.cpp
  analyze_command.cpp
  xpp_commands.cpp
  cli.cpp
  terminal_text.cpp
)
target_include_directories(fieldlab_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fieldlab_cli_lib PRIVATE FIELDLAB_VERSION="${PROJECT_VERSION}")
# QtGui only (fieldlab_render draws every picture, bench --plot's too): no Qt Widgets, which
# tests/check_cli_has_no_widgets.cmake checks on the executable.
target_link_libraries(fieldlab_cli_lib PUBLIC fieldlab::core fieldlab_render PRIVATE nlohmann_json::nlohmann_json fieldlab::warnings)
fieldlab_unity_build(fieldlab_cli_lib)

add_executable(fieldlab-cli main.cpp)
target_link_libraries(fieldlab-cli PRIVATE fieldlab_cli_lib fieldlab::warnings)
install(TARGETS fieldlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
