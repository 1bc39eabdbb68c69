#include "engine/reflex/muscle_layout.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace felis::reflex {
namespace {

TEST(MuscleLayout, FlatOrderIsForelimbsThenHindlimbs) {
  EXPECT_EQ(kNumMuscles, 20);
  EXPECT_EQ(first_muscle(kLF), 0);
  EXPECT_EQ(first_muscle(kRF), 6);
  EXPECT_EQ(first_muscle(kLH), 12);
  EXPECT_EQ(first_muscle(kRH), 16);
  EXPECT_EQ(flat_muscle_label(0), "LF_SF");
  EXPECT_EQ(flat_muscle_label(5), "LF_WE");
  EXPECT_EQ(flat_muscle_label(6), "RF_SF");
  EXPECT_EQ(flat_muscle_label(12), "LH_IP");
  EXPECT_EQ(flat_muscle_label(14), "LH_BFP");
  EXPECT_EQ(flat_muscle_label(19), "RH_VA");
  std::set<std::string> labels;
  for (int i = 0; i < kNumMuscles; ++i) labels.insert(flat_muscle_label(i));
  EXPECT_EQ(labels.size(), 20u);
  EXPECT_THROW(flat_muscle_label(20), std::out_of_range);
}

TEST(MuscleLayout, NeighbourLegsFollowThePaper) {
  // Hindlimb LH: A contralateral hindlimb RH, B ipsilateral forelimb LF, C contralateral forelimb
  // RF.
  EXPECT_EQ(neighbour_legs(kLH).A, kRH);
  EXPECT_EQ(neighbour_legs(kLH).B, kLF);
  EXPECT_EQ(neighbour_legs(kLH).C, kRF);
  EXPECT_EQ(neighbour_legs(kRH).A, kLH);
  EXPECT_EQ(neighbour_legs(kRH).B, kRF);
  EXPECT_EQ(neighbour_legs(kRH).C, kLF);
  // Forelimb analogue: RF contralateral forelimb, LH ipsilateral hindlimb, RH contralateral
  // hindlimb.
  EXPECT_EQ(neighbour_legs(kLF).A, kRF);
  EXPECT_EQ(neighbour_legs(kLF).B, kLH);
  EXPECT_EQ(neighbour_legs(kLF).C, kRH);
  EXPECT_EQ(neighbour_legs(kRF).A, kLF);
  EXPECT_EQ(neighbour_legs(kRF).B, kRH);
  EXPECT_EQ(neighbour_legs(kRF).C, kLH);
}

}  // namespace
}  // namespace felis::reflex
