add_executable(fieldlab main.cpp)
target_link_libraries(fieldlab PRIVATE fieldlab_widgets)
target_compile_definitions(fieldlab PRIVATE FIELDLAB_VERSION="${PROJECT_VERSION}")
