// IoError: an output lagr could not write (a file, a folder, a robot log), as
// opposed to bad input (ConfigError). Its message names the path and the
// system's reason, e.g.
//   out/results.json: cannot write: No space left on device
// The `lagr` program turns it into that message on stderr and exit status 5
// (the statuses: README "The program").
#pragma once

#include <stdexcept>
#include <string>

namespace lagr {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lagr
