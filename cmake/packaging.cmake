# CPack: `cpack -G DEB` in the build directory (scripts/package.sh does the build and this)
# makes fieldlab_<version>_amd64.deb from the install rules.

set(CPACK_PACKAGE_NAME fieldlab)
set(CPACK_PACKAGE_VENDOR "FieldLab")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "FieldLab maintainers <maintainers@users.noreply.fieldlab.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "explorer of vector fields and ODE integrators for the classroom")
# The long description, in lines of Debian's width: CPack indents them under the summary.
set(CPACK_PACKAGE_DESCRIPTION "FieldLab draws a vector field, lets you drop seeds with the mouse and shows
Euler, the midpoint rule, RK4, adaptive embedded pairs, implicit methods and
Radau IIA following it side by side, with the cost of every run, after Witkin
and Baraff's Physically Based Modeling notes.
A gallery of lessons comes with it: Euler's spiral, the 1/k and 2/k step
limits, stiff drift, energy drift, Van der Pol, Arenstorf, Robertson, a cloth.
fieldlab-cli solves, renders and benchmarks the same scenes headless.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/COPYING)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The Depends line is read off the two binaries by dpkg-shlibdeps (dpkg-dev, which
# scripts/deps.sh installs for the package stage only): the Qt 6, muparser and QCustomPlot
# libraries at the versions this build linked against.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS OFF)

include(CPack)
