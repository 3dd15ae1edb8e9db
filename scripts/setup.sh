#!/usr/bin/env bash
# Set up a Debian 12 machine for this project and build it:
#   - installs Debian's openfoam (v1912) and its examples (the tutorials of
#     validation/compat, with m4), a C++ tool chain, Python with numpy,
#     matplotlib and pytest, where missing;
#   - takes headers and wmake from Debian's own source package of the same
#     version (OpenFOAM itself is never built);
#   - builds wmake's tools, the library libcohesiveHardSphere.so and the
#     project's applications (and test applications) into platforms/.
# Running it again skips what is done; wmake rebuilds only what changed.
# Usage: scripts/setup.sh            (as root, or with sudo available)
set -euo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ofVersion=1912.200626-1          # Debian source version matching the binaries
# wmake links every header below Make/ into lnInclude but skips folders named
# noLink: OpenFOAM's own sources stay out of it that way.
ofSrcDir=$top/.openfoam/noLink/OpenFOAM-v1912

say() { printf '== setup: %s\n' "$*"; }
die() { printf '== setup: ERROR: %s\n' "$*" >&2; exit 1; }

sudo=
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "run as root (or install sudo): apt-get is needed"
    sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive

# ---- the machine must be Debian 12 -----------------------------------------
osRelease=${SETUP_OS_RELEASE:-/etc/os-release}     # another file: for tests
. "$osRelease" 2>/dev/null || die "no $osRelease: this is not Debian 12"
[ "${ID:-}" = debian ] && [ "${VERSION_ID:-}" = 12 ] \
    || die "this is ${PRETTY_NAME:-an unknown system}; Debian 12 (bookworm) is required"

aptUpdated=
aptUpdate() {
    [ -n "$aptUpdated" ] && return 0
    say "apt-get update"
    $sudo apt-get update -qq || die "apt-get update failed: are Debian's package servers reachable?"
    aptUpdated=1
}
aptInstall() {
    local missing=() p
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' \
            || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    aptUpdate
    say "installing ${missing[*]}"
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null \
        || die "apt-get install ${missing[*]} failed"
}

# ---- OpenFOAM v1912 binaries from Debian -----------------------------------
installed=$(dpkg-query -W -f='${Version}' openfoam 2>/dev/null || true)
if [ -z "$installed" ] || ! dpkg-query -W -f='${Status}' openfoam | grep -q 'ok installed'; then
    aptUpdate
    candidate=$(apt-cache policy openfoam | awk '/Candidate:/ {print $2}')
    case "$candidate" in
        1912.*) ;;
        *) die "apt offers openfoam '${candidate:-none}', not 1912.*: this project needs Debian 12's OpenFOAM v1912" ;;
    esac
    aptInstall openfoam
    installed=$(dpkg-query -W -f='${Version}' openfoam)
fi
case "$installed" in
    1912.*) ;;
    *) die "openfoam $installed is installed, but this project needs 1912.*" ;;
esac
aptInstall g++ make bzip2 ca-certificates
# OpenFOAM's own tutorials, for the compatibility tier (validation/compat);
# m4 makes the blockMeshDict of one of them (mixerVesselAMI2D)
aptInstall openfoam-examples m4

# ---- Python ------------------------------------------------------------------
if ! python3 -c 'import numpy, matplotlib, pytest' 2>/dev/null; then
    if [ "$(command -v python3)" = /usr/bin/python3 ]; then
        aptInstall python3-numpy python3-matplotlib python3-pytest
    else
        say "pip install numpy matplotlib pytest (for $(command -v python3))"
        python3 -m pip install -q numpy matplotlib pytest \
            || die "pip install numpy matplotlib pytest failed"
    fi
    python3 -c 'import numpy, matplotlib, pytest' \
        || die "python3 still cannot import numpy, matplotlib and pytest"
fi

