// Little-endian byte appending and bounds-checked reading for the planner's
// binary formats (world model, driven paths, memory file). Values are copied
// bit-exactly, so a round trip is exact. A read past the end throws
// std::out_of_range; callers turn it into an error naming their file.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lagr::planner {

class ByteAppender {
 public:
  template <typename T>
    requires std::is_arithmetic_v<T>
  void Put(T v) {
    const char* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof(T));
  }
  template <typename T>
    requires std::is_arithmetic_v<T>
  void PutArray(const std::vector<T>& v) {
    Put<uint64_t>(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void PutString(std::string_view s) {
    Put<uint64_t>(s.size());
    out_.append(s.data(), s.size());
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class ByteCursor {
 public:
  explicit ByteCursor(std::string_view bytes) : bytes_(bytes) {}
  template <typename T>
    requires std::is_arithmetic_v<T>
  T Get() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <typename T>
    requires std::is_arithmetic_v<T>
  std::vector<T> GetArray() {
    const uint64_t n = Get<uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) throw std::out_of_range("array past end");
    std::vector<T> v(n);
    std::memcpy(v.data(), bytes_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  std::string GetString() {
    const uint64_t n = Get<uint64_t>();
    Need(n);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  size_t remaining() const { return bytes_.size() - pos_; }

 private:
  void Need(uint64_t n) const {
    if (n > bytes_.size() - pos_) throw std::out_of_range("read past end");
  }
  std::string_view bytes_;
  size_t pos_ = 0;
};

}  // namespace lagr::planner
