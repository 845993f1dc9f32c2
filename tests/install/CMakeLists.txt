# `cmake --install` into a temporary prefix gives exactly the expected files, and the installed
# programs run. No network, no root: the prefix is in the build tree.
add_test(NAME install_tree
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
                 -DSCENES_DIR=${PROJECT_SOURCE_DIR}/resources/scenes
                 -DSCREENSHOTS_DIR=${PROJECT_SOURCE_DIR}/docs/screenshots
                 -DAPP_ID=${FIELDLAB_APP_ID}
                 -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install_tree PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
