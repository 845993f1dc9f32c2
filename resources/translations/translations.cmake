# The window's translations, included by ui/widgets/CMakeLists.txt: each .ts compiled to a .qm by
# lrelease and compiled into fieldlab_widgets as ":/i18n/<name>.qm". The build only reads the .ts
# files: scripts/update-translations.sh refreshes them with lupdate.
# lrelease and lupdate are Qt's targets where Qt6LinguistTools is installed (qt6-tools-dev, which
# drags Designer and Qt Quick in); otherwise they are found in the directory Qt itself names for
# its tools (qtpaths --query QT_INSTALL_BINS; Debian's qt6-l10n-tools puts them there).
# fieldlab_imported_location(OUT TARGET): the file of an imported executable (its first configuration).
function(fieldlab_imported_location out target)
  get_target_property(configs ${target} IMPORTED_CONFIGURATIONS)
  list(GET configs 0 config)
  get_target_property(location ${target} IMPORTED_LOCATION_${config})
  set(${out} ${location} PARENT_SCOPE)
endfunction()

find_package(Qt6 QUIET COMPONENTS LinguistTools)
if(TARGET Qt6::lrelease AND TARGET Qt6::lupdate)
  fieldlab_imported_location(lrelease Qt6::lrelease)
  fieldlab_imported_location(lupdate Qt6::lupdate)
  set(FIELDLAB_LRELEASE ${lrelease} CACHE FILEPATH "Qt's lrelease" FORCE)
  set(FIELDLAB_LUPDATE ${lupdate} CACHE FILEPATH "Qt's lupdate" FORCE)
else()
  fieldlab_imported_location(qtpaths Qt6::qtpaths)
  execute_process(COMMAND ${qtpaths} --query QT_INSTALL_BINS
                  OUTPUT_VARIABLE qt_bins OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE qtpaths_status)
  if(NOT qtpaths_status EQUAL 0 OR qt_bins STREQUAL "")
    message(FATAL_ERROR "Qt's tool directory is unknown: ${qtpaths} --query QT_INSTALL_BINS failed")
  endif()
  find_program(FIELDLAB_LRELEASE lrelease HINTS ${qt_bins} NO_DEFAULT_PATH REQUIRED)
  find_program(FIELDLAB_LUPDATE lupdate HINTS ${qt_bins} NO_DEFAULT_PATH REQUIRED)
endif()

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
