#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/, GCC) and
# runs the whole test suite once under them: a heap error, a leak in the project's code or
# undefined behaviour fails the test that hit it. Leaks inside third-party libraries that the
# project cannot free (Mesa's llvmpipe, fontconfig) are suppressed by tests/sanitizer/lsan.supp.
# Not part of .ci/run: about 4x the default build and test time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-asan"
"$root/scripts/install_deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORCESIM_SANITIZE=ON -DFORCESIM_BUILD_BENCHMARKS=OFF
cmake --build "$build" -j "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 1800
