// What every fuzz target checks besides the sanitizers: bad input is a
// ConfigError, and nothing else. Any other exception escaping a decoder
// (std::out_of_range, std::invalid_argument, a yaml-cpp exception, ...) would
// reach the `lagr` program as "internal error", exit status 1, so it is a bug
// the fuzzer must report: this aborts with the exception's message.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "tools/common/config_error.h"

namespace lagr::fuzz {

template <typename F>
void ExpectOnlyConfigErrors(const char* what, F&& f) {
  try {
    f();
  } catch (const ConfigError&) {
    // Bad input, reported as it should be.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s threw a non-ConfigError: %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace lagr::fuzz
