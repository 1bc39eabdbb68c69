#include "engine/optimize/aggregate_objective.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/optimize/analytic_objectives.hpp"

namespace felis::optimize {
namespace {

// F = (c1, c2) whatever x is.
class ConstantObjective : public Objective {
 public:
  ConstantObjective(double f1, double f2, std::size_t dimension = 1)
      : f_{f1, f2}, dimension_(dimension) {}
  std::size_t dimension() const override { return dimension_; }
  Evaluation evaluate(const std::vector<double>&) const override { return f_; }

 private:
  Evaluation f_;
  std::size_t dimension_;
};

TEST(AggregateObjective, SumAddsEachObjective) {
  const AggregateObjective sum({std::make_shared<ConstantObjective>(1.0, 7.0),
                                std::make_shared<ConstantObjective>(4.0, 2.0)},
                               Aggregate::sum);
  const auto f = sum.evaluate({0.0});
  EXPECT_DOUBLE_EQ(f[0], 5.0);
  EXPECT_DOUBLE_EQ(f[1], 9.0);
}

TEST(AggregateObjective, WorstTakesEachObjectivesMaximumSeparately) {
  const AggregateObjective worst({std::make_shared<ConstantObjective>(1.0, 7.0),
                                  std::make_shared<ConstantObjective>(4.0, 2.0)},
                                 Aggregate::worst);
  const auto f = worst.evaluate({0.0});
  EXPECT_DOUBLE_EQ(f[0], 4.0);
  EXPECT_DOUBLE_EQ(f[1], 7.0);
}

TEST(AggregateObjective, PassesXToEveryPart) {
  // Schaffer at x = 1: (1, 1); twice summed: (2, 2).
  const AggregateObjective sum(
      {std::make_shared<SchafferObjective>(), std::make_shared<SchafferObjective>()},
      Aggregate::sum);
  const auto f = sum.evaluate({1.0});
  EXPECT_DOUBLE_EQ(f[0], 2.0);
  EXPECT_DOUBLE_EQ(f[1], 2.0);
}

TEST(AggregateObjective, RejectsEmptyAndMismatchedParts) {
  EXPECT_THROW(AggregateObjective({}, Aggregate::sum), std::invalid_argument);
  EXPECT_THROW(AggregateObjective({std::make_shared<ConstantObjective>(0, 0, 1),
                                   std::make_shared<ConstantObjective>(0, 0, 2)},
                                  Aggregate::sum),
               std::invalid_argument);
  // A one-objective part beside a two-objective one.
  EXPECT_THROW(AggregateObjective({std::make_shared<ConstantObjective>(0, 0, 1),
                                   std::make_shared<SphereObjective>(1)},
                                  Aggregate::sum),
               std::invalid_argument);
}

TEST(ParseAggregate, KnowsSumAndWorst) {
  EXPECT_EQ(parse_aggregate("sum"), Aggregate::sum);
  EXPECT_EQ(parse_aggregate("worst"), Aggregate::worst);
  EXPECT_THROW(parse_aggregate("mean"), std::invalid_argument);
}

}  // namespace
}  // namespace felis::optimize
