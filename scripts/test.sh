#!/usr/bin/env bash
# Installs dependencies, builds, and runs the whole test suite (ctest); then builds again with
# AddressSanitizer and UndefinedBehaviorSanitizer (build-sanitize/) and runs the suite there,
# the fuzz pass over every reader and config parser included, so any memory error, undefined
# behaviour or leak of ours fails it. FLOWCAVE_SANITIZE=0 skips the second round.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DFLOWCAVE_BUILD_TESTS=ON
(cd build && ctest --output-on-failure --parallel "$(nproc)")
if [[ "${FLOWCAVE_SANITIZE:-1}" != 0 ]]; then
  echo "test: the suite again under AddressSanitizer and UndefinedBehaviorSanitizer"
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLOWCAVE_SANITIZE=ON -DFLOWCAVE_BUILD_TESTS=ON >/dev/null
  cmake --build build-sanitize --parallel "$(nproc)"
  # Leaks inside the GL driver, MPI and the window system are theirs, not ours (suppressed).
  # intercept_tls_get_addr=0: GCC 12's __tls_get_addr interceptor takes a dynamic TLS block
  # whose address is 16 past a page boundary for a pre-2.25 glibc block with a header and
  # records the two words before it as a range, so now and then LeakSanitizer's tracer dies
  # scanning garbage at exit ("Tracer caught signal 11", google/sanitizers#1322; fixed in
  # GCC 14). The cost: dynamic TLS is not scanned for roots, and no test of ours needs it.
  export ASAN_OPTIONS="abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1:intercept_tls_get_addr=0"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  (cd build-sanitize && ctest --output-on-failure --parallel "$(nproc)")
fi
