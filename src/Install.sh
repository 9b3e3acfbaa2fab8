# Install/uninstall package SDPD-VE (viscoelastic SDPD) in LAMMPS' src/ for the make build:
# called from src/ by "make yes-sdpd-ve" (mode 1), "make no-sdpd-ve" (mode 0) and
# "make package-update" (mode 2), in the folder src/SDPD-VE.
# mode = 0/1/2 for uninstall/install/update
#
# Besides the styles, the package is header-only physics (sdpd_ve_*.h, included by the styles
# from src/) and needs the headers of Eigen3 (>= 3.3) and Random123. Mode 1 looks for them
#   Eigen3:    $EIGEN3_INCLUDE_DIR (the folder holding Eigen/Dense), pkg-config eigen3,
#              /usr/include/eigen3, /usr/local/include/eigen3, /opt/homebrew/include/eigen3
#   Random123: $RANDOM123_INCLUDE_DIR (the folder holding Random123/philox.h), else the
#              compiler's default search path (Debian: librandom123-dev)
# and writes them into src/Makefile.package.settings (sdpd_ve_EIGEN3_INC, sdpd_ve_RANDOM123_INC:
# edit them there, or set the variables and run "make yes-sdpd-ve" again). Makefile.package gets
# $(sdpd_ve_SYSINC) in PKG_SYSINC. Makefile.package.settings also gives the package's object
# files the compile flags of its vectorised loops (where the compiler takes them) and
# sdpd_ve_material.o the folder where pair_coeff ... file NAME looks last (LAMMPS' potentials/).

mode=$1

# enforce using portable C locale
LC_ALL=C
export LC_ALL

# arg1 = file, arg2 = file it depends on

action () {
  if (test $mode = 0) then
    rm -f ../$1
  elif (! cmp -s $1 ../$1) then
    if (test -z "$2" || test -e ../$2) then
      cp $1 ..
      if (test $mode = 2) then
        echo "  updating src/$1"
      fi
    fi
  elif (test -n "$2") then
    if (test ! -e ../$2) then
      rm -f ../$1
    fi
  fi
}

# all package files with no dependencies: the styles and the header-only physics sdpd_ve_*.h

for file in *.cpp *.h; do
  test -f ${file} && action $file
done

# edit 2 Makefile.package files to include/exclude package info

if (test $mode = 1) then

  # fix rigid/small/le derives from RIGID's fix rigid/small: it is compiled only where RIGID is
  if (test ! -e ../fix_rigid_small.h) then
    echo "  SDPD-VE: NOTE: the RIGID package is not installed, so fix rigid/small/le (colloids of" \
         "solid particles, also under Lees-Edwards shear) is not built: make yes-rigid to have it"
  fi

  eigen=""
  for dir in "$EIGEN3_INCLUDE_DIR" \
             "$(pkg-config --cflags-only-I eigen3 2>/dev/null | sed -e 's/^ *-I//' -e 's/ .*//')" \
             /usr/include/eigen3 /usr/local/include/eigen3 /opt/homebrew/include/eigen3; do
    if (test -n "$dir" && test -f "$dir/Eigen/Dense") then
      eigen=$dir
      break
    fi
  done
  if (test -n "$eigen") then
    echo "  SDPD-VE: Eigen3 headers in $eigen"
  else
    echo "  SDPD-VE: WARNING: Eigen3 headers (Eigen/Dense) not found: set EIGEN3_INCLUDE_DIR and" \
         "run make yes-sdpd-ve again, or set sdpd_ve_EIGEN3_INC in src/Makefile.package.settings"
  fi
  random123=""
  if (test -n "$RANDOM123_INCLUDE_DIR") then
    if (test -f "$RANDOM123_INCLUDE_DIR/Random123/philox.h") then
      random123=$RANDOM123_INCLUDE_DIR
      echo "  SDPD-VE: Random123 headers in $random123"
    else
      echo "  SDPD-VE: WARNING: RANDOM123_INCLUDE_DIR=$RANDOM123_INCLUDE_DIR holds no Random123/philox.h"
    fi
  elif (test -f /usr/include/Random123/philox.h || test -f /usr/local/include/Random123/philox.h) then
    echo "  SDPD-VE: Random123 headers in the compiler's default search path"
  else
    echo "  SDPD-VE: WARNING: Random123 headers (Random123/philox.h) not found: set" \
         "RANDOM123_INCLUDE_DIR and run make yes-sdpd-ve again, or set sdpd_ve_RANDOM123_INC" \
         "in src/Makefile.package.settings"
  fi

  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*sdpd_ve[^ \t]* //g' ../Makefile.package
    sed -i -e 's|^PKG_SYSINC =[ \t]*|&$(sdpd_ve_SYSINC) |' ../Makefile.package
  fi

  if (test -e ../Makefile.package.settings) then
    sed -i -e '/^# SDPD-VE begin/,/^# SDPD-VE end/d' ../Makefile.package.settings
    # read from src/Obj_<machine>/: ../SDPD-VE is the package folder, ../../potentials LAMMPS'
    cat >> ../Makefile.package.settings <<'SETTINGS'
# SDPD-VE begin: written by make yes-sdpd-ve (src/SDPD-VE/Install.sh), removed by make no-sdpd-ve
SETTINGS
    cat >> ../Makefile.package.settings <<SETTINGS
sdpd_ve_EIGEN3_INC = $eigen
sdpd_ve_RANDOM123_INC = $random123
SETTINGS
    cat >> ../Makefile.package.settings <<'SETTINGS'
sdpd_ve_SYSINC = $(if $(sdpd_ve_EIGEN3_INC),-I$(sdpd_ve_EIGEN3_INC)) $(if $(sdpd_ve_RANDOM123_INC),-I$(sdpd_ve_RANDOM123_INC))
# the vectorised loops: square roots without errno, no floating-point traps (values unchanged)
sdpd_ve_FLAGS := $(shell $(CC) -fopenmp-simd -fno-math-errno -fno-trapping-math -x c++ -E /dev/null > /dev/null 2>&1 && echo -fopenmp-simd -fno-math-errno -fno-trapping-math)
sdpd_ve_OBJ = $(patsubst %.cpp,%.o,$(notdir $(wildcard ../SDPD-VE/*.cpp)))
ifneq ($(sdpd_ve_OBJ),)
$(sdpd_ve_OBJ): CCFLAGS += $(sdpd_ve_FLAGS)
endif
sdpd_ve_material.o: CCFLAGS += -DSDPD_VE_POTENTIALS_DIR=\"$(abspath ../../potentials)\"
# SDPD-VE end
SETTINGS
  fi

elif (test $mode = 0) then

  if (test -e ../Makefile.package) then
    sed -i -e 's/[^ \t]*sdpd_ve[^ \t]* //g' ../Makefile.package
  fi

  if (test -e ../Makefile.package.settings) then
    sed -i -e '/^# SDPD-VE begin/,/^# SDPD-VE end/d' ../Makefile.package.settings
  fi

fi
