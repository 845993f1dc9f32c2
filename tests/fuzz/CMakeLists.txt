# libFuzzer targets (the `fuzz` preset: clang++, -fsanitize=fuzzer-no-link,address,undefined on
# everything, -fsanitize=fuzzer on these). ./test.sh runs each for a minute on a copy of its corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIELDLAB_BUILD_FUZZERS needs clang++ (libFuzzer): use the 'fuzz' preset")
endif()

function(fieldlab_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fieldlab::core fieldlab::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

fieldlab_add_fuzzer(fuzz_expression fuzz_expression.cpp)
fieldlab_add_fuzzer(fuzz_scene fuzz_scene.cpp)
fieldlab_add_fuzzer(fuzz_xpp fuzz_xpp.cpp)
# The CLI's parsers without the commands that draw (no Qt): arguments and problem options only.
fieldlab_add_fuzzer(fuzz_cli_arguments fuzz_cli_arguments.cpp
                    ${PROJECT_SOURCE_DIR}/app/cli/arguments.cpp
                    ${PROJECT_SOURCE_DIR}/app/cli/problem_options.cpp)
target_include_directories(fuzz_cli_arguments PRIVATE ${PROJECT_SOURCE_DIR}/app/cli)
