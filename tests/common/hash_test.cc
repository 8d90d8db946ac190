#include "tools/common/hash.h"

#include <string_view>

#include <gtest/gtest.h>

#include "tools/common/seed_stream.h"

namespace lagr {
namespace {

TEST(Crc32Test, MatchesTheStandardCheckValue) { EXPECT_EQ(Crc32("123456789"), 0xCBF43926u); }

TEST(Fnv1a64Test, MatchesPublishedVectors) {
  // Published FNV-1a 64 test vectors: "" is the offset basis, "a" and "foobar".
  EXPECT_EQ(Fnv1a64().value(), 0xcbf29ce484222325ULL);
  const std::string_view a = "a", foobar = "foobar";
  Fnv1a64 h;
  h.Add(a.data(), a.size());
  EXPECT_EQ(h.value(), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64::Of({reinterpret_cast<const uint8_t*>(foobar.data()), foobar.size()}), 0x85944171f73967e8ULL);
}

TEST(Fnv1a64Test, IncrementalEqualsWhole) {
  const std::string_view s = "camera tick";
  Fnv1a64 parts;
  parts.Add(s.data(), 4);
  parts.Add(s.data() + 4, s.size() - 4);
  EXPECT_EQ(parts.value(), Fnv1a64::Of({reinterpret_cast<const uint8_t*>(s.data()), s.size()}));
}

TEST(SeedStreamTest, SplitMix64MatchesTheReferenceSequence) {
  // Vigna's splitmix64 from state 0: its first output is SplitMix64(0).
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(MixSeed(0, 0), SplitMix64(0));
}

TEST(SeedStreamTest, SaltsGiveDistinctStreams) {
  EXPECT_NE(MixSeed(7, 1), MixSeed(7, 2));
  EXPECT_NE(MixSeed(7, 1), MixSeed(8, 1));
  auto a = SeededStream(7, 1), b = SeededStream(7, 1);
  EXPECT_EQ(a(), b());
}

}  // namespace
}  // namespace lagr
