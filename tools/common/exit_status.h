// The exit statuses of the `lagr` program, in one place (the README's "The
// program" and `lagr --help` list them). A script that runs lagr can tell bad
// input from a failed check from a broken disk.
#pragma once

namespace lagr {

enum ExitStatus : int {
  kExitOk = 0,
  kExitInternalError = 1,     // a bug: please report it
  kExitBadInput = 2,          // ConfigError: a file or the command line, named with line and key
  kExitCheckFailed = 3,       // `lagr replay` did not reproduce the run; a sweep's expectation failed
  kExitCellsIncomplete = 4,   // a sweep cell failed, timed out or is missing
  kExitOutputFailed = 5,      // IoError: an output could not be written, named
};

}  // namespace lagr
