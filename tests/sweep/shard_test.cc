// --shard K/N: parsing and that the shards partition the cases.
#include "sweep/shard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ahcsim {
namespace {

TEST(Shard, ParsesAndPartitionsRoundRobin) {
  const Shard a = ParseShard("1/3"), b = ParseShard("2/3"), c = ParseShard("3/3");
  EXPECT_EQ(b.k, 2u);
  EXPECT_EQ(b.n, 3u);
  for (std::size_t i = 0; i < 20; ++i)
    EXPECT_EQ(a.Contains(i) + b.Contains(i) + c.Contains(i), 1) << i;
  EXPECT_TRUE(a.Contains(0));
  EXPECT_TRUE(b.Contains(1));
  EXPECT_TRUE(c.Contains(5));
  EXPECT_EQ(c.Text(), "3/3");
  EXPECT_TRUE(ParseShard("1/1").Contains(7));
}

TEST(Shard, RefusesMalformedAndOutOfRange) {
  for (const char* bad :
       {"", "1", "0/2", "3/2", "1/0", "a/2", "1/2/3", "-1/2", "1 /2", "1/100001"}) {
    try {
      ParseShard(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("valid: K/N with 1 <= K <= N"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace ahcsim
