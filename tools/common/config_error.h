// ConfigError: the one exception type for bad input files (worlds, vehicle and
// module configuration, memory files, logs). Its message names the file, the
// line and the key, e.g.
//   worlds/field.yaml:12:7: terrain.resolution_m: 0 is out of range (0, 5]
// The `lagr` program turns it into that message on stderr and exit status 2.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace lagr {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Called in a catch block around code that reads what `file` held: rethrows
// a ConfigError or std::invalid_argument as a ConfigError that names the file
// (unless its message already starts with it); anything else goes on as it is.
[[noreturn]] inline void RethrowNamingFile(const std::string& file) {
  try {
    throw;
  } catch (const ConfigError& e) {
    if (std::string(e.what()).rfind(file + ":", 0) == 0) throw;
    throw ConfigError(file + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file + ": " + e.what());
  }
}

}  // namespace lagr
