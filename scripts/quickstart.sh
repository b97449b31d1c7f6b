#!/usr/bin/env bash
# Fresh Debian 12 -> installed, built, and the default scenario run (output in runs/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
"$root/build/scenarios/icub_forcesim_run" run --output "$root/runs" "$@"
