add_executable(fieldlab main.cpp)
target_link_libraries(fieldlab PRIVATE fieldlab_widgets fieldlab::warnings)
target_compile_definitions(fieldlab PRIVATE FIELDLAB_VERSION="${PROJECT_VERSION}")
# The window's icon, the same SVG as the installed one.
qt_add_resources(fieldlab icon
  PREFIX "/icons"
  BASE ${PROJECT_SOURCE_DIR}/resources/icons
  FILES ${PROJECT_SOURCE_DIR}/resources/icons/${FIELDLAB_APP_ID}.svg)
target_compile_definitions(fieldlab PRIVATE FIELDLAB_APP_ID="${FIELDLAB_APP_ID}")
install(TARGETS fieldlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
