# SDPD-VE package (viscoelastic smoothed dissipative particle dynamics): its dependencies and the
# compile settings of its sources. Used two ways, with the same result for the package sources:
#  - by LAMMPS' own CMake (cmake/CMakeLists.txt includes Packages/SDPD-VE with -D PKG_SDPD-VE=on,
#    once tools/install-into-lammps.sh has put the package into that LAMMPS tree as src/SDPD-VE);
#  - by the sdpd-ve repository's top-level CMakeLists.txt, which compiles the same sources into
#    the pinned LAMMPS as its parent project (it sets SDPD_VE_SOURCE_DIR and
#    SDPD_VE_POTENTIALS_DIR before including this file).
# Settings (all optional, -D on the cmake command line):
#   EIGEN3_INCLUDE_DIR     folder holding Eigen/Dense, where no Eigen3 CMake package is found
#                          (Eigen3 >= 3.3; Debian: libeigen3-dev). With MACHDYN and
#                          -D DOWNLOAD_EIGEN3=on, MACHDYN's downloaded Eigen3 is used.
#   RANDOM123_INCLUDE_DIR  folder holding Random123/philox.h (Debian: librandom123-dev)
#   SDPD_VE_POTENTIALS_DIR where pair_coeff ... file NAME looks last, after the name as given and
#                          the folders in $LAMMPS_POTENTIALS (default: this LAMMPS tree's
#                          potentials/, where install-into-lammps.sh puts sdpd_ve.fluids)
if(NOT SDPD_VE_SOURCE_DIR)
  set(SDPD_VE_SOURCE_DIR ${LAMMPS_SOURCE_DIR}/SDPD-VE)
endif()
if(NOT DEFINED SDPD_VE_POTENTIALS_DIR)
  set(SDPD_VE_POTENTIALS_DIR ${LAMMPS_DIR}/potentials CACHE PATH
    "folder where pair_coeff ... file NAME of pair style sdpd/ve looks last")
endif()

# Eigen3 (header-only): MACHDYN's download if that package made one, a given EIGEN3_INCLUDE_DIR,
# else Eigen3's own CMake package. SDPD-VE downloads nothing itself.
if(TARGET LAMMPS::EIGEN3)
  set(_sdpd_ve_eigen LAMMPS::EIGEN3)
elseif(DEFINED CACHE{EIGEN3_INCLUDE_DIR})
  if(NOT EXISTS ${EIGEN3_INCLUDE_DIR}/Eigen/Dense)
    message(FATAL_ERROR "SDPD-VE: EIGEN3_INCLUDE_DIR=${EIGEN3_INCLUDE_DIR} holds no Eigen/Dense")
  endif()
  if(NOT TARGET SDPD_VE::EIGEN3)
    add_library(SDPD_VE::EIGEN3 INTERFACE IMPORTED)
    set_target_properties(SDPD_VE::EIGEN3 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${EIGEN3_INCLUDE_DIR})
  endif()
  set(_sdpd_ve_eigen SDPD_VE::EIGEN3)
else()
  if(DOWNLOAD_EIGEN3)
    message(FATAL_ERROR "SDPD-VE: DOWNLOAD_EIGEN3 needs the MACHDYN package (-D PKG_MACHDYN=on), "
                        "which downloads it; or set EIGEN3_INCLUDE_DIR or Eigen3_DIR")
  endif()
  find_package(Eigen3 3.3 NO_MODULE)
  if(NOT TARGET Eigen3::Eigen)
    message(FATAL_ERROR "SDPD-VE: Eigen3 (>= 3.3) not found: install it (Debian: libeigen3-dev), "
                        "or set Eigen3_DIR (its CMake package) or EIGEN3_INCLUDE_DIR (the folder "
                        "holding Eigen/Dense)")
  endif()
  set(_sdpd_ve_eigen Eigen3::Eigen)
endif()
target_link_libraries(lammps PRIVATE ${_sdpd_ve_eigen})

# Random123 (header-only counter-based random numbers)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h
  DOC "folder holding Random123/philox.h (Debian: librandom123-dev)")
if(NOT RANDOM123_INCLUDE_DIR OR NOT EXISTS ${RANDOM123_INCLUDE_DIR}/Random123/philox.h)
  message(FATAL_ERROR "SDPD-VE: Random123 not found (RANDOM123_INCLUDE_DIR=${RANDOM123_INCLUDE_DIR}):"
                      " install it (Debian: librandom123-dev) or set RANDOM123_INCLUDE_DIR to the "
                      "folder holding Random123/philox.h")
endif()
target_include_directories(lammps SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})

# Per-source settings, only on this package's sources, so that the LAMMPS sources keep their
# compile commands. In LAMMPS' own CMake the lammps target is defined in this directory; from a
# parent project they need TARGET_DIRECTORY (CMake 3.18; older ones skip them: pair_coeff ... file
# then relies on $LAMMPS_POTENTIALS, and the loops are compiled without the flags below).
file(GLOB _sdpd_ve_sources CONFIGURE_DEPENDS ${SDPD_VE_SOURCE_DIR}/[^.]*.cpp)
get_target_property(_sdpd_ve_lammps_dir lammps SOURCE_DIR)
set(_sdpd_ve_props ON)
if(_sdpd_ve_lammps_dir STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(_sdpd_ve_scope)
elseif(CMAKE_VERSION VERSION_GREATER_EQUAL 3.18)
  set(_sdpd_ve_scope TARGET_DIRECTORY lammps)
else()
  set(_sdpd_ve_props OFF)
  message(WARNING "SDPD-VE: CMake ${CMAKE_VERSION} < 3.18 cannot set the package's per-source "
                  "compile settings from a parent project")
endif()
if(_sdpd_ve_props)
  # pair_coeff ... file NAME looks in SDPD_VE_POTENTIALS_DIR last
  if(SDPD_VE_POTENTIALS_DIR)
    set_source_files_properties(${SDPD_VE_SOURCE_DIR}/sdpd_ve_material.cpp ${_sdpd_ve_scope} PROPERTIES
      COMPILE_DEFINITIONS SDPD_VE_POTENTIALS_DIR="${SDPD_VE_POTENTIALS_DIR}")
  endif()
  # the pair loops (over neighbours) and the conformation step (over particles) are written to
  # vectorise (`#pragma omp simd`, no OpenMP runtime): square roots without errno, and divisions
  # and square roots computed on both sides of a select (no floating-point traps); values are
  # unchanged (IEEE operations)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(${_sdpd_ve_sources} ${_sdpd_ve_scope} PROPERTIES
      COMPILE_OPTIONS "-fopenmp-simd;-fno-math-errno;-fno-trapping-math")
  endif()
endif()
# fix rigid/small/le derives from RIGID's fix rigid/small and is compiled only with that package
if(DEFINED PKG_RIGID AND NOT PKG_RIGID)
  message(WARNING "SDPD-VE: the RIGID package is off, so fix rigid/small/le (colloids of solid "
                  "particles, also under Lees-Edwards shear) is not built: add -D PKG_RIGID=on")
endif()
message(STATUS "SDPD-VE: Eigen3 ${_sdpd_ve_eigen}, Random123 in ${RANDOM123_INCLUDE_DIR}, "
               "fluid files last in ${SDPD_VE_POTENTIALS_DIR}")
