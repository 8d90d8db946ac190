// ByteWriter / ByteReader: exact round trips, the wire layout the file formats
// rely on (little-endian, u64 length before vectors and strings, raw bytes
// without one), and reads past the end that throw.
#include "tools/common/byte_codec.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lagr {
namespace {

TEST(ByteCodecTest, ScalarsVectorsAndStringsRoundTripExactly) {
  ByteWriter w;
  w.Put<double>(0.1);
  w.Put<double>(-std::numeric_limits<double>::denorm_min());
  w.Put<int32_t>(-7);
  w.PutVector(std::vector<float>{1.5f, std::nextafter(1.0f, 2.0f)});
  w.PutString("world_model");
  ByteReader r(w.bytes());
  EXPECT_EQ(r.Get<double>(), 0.1);
  EXPECT_EQ(r.Get<double>(), -std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(r.Get<int32_t>(), -7);
  EXPECT_EQ(r.GetVector<float>(), (std::vector<float>{1.5f, std::nextafter(1.0f, 2.0f)}));
  EXPECT_EQ(r.GetString(), "world_model");
  EXPECT_TRUE(r.at_end());
}

TEST(ByteCodecTest, LayoutIsLittleEndianWithU64Lengths) {
  ByteWriter w;
  w.Put<uint32_t>(0x04030201u);
  w.PutString("ab");
  EXPECT_EQ(w.bytes(), (std::vector<uint8_t>{1, 2, 3, 4, 2, 0, 0, 0, 0, 0, 0, 0, 'a', 'b'}));
}

TEST(ByteCodecTest, RawBytesHaveNoLength) {
  ByteWriter w;
  w.PutRaw("LAGR");
  w.Put<uint8_t>(9);
  EXPECT_EQ(w.TakeString(), std::string("LAGR\x09", 5));
  EXPECT_TRUE(w.bytes().empty()) << "TakeString leaves the writer empty";
}

TEST(ByteCodecTest, ReadsFromAString) {
  ByteWriter w;
  w.Put<uint64_t>(42);
  w.PutString("x");
  const std::string s = w.TakeString();
  ByteReader r(std::string_view{s});
  EXPECT_EQ(r.Get<uint64_t>(), 42u);
  EXPECT_EQ(r.GetString(), "x");
  EXPECT_EQ(r.remaining(), 0u);
}

TEST(ByteCodecTest, ReadingPastTheEndThrows) {
  ByteWriter w;
  w.Put<uint16_t>(1);
  ByteReader r(w.bytes());
  EXPECT_THROW(r.Get<uint32_t>(), std::out_of_range);
}

TEST(ByteCodecTest, AVectorLongerThanTheDataThrows) {
  ByteWriter w;
  w.Put<uint64_t>(1'000'000);  // claims a million floats
  w.Put<float>(1.0f);
  ByteReader r(w.bytes());
  EXPECT_THROW(r.GetVector<float>(), std::out_of_range);
}

}  // namespace
}  // namespace lagr
