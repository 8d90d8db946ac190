// ByteWriter / ByteReader: a minimal little-endian binary codec for lagr's own
// file formats (robot logs, memory files, learner state). Values are written
// bit-exactly (doubles as their IEEE-754 bits), so a round trip is exact.
// A read past the end throws std::out_of_range, which callers
// turn into a message naming their file ("truncated"). Bytes go in and out as
// std::vector<uint8_t> or, for formats kept in std::string, as chars.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace lagr {

class ByteWriter {
 public:
  template <typename T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
  void Put(T value) {
    static_assert(std::endian::native == std::endian::little, "lagr formats are little-endian");
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void PutBytes(std::span<const uint8_t> data) {
    Put<uint64_t>(data.size());
    bytes_.insert(bytes_.end(), data.begin(), data.end());
  }
  void PutString(std::string_view s) {
    PutBytes({reinterpret_cast<const uint8_t*>(s.data()), s.size()});
  }
  template <typename T>
    requires std::is_arithmetic_v<T>
  void PutVector(const std::vector<T>& v) {
    Put<uint64_t>(v.size());
    const auto* p = reinterpret_cast<const uint8_t*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  // Appends the bytes as they are, with no length in front (magic numbers,
  // payloads whose length a table elsewhere gives).
  void PutRaw(std::string_view raw) {
    const auto* p = reinterpret_cast<const uint8_t*>(raw.data());
    bytes_.insert(bytes_.end(), p, p + raw.size());
  }

  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t> TakeBytes() { return std::move(bytes_); }
  std::string TakeString() {
    std::string out(bytes_.begin(), bytes_.end());
    bytes_.clear();
    return out;
  }

 private:
  std::vector<uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const uint8_t> data) : data_(data) {}
  explicit ByteReader(std::string_view data)
      : data_(reinterpret_cast<const uint8_t*>(data.data()), data.size()) {}

  template <typename T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
  T Get() {
    Need(sizeof(T));
    T value;
    std::memcpy(&value, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::vector<uint8_t> GetBytes() {
    const uint64_t n = Get<uint64_t>();
    Need(n);
    std::vector<uint8_t> out(data_.begin() + pos_, data_.begin() + pos_ + n);
    pos_ += n;
    return out;
  }
  std::string GetString() {
    const auto b = GetBytes();
    return std::string(b.begin(), b.end());
  }
  template <typename T>
    requires std::is_arithmetic_v<T>
  std::vector<T> GetVector() {
    const uint64_t n = Get<uint64_t>();
    if (n > remaining() / sizeof(T)) throw std::out_of_range("truncated data");
    std::vector<T> v(n);
    // An empty vector's data() may be null, which memcpy must not be given even for 0 bytes.
    if (n > 0) std::memcpy(v.data(), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }

  std::size_t remaining() const { return data_.size() - pos_; }
  bool at_end() const { return pos_ == data_.size(); }

 private:
  void Need(uint64_t n) const {
    if (n > remaining()) throw std::out_of_range("truncated data");
  }

  std::span<const uint8_t> data_;
  std::size_t pos_ = 0;
};

}  // namespace lagr
