// Hashes for checksums and digests, each written once: FNV-1a 64 (digests of
// what a run produced, checksums of small sections) and CRC-32 (IEEE, the
// checksum of the memory file's body).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace lagr {

// FNV-1a, 64 bits, fed incrementally: Fnv1a64 h; h.Add(&x, sizeof x); h.value().
class Fnv1a64 {
 public:
  static constexpr uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  static constexpr uint64_t kPrime = 0x100000001b3ULL;

  void Add(const void* data, std::size_t size) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      value_ ^= p[i];
      value_ *= kPrime;
    }
  }
  // The bytes of a trivially copyable value, as they lie in memory.
  template <typename T>
  void AddValue(const T& value) { Add(&value, sizeof(T)); }
  uint64_t value() const { return value_; }

  static uint64_t Of(std::span<const uint8_t> bytes) {
    Fnv1a64 h;
    h.Add(bytes.data(), bytes.size());
    return h.value();
  }

 private:
  uint64_t value_ = kOffsetBasis;
};

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zlib's crc32().
uint32_t Crc32(std::string_view bytes);

}  // namespace lagr
