# cmake -DBUILD_DIR=… -DPREFIX=… -DSCENES_DIR=… -DSCREENSHOTS_DIR=… -DAPP_ID=… -DVERSION=… -P check_install.cmake
# Installs the build into PREFIX (emptied first) and checks the tree file by file.

function(fail message)
  message(SEND_ERROR "${message}")
endfunction()

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE error)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status}): ${error}")
endif()

# The exact tree: nothing missing, nothing more.
file(GLOB scenes RELATIVE ${SCENES_DIR} ${SCENES_DIR}/*.json)
list(LENGTH scenes scene_count)
if(scene_count LESS 23)
  fail("expected at least the 23 gallery scenes in ${SCENES_DIR}, found ${scene_count}")
endif()
set(expected
  bin/fieldlab
  bin/fieldlab-cli
  share/applications/${APP_ID}.desktop
  share/doc/fieldlab/COPYING
  share/doc/fieldlab/README.md
  share/doc/fieldlab/docs/guide.md
  share/icons/hicolor/128x128/apps/${APP_ID}.png
  share/icons/hicolor/256x256/apps/${APP_ID}.png
  share/icons/hicolor/48x48/apps/${APP_ID}.png
  share/icons/hicolor/scalable/apps/${APP_ID}.svg
  share/metainfo/${APP_ID}.metainfo.xml)
foreach(scene IN LISTS scenes)
  list(APPEND expected share/fieldlab/scenes/${scene})
endforeach()
file(GLOB screenshots RELATIVE ${SCREENSHOTS_DIR} ${SCREENSHOTS_DIR}/*.png)
foreach(picture IN LISTS screenshots)
  list(APPEND expected share/doc/fieldlab/docs/screenshots/${picture})
endforeach()
list(SORT expected)
file(GLOB_RECURSE installed RELATIVE ${PREFIX} ${PREFIX}/*)
list(SORT installed)
if(NOT installed STREQUAL expected)
  set(missing ${expected})
  list(REMOVE_ITEM missing ${installed})
  set(extra ${installed})
  list(REMOVE_ITEM extra ${expected})
  fail("installed tree differs: missing [${missing}], unexpected [${extra}]")
endif()

# The gallery byte for byte.
foreach(scene IN LISTS scenes)
  file(SHA256 ${SCENES_DIR}/${scene} want)
  if(EXISTS ${PREFIX}/share/fieldlab/scenes/${scene})
    file(SHA256 ${PREFIX}/share/fieldlab/scenes/${scene} got)
    if(NOT got STREQUAL want)
      fail("share/fieldlab/scenes/${scene} differs from resources/scenes/${scene}")
    endif()
  endif()
endforeach()

# The desktop entry starts fieldlab and names the icon by the application id.
file(STRINGS ${PREFIX}/share/applications/${APP_ID}.desktop desktop)
foreach(line "Exec=fieldlab %f" "Icon=${APP_ID}" "Categories=Education;Science;Math;" "Type=Application")
  list(FIND desktop "${line}" at)
  if(at EQUAL -1)
    fail("${APP_ID}.desktop has no line '${line}'")
  endif()
endforeach()

# The metainfo names the same id, launches the desktop entry and gives this version.
file(READ ${PREFIX}/share/metainfo/${APP_ID}.metainfo.xml metainfo)
foreach(text "<id>${APP_ID}</id>" "<launchable type=\"desktop-id\">${APP_ID}.desktop</launchable>"
             "<release version=\"${VERSION}\"")
  string(FIND "${metainfo}" "${text}" at)
  if(at EQUAL -1)
    fail("${APP_ID}.metainfo.xml does not contain '${text}'")
  endif()
endforeach()

# Each PNG is a PNG of its size (the IHDR's width and height, big-endian, at bytes 16 to 23).
foreach(size 48 128 256)
  set(png ${PREFIX}/share/icons/hicolor/${size}x${size}/apps/${APP_ID}.png)
  if(EXISTS ${png})
    file(READ ${png} header LIMIT 24 HEX)
    math(EXPR hex_size "${size}" OUTPUT_FORMAT HEXADECIMAL)
    string(SUBSTRING "${hex_size}" 2 -1 digits)
    string(LENGTH "${digits}" n)
    math(EXPR pad "8 - ${n}")
    string(REPEAT "0" ${pad} zeros)
    set(want "89504e470d0a1a0a0000000d49484452${zeros}${digits}${zeros}${digits}")
    string(TOLOWER "${want}" want)
    if(NOT header STREQUAL want)
      fail("${size}x${size}/apps/${APP_ID}.png: header ${header}, expected ${want}")
    endif()
  endif()
endforeach()

# The installed programs run, from the prefix, and say their version.
foreach(program_and_output "fieldlab-cli|fieldlab-cli ${VERSION}" "fieldlab|FieldLab ${VERSION}")
  string(REPLACE "|" ";" pair "${program_and_output}")
  list(GET pair 0 program)
  list(GET pair 1 want)
  execute_process(COMMAND ${PREFIX}/bin/${program} --version
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE TIMEOUT 60)
  if(NOT status EQUAL 0 OR NOT out STREQUAL want)
    fail("bin/${program} --version: status ${status}, printed '${out}' ${err}, expected '${want}'")
  endif()
endforeach()
