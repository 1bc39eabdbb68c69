#include "engine/reflex/delay_line.hpp"

#include <gtest/gtest.h>

namespace felis::reflex {
namespace {

TEST(DelayLine, ZeroDelayPassesThrough) {
  DelayLine line;
  EXPECT_DOUBLE_EQ(line.push(1.5), 1.5);
  EXPECT_DOUBLE_EQ(line.push(-2.0), -2.0);
}

TEST(DelayLine, DelaysByNSamplesAndPrimesWithFirstValue) {
  DelayLine line(3);
  // Inputs 10, 11, 12, 13, 14: outputs are the input 3 samples earlier, the first value before.
  EXPECT_DOUBLE_EQ(line.push(10.0), 10.0);
  EXPECT_DOUBLE_EQ(line.push(11.0), 10.0);
  EXPECT_DOUBLE_EQ(line.push(12.0), 10.0);
  EXPECT_DOUBLE_EQ(line.push(13.0), 10.0);
  EXPECT_DOUBLE_EQ(line.push(14.0), 11.0);
  EXPECT_DOUBLE_EQ(line.push(15.0), 12.0);
  line.reset();
  EXPECT_DOUBLE_EQ(line.push(7.0), 7.0);
  EXPECT_DOUBLE_EQ(line.push(8.0), 7.0);
}

TEST(DelayLine, SamplesFromSeconds) {
  EXPECT_EQ(delay_in_samples(0.020, 0.001), 20);  // Geyer's long-loop delay at 1 kHz
  EXPECT_EQ(delay_in_samples(0.005, 0.005), 1);
  EXPECT_EQ(delay_in_samples(0.0, 0.001), 0);
  EXPECT_THROW(delay_in_samples(0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(DelayLine(-1), std::invalid_argument);
}

}  // namespace
}  // namespace felis::reflex