# ---- headers and wmake from Debian's source package ----------------------
stamp=$ofSrcDir/.extracted
if [ ! -f "$stamp" ]; then
    dl=$top/.openfoam/noLink/download
    mkdir -p "$dl/lists/partial" "$dl/sources"
    # Private apt folders: the system's sources and lists stay untouched.
    cat > "$dl/sources/debian-src.sources" <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
    aptOpts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$dl/sources"
             -o "Dir::State::Lists=$dl/lists" -o APT::Sandbox::User=root)
    orig=$dl/openfoam_${ofVersion%-*}.orig.tar.bz2
    if [ ! -f "$orig" ]; then
        say "fetching Debian's source package openfoam=$ofVersion"
        apt-get "${aptOpts[@]}" update -qq \
            || die "cannot read Debian's source index (deb-src bookworm main): no source package reachable"
        (cd "$dl" && apt-get "${aptOpts[@]}" source --download-only -qq "openfoam=$ofVersion") \
            || die "cannot download the source package openfoam=$ofVersion"
    fi
    say "extracting wmake and the needed parts of src/"
    rm -rf "$ofSrcDir"; mkdir -p "$ofSrcDir"
    parts=(wmake bin/tools src/OpenFOAM src/OSspecific src/finiteVolume src/meshTools
           src/lagrangian src/regionModels src/fileFormats src/surfMesh src/dynamicMesh
           src/transportModels src/TurbulenceModels src/thermophysicalModels/basic
           src/thermophysicalModels/specie)
    # The archive's top folder is openfoam-OpenFOAM-v1912.<date>/
    tar -xjf "$orig" -C "$ofSrcDir" --strip-components=1 \
        --wildcards --no-wildcards-match-slash \
        $(printf '*/%s ' "${parts[@]}") \
        || die "cannot extract $orig"
    ln -sfn /usr/share/openfoam/etc "$ofSrcDir/etc"
    touch "$stamp"
fi

# ---- environment, wmake tools, lnInclude, the build -------------------------
# shellcheck source=env.sh
. "$top/scripts/env.sh"

if [ ! -x "$WM_PROJECT_DIR/platforms/tools/$WM_ARCH$WM_COMPILER/wmkdepend" ]; then
    say "building wmake's tools"
    (cd "$WM_DIR/src" && ./Allmake >/dev/null 2>&1) || die "building wmake's tools failed"
fi

lnStamp=$ofSrcDir/.lnInclude
if [ ! -f "$lnStamp" ]; then
    say "linking OpenFOAM's headers (lnInclude)"
    for d in OpenFOAM OSspecific/POSIX finiteVolume meshTools fileFormats surfMesh \
             dynamicMesh lagrangian/basic lagrangian/intermediate \
             lagrangian/distributionModels regionModels/regionModel \
             regionModels/surfaceFilmModels transportModels/incompressible \
             thermophysicalModels/basic thermophysicalModels/specie
    do
        wmakeLnInclude -s "$FOAM_SRC/$d" >/dev/null 2>&1 || die "wmakeLnInclude $d failed"
    done
    touch "$lnStamp"
fi

mkdir -p "$FOAM_USER_LIBBIN" "$FOAM_USER_APPBIN"
# wmake's dependency files name every file a source read; after a checkout
# that removed one of the project's headers wmake would stop with "No rule
# to make target": the files that name one no longer there go (wmake makes
# the dependencies anew), and so does an lnInclude with a dangling link
# (wmake links it anew; deleting the links alone would leave the folder
# newer than Make/files, and a moved header unlinked), with the library's
# dependency files: one made while a header was missing from lnInclude
# leaves it out for good, and its sources would not be rebuilt when it
# changes
if [ -n "$(find "$top/lnInclude" -xtype l -print -quit 2>/dev/null)" ]; then
    rm -rf "$top/lnInclude"
    find "$top/Make" "$top/src" -path '*/Make/*' -name '*.dep' -delete 2>/dev/null || true
fi
while IFS= read -r -d '' dep; do
    root=${dep%%/Make/*}
    while read -r f _; do
        case $f in ''|'$('*|*:) continue ;; esac
        if [ ! -e "$root/$f" ]; then
            rm -f "$dep"
            break
        fi
    done < "$dep"
done < <(find "$top" -path "$top/.openfoam" -prune -o -path '*/Make/*' -name '*.dep' -print0)
say "building the library (wmake libso)"
(cd "$top" && wmake -s libso) || die "building libcohesiveHardSphere.so failed"
shopt -s nullglob
# The applications, and the test applications of applications/test (in a
# noLink folder: the library's lnInclude leaves their sources out)
apps=$top/src/noLink/applications
for app in "$apps"/*/Make "$apps"/test/*/Make; do
    app=${app%/Make}
    name=${app#"$apps"/}
    say "building $name"
    (cd "$app" && wmake -s) || die "building $name failed"
done
say "done: source scripts/env.sh for a shell with OpenFOAM and this project"
