# Fails when EXECUTABLE (fieldlab-cli) loads Qt Widgets, directly or through a library it links:
# the command line draws with fieldlab_render (QtGui) only (issue 17).
if(NOT EXISTS "${EXECUTABLE}")
  message(FATAL_ERROR "no executable at '${EXECUTABLE}'")
endif()
file(GET_RUNTIME_DEPENDENCIES
     EXECUTABLES "${EXECUTABLE}"
     RESOLVED_DEPENDENCIES_VAR resolved
     UNRESOLVED_DEPENDENCIES_VAR unresolved)
list(LENGTH resolved count)
if(count EQUAL 0)
  message(FATAL_ERROR "${EXECUTABLE}: no shared library found (not a dynamic executable?)")
endif()
set(widgets "")
foreach(library IN LISTS resolved unresolved)
  get_filename_component(name "${library}" NAME)
  if(name MATCHES "^libQt[0-9]*Widgets")
    list(APPEND widgets "${library}")
  endif()
endforeach()
if(widgets)
  string(REPLACE ";" "\n  " text "${widgets}")
  message(FATAL_ERROR "${EXECUTABLE} links Qt Widgets:\n  ${text}")
endif()
message(STATUS "${EXECUTABLE}: ${count} shared libraries, no Qt Widgets")
