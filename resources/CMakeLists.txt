# What FieldLab installs besides its two programs: the gallery (also compiled into the binaries;
# the installed copy is for users to open and copy), the freedesktop entry, the icon and the
# AppStream metainfo. The application id is FIELDLAB_APP_ID (top-level CMakeLists.txt).

install(DIRECTORY scenes/ DESTINATION ${FIELDLAB_INSTALL_DATADIR}/scenes FILES_MATCHING PATTERN "*.json")
install(FILES ${FIELDLAB_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${FIELDLAB_APP_ID}.metainfo.xml.in ${FIELDLAB_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${FIELDLAB_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# The icon: the hand-written SVG, and the hicolor PNG sizes drawn from it at build time.
set(icon_svg ${CMAKE_CURRENT_SOURCE_DIR}/icons/${FIELDLAB_APP_ID}.svg)
install(FILES ${icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
add_executable(svg_to_png icons/svg_to_png.cpp)
target_link_libraries(svg_to_png PRIVATE Qt6::Gui Qt6::Svg fieldlab::warnings)
# A build tool, not a program of the package: kept out of build/bin.
set_target_properties(svg_to_png PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(icon_pngs)
foreach(size 48 128 256)
  set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/${FIELDLAB_APP_ID}.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
    COMMAND svg_to_png ${icon_svg} ${png} ${size}
    DEPENDS svg_to_png ${icon_svg}
    COMMENT "Drawing the ${size}x${size} icon"
    VERBATIM)
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  list(APPEND icon_pngs ${png})
endforeach()
add_custom_target(fieldlab_icons ALL DEPENDS ${icon_pngs})
