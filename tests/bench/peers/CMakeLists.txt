# fieldlab-bench-peers: FieldLab against Boost.Odeint, GSL odeiv2 and SUNDIALS CVODE (README.md).
# Needs the three peers (Debian: libboost-dev libgsl-dev libsundials-dev, which ./run.sh installs);
# without any of them the target is skipped with a message and the rest of the build is unaffected.
# The target is EXCLUDE_FROM_ALL and has no ctest entry: ./test.sh neither builds nor runs it, only
# `cmake --build <dir> --target fieldlab-bench-peers` (what run.sh does) builds it.

find_package(Boost 1.65 QUIET CONFIG)
find_package(GSL QUIET)

# SUNDIALS ≥ 6 installs a CMake package; older or hand-built installations are found by library name.
find_package(SUNDIALS 6 QUIET CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
if(SUNDIALS_FOUND)
  set(FIELDLAB_PEERS_SUNDIALS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
else()
  find_path(FIELDLAB_PEERS_CVODE_INCLUDE cvode/cvode.h)
  find_library(FIELDLAB_PEERS_CVODE_LIB sundials_cvode)
  find_library(FIELDLAB_PEERS_NVECSERIAL_LIB sundials_nvecserial)
  find_library(FIELDLAB_PEERS_SUNMATRIXDENSE_LIB sundials_sunmatrixdense)
  find_library(FIELDLAB_PEERS_SUNLINSOLDENSE_LIB sundials_sunlinsoldense)
  if(FIELDLAB_PEERS_CVODE_INCLUDE AND FIELDLAB_PEERS_CVODE_LIB AND FIELDLAB_PEERS_NVECSERIAL_LIB
     AND FIELDLAB_PEERS_SUNMATRIXDENSE_LIB AND FIELDLAB_PEERS_SUNLINSOLDENSE_LIB)
    set(SUNDIALS_FOUND TRUE)
    add_library(fieldlab_peers_sundials INTERFACE)
    target_include_directories(fieldlab_peers_sundials INTERFACE ${FIELDLAB_PEERS_CVODE_INCLUDE})
    target_link_libraries(fieldlab_peers_sundials INTERFACE ${FIELDLAB_PEERS_CVODE_LIB} ${FIELDLAB_PEERS_NVECSERIAL_LIB}
                          ${FIELDLAB_PEERS_SUNMATRIXDENSE_LIB} ${FIELDLAB_PEERS_SUNLINSOLDENSE_LIB})
    set(FIELDLAB_PEERS_SUNDIALS fieldlab_peers_sundials)
  endif()
endif()

set(_missing "")
if(NOT Boost_FOUND)
  list(APPEND _missing "Boost headers (libboost-dev)")
endif()
if(NOT GSL_FOUND)
  list(APPEND _missing "GSL (libgsl-dev)")
endif()
if(NOT SUNDIALS_FOUND)
  list(APPEND _missing "SUNDIALS CVODE (libsundials-dev)")
endif()
if(_missing)
  list(JOIN _missing ", " _missing)
  message(STATUS "fieldlab-bench-peers skipped: missing ${_missing} (tests/bench/peers/run.sh installs them)")
  return()
endif()

add_executable(fieldlab-bench-peers EXCLUDE_FROM_ALL
  main.cpp
  problems.cpp
  measure.cpp
  report.cpp
  fieldlab_adapter.cpp
  boost_adapter.cpp
  gsl_adapter.cpp
  cvode_adapter.cpp
)
target_link_libraries(fieldlab-bench-peers PRIVATE fieldlab::core Boost::headers GSL::gsl ${FIELDLAB_PEERS_SUNDIALS})
# The published references the suites also compare with (stiff_references.h).
target_include_directories(fieldlab-bench-peers PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(fieldlab-bench-peers PRIVATE
  FIELDLAB_BENCH_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unknown>")
# Boost 1.74's ublas (rosenbrock4's vectors and matrices) calls std::allocator::construct, which
# C++20 removed: its adapter alone is compiled as C++17.
set_source_files_properties(boost_adapter.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
message(STATUS "fieldlab-bench-peers: Boost ${Boost_VERSION}, GSL ${GSL_VERSION}, SUNDIALS ${SUNDIALS_VERSION}")
