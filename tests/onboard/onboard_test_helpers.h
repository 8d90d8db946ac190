// Shared by the onboard tests.
#pragma once

#include <string>

#include "tools/common/config_error.h"

namespace lagr::onboard::testing {

// The message of the ConfigError `f` throws, or "no error".
template <typename F>
std::string ConfigErrorOf(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace lagr::onboard::testing
