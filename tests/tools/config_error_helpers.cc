#include "tests/tools/config_error_helpers.h"

#include "tools/common/config_error.h"

namespace lagr {

std::string ConfigErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace lagr
