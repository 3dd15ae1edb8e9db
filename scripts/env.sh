# Source from bash (". scripts/env.sh") for a shell in which Debian's OpenFOAM
# v1912 solvers, wmake, and this project's library and applications work.
# scripts/setup.sh must have run once on this machine.

_chsTop=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

export WM_PROJECT=OpenFOAM
export WM_PROJECT_VERSION=v1912
# The extracted source tree gives wmake and headers; its etc/ is a link to
# Debian's /usr/share/openfoam/etc, which the solvers need at run time.
export WM_PROJECT_DIR=$_chsTop/.openfoam/noLink/OpenFOAM-v1912
export WM_DIR=$WM_PROJECT_DIR/wmake
export WM_ARCH=linux64
export WM_ARCH_OPTION=64
export WM_COMPILER=Gcc
export WM_COMPILER_TYPE=system
export WM_COMPILER_LIB_ARCH=64
export WM_COMPILE_OPTION=Opt
export WM_PRECISION_OPTION=DP
export WM_LABEL_SIZE=32
export WM_LABEL_OPTION=Int32
export WM_OSTYPE=POSIX
export WM_MPLIB=SYSTEMOPENMPI
export WM_OPTIONS=linux64GccDPInt32Opt
export WM_PROJECT_USER_DIR=$_chsTop
export FOAM_SRC=$WM_PROJECT_DIR/src
export FOAM_ETC=$WM_PROJECT_DIR/etc
export FOAM_LIBBIN=/usr/lib
export FOAM_APPBIN=/usr/bin
export FOAM_USER_LIBBIN=$_chsTop/platforms/$WM_OPTIONS/lib
export FOAM_USER_APPBIN=$_chsTop/platforms/$WM_OPTIONS/bin
export FOAM_TUTORIALS=$_chsTop/tutorials
export FOAM_SIGFPE=true

case ":$PATH:" in *":$FOAM_USER_APPBIN:"*) ;; *) PATH=$FOAM_USER_APPBIN:$WM_DIR:$PATH ;; esac
case ":${LD_LIBRARY_PATH:-}:" in
    *":$FOAM_USER_LIBBIN:"*) ;;
    *) LD_LIBRARY_PATH=$FOAM_USER_LIBBIN${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} ;;
esac
export PATH LD_LIBRARY_PATH

# The project's Python package (scripts/cohesivehs), for the commands that do
# not live beside it (the channel tutorial's caseSetup.py); `pip install -e .`
# from the top (pyproject.toml) installs the same package into an environment
case ":${PYTHONPATH:-}:" in
    *":$_chsTop/scripts:"*) ;;
    *) PYTHONPATH=$_chsTop/scripts${PYTHONPATH:+:$PYTHONPATH} ;;
esac
export PYTHONPATH

# mpirun refuses root unless told; CI and the set-up run as root.
if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

if [ ! -d "$WM_DIR" ]; then
    echo "scripts/env.sh: $WM_PROJECT_DIR is missing: run scripts/setup.sh first" >&2
fi
unset _chsTop
