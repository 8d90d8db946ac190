// ForEachIndexConcurrently: fn(0) .. fn(n - 1) side by side, index 0 on the
// calling thread and each other index on a thread of its own; returns when all
// are done and rethrows the first exception by index. For a handful of large,
// independent work items per camera tick (one per stereo pair), where a thread
// start (tens of microseconds) is noise; each fn(k) must touch only its own
// outputs, so results are the same as one after the other.
#pragma once

#include <cstddef>
#include <future>
#include <vector>

namespace lagr {

template <typename Fn>
void ForEachIndexConcurrently(std::size_t n, Fn&& fn) {
  if (n == 0) return;
  std::vector<std::future<void>> others;
  others.reserve(n - 1);
  for (std::size_t k = 1; k < n; ++k) others.push_back(std::async(std::launch::async, [&fn, k] { fn(k); }));
  std::exception_ptr first;
  try {
    fn(std::size_t{0});
  } catch (...) {
    first = std::current_exception();
  }
  for (auto& f : others) {  // wait for every one before anything goes out of scope
    try {
      f.get();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
}

}  // namespace lagr
