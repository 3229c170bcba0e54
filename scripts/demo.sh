#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the ARC Nav demo.
# Extra arguments go to the demo (see --help).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/install-deps.sh"
"$ROOT/scripts/build.sh" "$ROOT/build" -DCMAKE_BUILD_TYPE=Release
exec "$ROOT/build/demos/cli/arcnav" demo "$@"
