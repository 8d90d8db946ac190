# Sourced before running anything from a sanitized build (.ci/run,
# docs/fuzzing.md): every report stops the process with a failing status, and
# LeakSanitizer runs at exit with the suppressions beside this file.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
unset here
