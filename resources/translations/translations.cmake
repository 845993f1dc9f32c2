# The window's translations, included by ui/widgets/CMakeLists.txt: each .ts compiled to a .qm by
# lrelease (Debian's qt6-l10n-tools; Qt6LinguistTools' CMake files come only with qt6-tools-dev,
# which drags Designer and Qt Quick in) and compiled into fieldlab_widgets as ":/i18n/<name>.qm".
# The build only reads the .ts files: scripts/update-translations.sh refreshes them with lupdate.
find_program(FIELDLAB_LRELEASE lrelease HINTS "${QT6_INSTALL_PREFIX}/${QT6_INSTALL_BINS}" /usr/lib/qt6/bin
             NO_DEFAULT_PATH REQUIRED)
find_program(FIELDLAB_LUPDATE lupdate HINTS "${QT6_INSTALL_PREFIX}/${QT6_INSTALL_BINS}" /usr/lib/qt6/bin
             NO_DEFAULT_PATH REQUIRED)

set(FIELDLAB_TS_FILES
  ${PROJECT_SOURCE_DIR}/resources/translations/fieldlab_fr.ts
  ${PROJECT_SOURCE_DIR}/resources/translations/fieldlab_en.ts)
set(fieldlab_qm_files "")
foreach(ts IN LISTS FIELDLAB_TS_FILES)
  get_filename_component(name "${ts}" NAME_WE)
  set(qm "${CMAKE_CURRENT_BINARY_DIR}/i18n/${name}.qm")
  add_custom_command(OUTPUT "${qm}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/i18n"
    COMMAND ${FIELDLAB_LRELEASE} -silent "${ts}" -qm "${qm}"
    DEPENDS "${ts}"
    COMMENT "lrelease ${name}.ts"
    VERBATIM)
  list(APPEND fieldlab_qm_files "${qm}")
endforeach()
qt_add_resources(fieldlab_widgets translations
  PREFIX "/i18n"
  BASE "${CMAKE_CURRENT_BINARY_DIR}/i18n"
  FILES ${fieldlab_qm_files})
