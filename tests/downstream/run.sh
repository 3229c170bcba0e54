#!/usr/bin/env bash
# Installs a build of this project into a temporary prefix, then configures, builds and runs the downstream
# example (tests/downstream) against the installed package with find_package(bitstar2).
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

echo "== configure the downstream project against the installed package"
"$CMAKE" -S "$SOURCE_DIR" -B "$WORK_DIR/build" \
    -DCMAKE_PREFIX_PATH="$WORK_DIR/prefix" \
    -DCMAKE_BUILD_TYPE="$BUILD_TYPE" \
    -DCMAKE_CXX_COMPILER="$CXX_COMPILER" \
    -DCMAKE_CXX_FLAGS="$EXTRA_FLAGS" \
    -DCMAKE_EXE_LINKER_FLAGS="$EXTRA_FLAGS"
echo "== build"
"$CMAKE" --build "$WORK_DIR/build" -j2
echo "== run"
"$WORK_DIR/build/app"
