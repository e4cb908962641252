#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer: configures build-asan/ (GCC,
# RelWithDebInfo, -fsanitize=address,undefined), builds everything, and runs the default test labels. Any report
# (heap or stack overflow, use after free, a leak at exit, signed overflow, a misaligned or null access, a bad
# shift or cast...) halts the process that made it, so its test fails; the report is in the test's output
# (build-asan/Testing/Temporary/LastTest.log). Child processes (the swesph binary the regression tests start)
# inherit the options.
#   tools/sanitize.sh              build and run the tests, one at a time
#   SWESPH_SANITIZE_JOBS=2 tools/sanitize.sh    build and test with two jobs
# Slow: several times the time of the ordinary suite (measured figure in the README).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs="${SWESPH_SANITIZE_JOBS:-1}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-asan -j"$jobs"

# halt_on_error: the first report ends the process (UBSan would otherwise print and carry on). The labels are the
# default run's (extremes in their bounded form included); the long studies, the benchmarks and the optional QGIS
# check are left out, as there.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
cd build-asan
ctest --output-on-failure -j"$jobs" -LE "verification_full|benchmark|qgis"
