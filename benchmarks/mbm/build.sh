#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Builds the MotionBenchMaker benchmark from an OMPL 2.x checkout with its VAMP submodule (git clone --recursive):
# OMPL with VAMP installed into a prefix, arcnav_mbm against it, and the Panda problems converted to JSON.
#
#   benchmarks/mbm/build.sh OMPL_CHECKOUT [--work DIR] [--deps DIR] [--jobs N] [--keep-utils]
#
#   --work DIR     where the builds, the install prefix and the problems go (default: build-mbm-vamp in the
#                  repository's root): DIR/ompl-build, DIR/ompl-prefix, DIR/arcnav, DIR/problems_panda.json
#   --deps DIR     build offline: DIR holds CPM.cmake (CPM's v0.40.1 release file) and checkouts of VAMP's CMake
#                  dependencies at its pinned commits, named nigh, pdqsort and SIMDxorshift (otherwise VAMP's CMake
#                  downloads them)
#   --keep-utils   leave OMPL's src/ompl/vamp/Utils.h as it is (see below)
#
# OMPL 2.0.2's ompl_to_vamp() (src/ompl/vamp/Utils.h) fills a buffer of Robot::dimension floats and hands it to a
# configuration that loads a whole SIMD row: for the Panda (7 joints, rows of 8) the 8th lane is read from past the
# buffer, and VAMP takes a motion's length, hence how finely it checks the motion, from all 8 lanes. Unless
# --keep-utils is given, this script sizes the buffer to the padded row (zeros past the joints) in the checkout and
# says so. The script is idempotent: a second run rebuilds only what changed.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
usage() { sed -n '3,/^[^#]/p' "${BASH_SOURCE[0]}" | grep '^#' | sed 's/^# \{0,1\}//'; }

OMPL=""
WORK="$ROOT/build-mbm-vamp"
DEPS=""
JOBS="$(nproc)"
KEEP_UTILS=0
while [ $# -gt 0 ]; do
    case "$1" in
        --work) WORK="$2"; shift 2 ;;
        --deps) DEPS="$2"; shift 2 ;;
        --jobs) JOBS="$2"; shift 2 ;;
        --keep-utils) KEEP_UTILS=1; shift ;;
        -h|--help) usage; exit 0 ;;
        -*) echo "build.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
        *) if [ -n "$OMPL" ]; then echo "build.sh: one OMPL checkout, got '$OMPL' and '$1'" >&2; exit 2; fi
           OMPL="$1"; shift ;;
    esac
done
if [ -z "$OMPL" ]; then usage >&2; exit 2; fi
OMPL="$(cd "$OMPL" && pwd)"
if [ ! -f "$OMPL/CMakeModules/VampConfig.cmake" ]; then
    echo "build.sh: $OMPL is not an OMPL 2.x checkout with VAMP support (no CMakeModules/VampConfig.cmake)" >&2
    exit 2
fi
if [ ! -f "$OMPL/external/vamp/CMakeLists.txt" ]; then
    echo "build.sh: $OMPL/external/vamp is empty: run 'git -C $OMPL submodule update --init --recursive'" >&2
    exit 2
fi
PROBLEMS_TAR="$OMPL/external/vamp/resources/panda/problems.tar.bz2"
if [ ! -s "$PROBLEMS_TAR" ]; then
    echo "build.sh: no MotionBenchMaker problems at $PROBLEMS_TAR" >&2
    exit 2
fi

UTILS="$OMPL/src/ompl/vamp/Utils.h"
if [ "$KEEP_UTILS" = 0 ] && grep -q 'Configuration::num_scalars>' "$UTILS"; then
    sed -i 's/Configuration::num_scalars>/Configuration::num_scalars_rounded>/' "$UTILS"
    echo "build.sh: $UTILS: ompl_to_vamp()'s buffer now holds a whole SIMD row (zeros past the joints)"
fi

mkdir -p "$WORK"
OMPL_BUILD="$WORK/ompl-build"
PREFIX="$WORK/ompl-prefix"
CPM_ARGS=()
# VAMP's header dependencies, which its install leaves out: CPM's checkouts in the OMPL build, or those of --deps.
VAMP_DEPS="$OMPL_BUILD/_deps/pdqsort-src;$OMPL_BUILD/_deps/nigh-src/src"
if [ -n "$DEPS" ]; then
    DEPS="$(cd "$DEPS" && pwd)"
    for d in CPM.cmake nigh pdqsort SIMDxorshift; do
        if [ ! -e "$DEPS/$d" ]; then echo "build.sh: --deps $DEPS has no $d" >&2; exit 2; fi
    done
    # VAMP's FetchInitCPM.cmake skips its download when the file is already there with the expected hash.
    mkdir -p "$OMPL_BUILD/external/vamp/cmake"
    cp "$DEPS/CPM.cmake" "$OMPL_BUILD/external/vamp/cmake/CPM.cmake"
    CPM_ARGS=(-DCPM_nigh_SOURCE="$DEPS/nigh" -DCPM_pdqsort_SOURCE="$DEPS/pdqsort"
              -DCPM_SIMDxorshift_SOURCE="$DEPS/SIMDxorshift")
    VAMP_DEPS="$DEPS/pdqsort;$DEPS/nigh/src"
fi
GENERATOR=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$OMPL_BUILD/Makefile" ]; then GENERATOR=(-G Ninja); fi

echo "== OMPL with VAMP: $OMPL -> $PREFIX"
cmake -S "$OMPL" -B "$OMPL_BUILD" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$PREFIX" \
    -DOMPL_BUILD_VAMP=ON -DVAMP_BUILD_PYTHON_BINDINGS=OFF -DOMPL_BUILD_PYTHON_BINDINGS=OFF -DOMPL_BUILD_DEMOS=OFF \
    -DOMPL_BUILD_TESTS=OFF "${CPM_ARGS[@]}" >"$WORK/ompl-configure.log" \
    || { echo "build.sh: configuring OMPL failed: $WORK/ompl-configure.log" >&2; exit 1; }
cmake --build "$OMPL_BUILD" -j "$JOBS"
cmake --install "$OMPL_BUILD" >"$WORK/ompl-install.log"

echo "== arcnav_mbm against $PREFIX"
GENERATOR=()
if command -v ninja >/dev/null 2>&1 && [ ! -f "$WORK/arcnav/Makefile" ]; then GENERATOR=(-G Ninja); fi
cmake -S "$ROOT" -B "$WORK/arcnav" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PREFIX" \
    -DARCNAV_MBM_VAMP_DEPENDENCIES="$VAMP_DEPS" -DARCNAV_BUILD_WORLD=OFF -DARCNAV_BUILD_DEMOS=OFF -DARCNAV_BUILD_TESTS=OFF '-DARCNAV_COMPONENTS=^(mbm)$' \
    >"$WORK/arcnav-configure.log" || { echo "build.sh: configuring arcnav_mbm failed: $WORK/arcnav-configure.log" >&2; exit 1; }
cmake --build "$WORK/arcnav" -j "$JOBS" --target arcnav_mbm
if [ ! -x "$WORK/arcnav/benchmarks/mbm/arcnav_mbm" ]; then
    echo "build.sh: arcnav_mbm was not built (see $WORK/arcnav-configure.log)" >&2
    exit 1
fi

echo "== the Panda problems"
/usr/bin/python3 "$ROOT/benchmarks/mbm/mbm_convert.py" "$PROBLEMS_TAR" -o "$WORK/problems_panda.json"
echo "Built. Run, e.g.:"
echo "  $WORK/arcnav/benchmarks/mbm/arcnav_mbm --problems-file $WORK/problems_panda.json --out mbm_out"
