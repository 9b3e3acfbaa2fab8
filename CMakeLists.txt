# sdpd-ve: viscoelastic smoothed dissipative particle dynamics for LAMMPS.
# Builds LAMMPS (pinned 4Feb2025) with this package's styles compiled in, as a parent project
# of LAMMPS' own CMake tree; nothing is written into the LAMMPS source tree.
cmake_minimum_required(VERSION 3.16)
project(sdpd_ve CXX)

set(SDPD_VE_LAMMPS_VERSION "4Feb2025")
set(LAMMPS_SOURCE_DIR "" CACHE PATH
    "LAMMPS source tree (its top, holding src/ and cmake/); empty: fetch the pinned one")
set(SDPD_VE_CACHE_DIR "$ENV{HOME}/.cache/sdpd-ve" CACHE PATH
    "where the pinned LAMMPS source is downloaded and unpacked, outside any build directory")

if(NOT LAMMPS_SOURCE_DIR)
  execute_process(
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/fetch-lammps.sh ${SDPD_VE_CACHE_DIR}
    OUTPUT_VARIABLE _lammps_dir OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _fetch_rc)
  if(NOT _fetch_rc EQUAL 0)
    message(FATAL_ERROR "could not fetch the LAMMPS source (run tools/setup.sh first)")
  endif()
  set(LAMMPS_SOURCE_DIR "${_lammps_dir}" CACHE PATH "LAMMPS source tree" FORCE)
endif()
if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/src/lammps.h OR NOT EXISTS ${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt)
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not a LAMMPS source tree")
endif()
file(STRINGS ${LAMMPS_SOURCE_DIR}/src/version.h _lammps_version_line REGEX "LAMMPS_VERSION")
message(STATUS "sdpd-ve: LAMMPS source ${LAMMPS_SOURCE_DIR} (${_lammps_version_line})")
if(NOT _lammps_version_line MATCHES "4 Feb 2025")
  message(WARNING "sdpd-ve is tested with LAMMPS ${SDPD_VE_LAMMPS_VERSION} only; it relies on "
                  "LAMMPS-internal CMake properties and AtomVec/Pair/Fix interfaces of that version")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "build type" FORCE)
endif()

find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# The LAMMPS packages built alongside ours: the only place this list is kept.
#   RIGID       colloids as rigid bodies (microrheology)
#   DPD-SMOOTH  pair sdpd/taitwater/isothermal, the reference in the benchmark
#   SPH         atom style sph and fix sph that the reference needs
set(SDPD_VE_LAMMPS_PACKAGES RIGID DPD-SMOOTH SPH)
foreach(_pkg ${SDPD_VE_LAMMPS_PACKAGES})
  set(PKG_${_pkg} ON CACHE BOOL "" FORCE)
endforeach()
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(BUILD_OMP OFF CACHE BOOL "")
set(BUILD_SHARED_LIBS ON CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
# dump image writes PNG and JPEG (Debian's libpng-dev and libjpeg-dev, tools/debian-packages.txt);
# ffmpeg movies stay off (a large dependency for a feature LAMMPS can do without)
set(WITH_JPEG ON CACHE BOOL "")
set(WITH_PNG ON CACHE BOOL "")
set(WITH_FFMPEG OFF CACHE BOOL "")

# Register this package's styles with LAMMPS' style-header generator (internal properties of
# LAMMPS' CMake, hence the version pin), then add LAMMPS itself.
set(SDPD_VE_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src)
file(GLOB SDPD_VE_SOURCES CONFIGURE_DEPENDS ${SDPD_VE_SRC}/*.cpp)
file(GLOB SDPD_VE_ATOM_HEADERS CONFIGURE_DEPENDS ${SDPD_VE_SRC}/atom_vec_*.h)
file(GLOB SDPD_VE_PAIR_HEADERS CONFIGURE_DEPENDS ${SDPD_VE_SRC}/pair_*.h)
file(GLOB SDPD_VE_FIX_HEADERS CONFIGURE_DEPENDS ${SDPD_VE_SRC}/fix_*.h)
file(GLOB SDPD_VE_COMPUTE_HEADERS CONFIGURE_DEPENDS ${SDPD_VE_SRC}/compute_*.h)
file(GLOB SDPD_VE_COMMAND_HEADERS CONFIGURE_DEPENDS ${SDPD_VE_SRC}/command_*.h)
set_property(GLOBAL APPEND PROPERTY ATOM_VEC ${SDPD_VE_ATOM_HEADERS})
set_property(GLOBAL APPEND PROPERTY PAIR ${SDPD_VE_PAIR_HEADERS})
set_property(GLOBAL APPEND PROPERTY FIX ${SDPD_VE_FIX_HEADERS})
set_property(GLOBAL APPEND PROPERTY COMPUTE ${SDPD_VE_COMPUTE_HEADERS})
set_property(GLOBAL APPEND PROPERTY COMMAND ${SDPD_VE_COMMAND_HEADERS})

add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps-build)
# "Installed packages" of lmp -h and of the info command: LAMMPS writes that list from its own
# package names at configure time; add SDPD-VE (lammps.cpp recompiles after each reconfigure)
set(_pkgs_h ${CMAKE_CURRENT_BINARY_DIR}/lammps-build/styles/lmpinstalledpkgs.h)
file(STRINGS ${_pkgs_h}.tmp _pkgs REGEX "^  \"")
list(APPEND _pkgs "  \"SDPD-VE\",")
list(SORT _pkgs)
string(REPLACE ";" "\n" _pkgs "${_pkgs}")
file(WRITE ${_pkgs_h}.sdpd-ve "#ifndef LMP_INSTALLED_PKGS_H\n#define LMP_INSTALLED_PKGS_H\n"
  "const char * LAMMPS_NS::LAMMPS::installed_packages[] =  {\n${_pkgs}\n  NULL\n};\n#endif\n\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_pkgs_h}.sdpd-ve ${_pkgs_h})

target_sources(lammps PRIVATE ${SDPD_VE_SOURCES})
target_include_directories(lammps PRIVATE ${SDPD_VE_SRC})
# Eigen3, Random123, and the package's own compile settings: the file that LAMMPS' CMake reads for
# -D PKG_SDPD-VE=on (see tools/install-into-lammps.sh); pair_coeff ... file NAME looks in
# potentials/ last
set(SDPD_VE_SOURCE_DIR ${SDPD_VE_SRC})
set(SDPD_VE_POTENTIALS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/potentials)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/Modules/Packages/SDPD-VE.cmake)

# Header-only physics, shared by the styles and the unit tests.
add_library(sdpd_ve_physics INTERFACE)
target_include_directories(sdpd_ve_physics INTERFACE ${SDPD_VE_SRC})
target_include_directories(sdpd_ve_physics SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})
target_link_libraries(sdpd_ve_physics INTERFACE Eigen3::Eigen)

enable_testing()
add_subdirectory(unittest)
