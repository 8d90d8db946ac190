// The message of the ConfigError a call throws, for the tests of config files.
#pragma once

#include <functional>
#include <string>

namespace lagr {

// The ConfigError's message, or "no error" when `f` returns.
std::string ConfigErrorOf(const std::function<void()>& f);

}  // namespace lagr
