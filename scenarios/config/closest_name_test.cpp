#include "scenarios/config/closest_name.hpp"

#include <gtest/gtest.h>

namespace felis::config {
namespace {

TEST(EditDistance, SwapOfNeighbouringLettersCostsOne) {
  EXPECT_EQ(edit_distance("duratoin", "duration"), 1);
}

TEST(EditDistance, ClassicKittenSittingIsThree) {
  // k->s, e->i, insert g.
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(EditDistance, IgnoresCaseAndCountsInsertions) {
  EXPECT_EQ(edit_distance("Duration", "duration"), 0);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("frction", "friction"), 1);
}

TEST(ClosestName, SuggestsThePlausibleTypo) {
  EXPECT_EQ(closest_name("duratoin", {"model", "duration", "params"}), "duration");
}

TEST(ClosestName, StaysSilentWhenNothingIsClose) {
  EXPECT_FALSE(closest_name("xyz", {"duration", "model"}).has_value());
  // One letter replaced by another is distance 1, which is not less than the length 1.
  EXPECT_FALSE(closest_name("x", {"y"}).has_value());
}

}  // namespace
}  // namespace felis::config
