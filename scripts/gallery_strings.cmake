# Writes resources/translations/gallery_strings.h: the texts of the gallery's scenes, for lupdate.
#   cmake -DSCENES_DIR=resources/scenes -DOUTPUT=resources/translations/gallery_strings.h -P scripts/gallery_strings.cmake
# Run by scripts/update-translations.sh; test_ui_translations runs it into a temporary file and
# fails when the committed list differs from the scene files.
#
# A text key is a top-level key of a scene whose value is shown to the user; its value is a string
# or an array of strings. A new one is covered by adding its name here. The labels of "marks" are
# read apart, below.
set(text_keys title description what_to_do what_to_look_for)

if(NOT DEFINED SCENES_DIR OR NOT DEFINED OUTPUT)
  message(FATAL_ERROR "gallery_strings.cmake: pass -DSCENES_DIR=<folder of scenes> -DOUTPUT=<header to write>")
endif()

function(c_literal text out)
  string(REPLACE "\\" "\\\\" text "${text}")
  string(REPLACE "\"" "\\\"" text "${text}")
  string(REPLACE "\n" "\\n" text "${text}")
  set(${out} "\"${text}\"" PARENT_SCOPE)
endfunction()

set(body "")
file(GLOB scenes LIST_DIRECTORIES false "${SCENES_DIR}/*.json")
list(SORT scenes)
foreach(scene IN LISTS scenes)
  get_filename_component(name "${scene}" NAME)
  file(READ "${scene}" json)
  foreach(key IN LISTS text_keys)
    string(JSON type ERROR_VARIABLE missing TYPE "${json}" ${key})
    if(missing)
      continue()
    endif()
    set(values_count 0)
    if(type STREQUAL "STRING")
      string(JSON value GET "${json}" ${key})
      c_literal("${value}" literal)
      string(APPEND body "    //: ${name}: ${key}\n    QT_TRANSLATE_NOOP(\"Gallery\", ${literal}),\n")
    elseif(type STREQUAL "ARRAY")
      string(JSON count LENGTH "${json}" ${key})
      if(count GREATER 0)
        math(EXPR last "${count} - 1")
        foreach(i RANGE ${last})
          string(JSON value GET "${json}" ${key} ${i})
          c_literal("${value}" literal)
          string(APPEND body "    //: ${name}: ${key}[${i}]\n    QT_TRANSLATE_NOOP(\"Gallery\", ${literal}),\n")
        endforeach()
      endif()
    else()
      message(FATAL_ERROR "${name}: ${key} is ${type}, not a text")
    endif()
  endforeach()
  # The landmarks' labels: "marks": [{"at": [x, y], "label": "Earth"}, …].
  string(JSON marks_count ERROR_VARIABLE no_marks LENGTH "${json}" marks)
  if(NOT no_marks AND marks_count GREATER 0)
    math(EXPR last "${marks_count} - 1")
    foreach(i RANGE ${last})
      string(JSON value ERROR_VARIABLE no_label GET "${json}" marks ${i} label)
      if(NOT no_label)
        c_literal("${value}" literal)
        string(APPEND body "    //: ${name}: marks[${i}].label\n    QT_TRANSLATE_NOOP(\"Gallery\", ${literal}),\n")
      endif()
    endforeach()
  endif()
endforeach()

file(WRITE "${OUTPUT}" "// Generated from resources/scenes/*.json by scripts/update-translations.sh: do not edit.
// The gallery's texts, translated in the context \"Gallery\" (render/gallery_text.h).
#pragma once

#include <QtGlobal>

namespace fieldlab {

inline const char *const kGalleryStrings[] = {
${body}};

} // namespace fieldlab
")
