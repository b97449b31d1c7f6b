#!/usr/bin/env bash
# Runs the whole test suite once under AddressSanitizer and UndefinedBehaviorSanitizer: clang,
# the same build as scripts/fuzz.sh (build-fuzz/, FORCESIM_FUZZ=ON, which also replays the fuzz
# corpus through libFuzzer). A heap error, a leak in the project's code or undefined behaviour
# fails the test that hit it; leaks that third-party libraries keep until exit (Mesa's llvmpipe,
# fontconfig) are suppressed by tests/sanitizer/lsan.supp. Not part of .ci/run: the sanitized
# build and tests take several times the default ones. (FORCESIM_SANITIZE=ON gives the same
# sanitizers with GCC, without the fuzzers.)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
"$root/scripts/sanitized_build.sh"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" --timeout 3000
