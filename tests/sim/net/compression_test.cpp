#include "sim/net/compression.hpp"

#include <string>

#include <gtest/gtest.h>

namespace hamr::sim::net {
namespace {

TEST(CompressionTest, EachDatagramIsOneZlibStreamEndedBySyncFlush) {
  const std::string message("(sense_body 0 (view_mode high normal))\0", 39);
  const std::string packed = compress(message, 6);
  ASSERT_GE(packed.size(), 6U);
  // zlib header for the default window and level 6, then the empty stored
  // block a sync flush ends with.
  EXPECT_EQ(static_cast<unsigned char>(packed[0]), 0x78);
  EXPECT_EQ(static_cast<unsigned char>(packed[1]), 0x9c);
  EXPECT_EQ(packed.substr(packed.size() - 4), std::string("\0\0\xff\xff", 4));
  EXPECT_EQ(decompress(packed), message);
}

TEST(CompressionTest, LevelsZeroToNineRoundTrip) {
  const std::string message = "(see 12 ((f c) 10.5 -3) ((b) 4.1 20 0.1 0.2))";
  for (int level = 0; level <= 9; ++level) {
    EXPECT_EQ(decompress(compress(message, level)), message) << level;
  }
}

TEST(CompressionTest, PlainTextIsNotAZlibStream) {
  EXPECT_FALSE(decompress("(dash 100)").has_value());
  EXPECT_FALSE(decompress("").has_value());
  EXPECT_FALSE(decompress(std::string("\x78\x9c garbage", 10)).has_value());
}

TEST(CompressionTest, InflationIsBounded) {
  // 1 MB of zeros squeezes into about a kilobyte; only a bounded prefix of
  // it is ever inflated.
  const std::string bomb = compress(std::string(1 << 20, '\0'), 9);
  const auto inflated = decompress(bomb);
  ASSERT_TRUE(inflated.has_value());
  EXPECT_LE(inflated->size(), 5U * 8192U);
}

}  // namespace
}  // namespace hamr::sim::net
