// ConfigError: the one exception type for bad input files (worlds, vehicle and
// module configuration, memory files, logs). Its message names the file, the
// line and the key, e.g.
//   worlds/field.yaml:12:7: terrain.resolution_m: 0 is out of range (0, 5]
// The `lagr` program turns it into that message on stderr and exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace lagr {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lagr
