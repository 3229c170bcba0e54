#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Installs a build of this project into a temporary prefix, then configures, builds and runs the downstream
# example (tests/downstream) against the installed package with find_package(bitstar2). Then, with a second (fake)
# OMPL earlier on CMAKE_PREFIX_PATH: the package still links the OMPL it was built against, and a project that
# found the other OMPL itself is refused at configure time with a message that says so.
#   run.sh <build dir> <work dir> [cmake] [c++ compiler] [build type] [extra compile+link flags]
set -euo pipefail
BUILD_DIR=$1
WORK_DIR=$2
CMAKE=${3:-cmake}
CXX_COMPILER=${4:-c++}
BUILD_TYPE=${5:-Release}
EXTRA_FLAGS=${6:-}
SOURCE_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

rm -rf "$WORK_DIR"
mkdir -p "$WORK_DIR"
echo "== install $BUILD_DIR -> $WORK_DIR/prefix"
"$CMAKE" --install "$BUILD_DIR" --prefix "$WORK_DIR/prefix" >"$WORK_DIR/install.log"
test -f "$WORK_DIR/prefix/include/bitstar2/ompl/geometric/planners/bitstar2/BITstar2.h" ||
    { echo "BITstar2.h was not installed"; cat "$WORK_DIR/install.log"; exit 1; }

# configure_downstream <build dir> <prefix path> [cmake args...]
configure_downstream() {
    local dir=$1 prefixes=$2
    shift 2
    "$CMAKE" -S "$SOURCE_DIR" -B "$dir" \
        -DCMAKE_PREFIX_PATH="$prefixes" \
        -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
        -DCMAKE_CXX_COMPILER="$CXX_COMPILER" \
        -DCMAKE_CXX_FLAGS="$EXTRA_FLAGS" \
        -DCMAKE_EXE_LINKER_FLAGS="$EXTRA_FLAGS" "$@"
}

echo "== configure the downstream project against the installed package"
configure_downstream "$WORK_DIR/build" "$WORK_DIR/prefix"
echo "== build"
"$CMAKE" --build "$WORK_DIR/build" -j2
echo "== run"
"$WORK_DIR/build/app"

# A fake OMPL 0.0.1 that a plain find_package(ompl) on this prefix path picks first; compiling against it fails.
FAKE="$WORK_DIR/fake-ompl"
mkdir -p "$FAKE/share/ompl/cmake" "$FAKE/include/ompl"
echo '#error "compiled against the fake OMPL"' >"$FAKE/include/ompl/config.h"
cat >"$FAKE/share/ompl/cmake/omplConfig.cmake" <<FAKE_CONFIG
set(OMPL_FOUND TRUE)
set(OMPL_VERSION 0.0.1)
set(OMPL_INCLUDE_DIRS "$FAKE/include")
set(OMPL_LIBRARIES "")
FAKE_CONFIG
cat >"$FAKE/share/ompl/cmake/omplConfigVersion.cmake" <<'FAKE_VERSION'
set(PACKAGE_VERSION 0.0.1)
set(PACKAGE_VERSION_COMPATIBLE TRUE)
if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
    set(PACKAGE_VERSION_EXACT TRUE)
endif()
FAKE_VERSION

echo "== a second OMPL earlier on the prefix path: the package keeps the OMPL it was built against"
configure_downstream "$WORK_DIR/build-fake-first" "$FAKE;$WORK_DIR/prefix"
"$CMAKE" --build "$WORK_DIR/build-fake-first" -j2
"$WORK_DIR/build-fake-first/app"

echo "== a project that found the other OMPL itself is refused at configure time"
if configure_downstream "$WORK_DIR/build-mixed" "$FAKE;$WORK_DIR/prefix" -DDOWNSTREAM_FIND_OMPL_FIRST=ON \
    >"$WORK_DIR/mixed.log" 2>&1; then
    echo "configuring against two OMPLs succeeded; expected bitstar2 to refuse it"
    cat "$WORK_DIR/mixed.log"
    exit 1
fi
grep -q "ABI-bound" "$WORK_DIR/mixed.log" && grep -q "$FAKE/share/ompl/cmake" "$WORK_DIR/mixed.log" ||
    { echo "the refusal does not say which OMPLs clash:"; cat "$WORK_DIR/mixed.log"; exit 1; }
sed -n '/Reason given by package/,/Configuring incomplete/p' "$WORK_DIR/mixed.log"
echo "== downstream checks passed"
