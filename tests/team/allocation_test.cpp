// The team's allocation (allocation.h): the exact method against exhaustive enumeration, the
// fast one never better than the exact one and always a valid answer.
#include "team/allocation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "sanitized.h"
#include "team/seeded_costs.h"

namespace uav::team {
namespace {

using Routes = std::vector<std::vector<size_t>>;

LegCosts randomCosts(uint32_t seed, size_t uavs, size_t targets, bool holes) {
  return test::seededCosts(seed, uavs, targets, 100.0, holes);  // a 100 km square
}

/// Every way to give each target to a UAV at a place in its route, or to none.
struct Exhaustive {
  const LegCosts& c;
  Objective o;
  size_t bestServed = 0;
  double bestValue = 0.0;

  void search(size_t t, Routes& routes, size_t served) {
    if (t == c.targets()) {
      const double v = evaluate(c, o, routes);
      if (!std::isfinite(v)) return;
      if (served > bestServed || (served == bestServed && v < bestValue)) {
        bestServed = served;
        bestValue = v;
      }
      return;
    }
    search(t + 1, routes, served);  // not served
    for (auto& r : routes)
      for (size_t at = 0; at <= r.size(); ++at) {
        r.insert(r.begin() + static_cast<std::ptrdiff_t>(at), t);
        search(t + 1, routes, served + 1);
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(at));
      }
  }
};

size_t served(const Allocation& a) {
  size_t n = 0;
  for (const auto& r : a.routes) n += r.size();
  return n;
}

/// Each target once, in a route or unassigned, and the value what the routes give.
void expectValid(const LegCosts& c, Objective o, const Allocation& a) {
  ASSERT_EQ(a.routes.size(), c.uavs());
  std::vector<int> seen(c.targets(), 0);
  for (const auto& r : a.routes)
    for (size_t t : r) ++seen[t];
  for (size_t t : a.unassigned) ++seen[t];
  for (size_t t = 0; t < c.targets(); ++t) EXPECT_EQ(seen[t], 1) << "target " << t;
  EXPECT_DOUBLE_EQ(a.value, evaluate(c, o, a.routes));
  EXPECT_TRUE(std::isfinite(a.value));
}

TEST(Allocation, ExactEqualsExhaustiveEnumerationOnTwoHundredSeededInstances) {
  const int cases = volumeCases(200);
  for (int i = 0; i < cases; ++i) {
    const size_t uavs = 1 + i % 3, targets = 1 + (i / 3) % 6;
    const bool holes = i % 2 == 1;
    const LegCosts c = randomCosts(static_cast<uint32_t>(1000 + i), uavs, targets, holes);
    for (Objective o : {Objective::TotalCost, Objective::Makespan}) {
      SCOPED_TRACE(std::to_string(i) + " " + std::string(toString(o)) + ", " +
                   std::to_string(uavs) + " x " + std::to_string(targets));
      Exhaustive oracle{c, o};
      Routes empty(uavs);
      oracle.search(0, empty, 0);
      const Allocation exact = allocateExact(c, o);
      expectValid(c, o, exact);
      EXPECT_EQ(served(exact), oracle.bestServed);
      EXPECT_NEAR(exact.value, oracle.bestValue, 1e-9 * std::max(1.0, oracle.bestValue));
    }
  }
}

TEST(Allocation, ExactEqualsExhaustiveAtFourUavsAndEightTargets) {
  for (int i = 0; i < (kSanitizedBuild ? 1 : 3); ++i) {
    const LegCosts c = randomCosts(static_cast<uint32_t>(77 + i), 4, 8, false);
    for (Objective o : {Objective::TotalCost, Objective::Makespan}) {
      Exhaustive oracle{c, o};
      Routes empty(4);
      oracle.search(0, empty, 0);
      const Allocation exact = allocateExact(c, o);
      EXPECT_EQ(served(exact), 8u);
      EXPECT_NEAR(exact.value, oracle.bestValue, 1e-9 * oracle.bestValue) << toString(o);
    }
  }
}

TEST(Allocation, FastIsValidAndNeverBeatsTheExactOptimum) {
  const int cases = volumeCases(200);
  int equal = 0;
  for (int i = 0; i < cases; ++i) {
    const size_t uavs = 1 + i % 4, targets = 1 + (i / 4) % 10;
    const LegCosts c = randomCosts(static_cast<uint32_t>(5000 + i), uavs, targets, i % 3 == 0);
    for (Objective o : {Objective::TotalCost, Objective::Makespan}) {
      const Allocation exact = allocateExact(c, o), fast = allocateFast(c, o);
      expectValid(c, o, fast);
      ASSERT_LE(served(fast), served(exact));
      if (served(fast) == served(exact)) {
        EXPECT_GE(fast.value, exact.value * (1 - 1e-12)) << i;
        equal += fast.value <= exact.value * (1 + 1e-9);
      }
    }
  }
  // Not a guarantee, a smoke alarm: insertion and local search find the optimum on most of
  // these small instances (bench_team measures the gap on larger ones).
  EXPECT_GE(equal, cases);  // at least half of the 2 x cases answers
}

TEST(Allocation, OneUavVisitsTargetsInItsCheapestOrderAndUnreachableOnesAreLeftOut) {
  // On a line: start at 0, targets at 30, 10, 20 (indices 0, 1, 2); target 3 unreachable.
  const double at[4] = {30, 10, 20, 0};
  LegCosts c(1, 4);
  for (size_t to = 0; to < 3; ++to) {
    c.setLeg(0, LegCosts::kStart, to, at[to]);
    for (size_t from = 0; from < 3; ++from)
      if (from != to) c.setLeg(0, from, to, std::abs(at[to] - at[from]));
  }
  for (const Allocation& a :
       {allocateExact(c, Objective::TotalCost), allocateFast(c, Objective::TotalCost)}) {
    EXPECT_EQ(a.routes[0], (std::vector<size_t>{1, 2, 0}));
    EXPECT_EQ(a.unassigned, (std::vector<size_t>{3}));
    EXPECT_DOUBLE_EQ(a.value, 30.0);
  }
}

TEST(Allocation, MakespanSplitsTheWorkWhereTotalCostChainsIt) {
  // Two UAVs at the origin, targets A (100, 0) and B (100, 20): one UAV flying both costs
  // 100 + 20 = 120 in all, one each 100 + 102 = 202 in all but hits the last at 102, not 120.
  LegCosts c(2, 2);
  const double toB = std::hypot(100.0, 20.0);
  for (size_t u = 0; u < 2; ++u) {
    c.setLeg(u, LegCosts::kStart, 0, 100.0);
    c.setLeg(u, LegCosts::kStart, 1, toB);
    c.setLeg(u, 0, 1, 20.0);
    c.setLeg(u, 1, 0, 20.0);
  }
  for (const Allocation& total :
       {allocateExact(c, Objective::TotalCost), allocateFast(c, Objective::TotalCost)}) {
    EXPECT_DOUBLE_EQ(total.value, 120.0);
    EXPECT_EQ(total.routes[0].size() + total.routes[1].size(), 2u);
    EXPECT_TRUE(total.routes[0].empty() || total.routes[1].empty());
  }
  for (const Allocation& span :
       {allocateExact(c, Objective::Makespan), allocateFast(c, Objective::Makespan)}) {
    EXPECT_DOUBLE_EQ(span.value, toB);
    EXPECT_EQ(span.routes[0].size(), 1u);
    EXPECT_EQ(span.routes[1].size(), 1u);
  }
}

TEST(Allocation, ExactRefusesMoreTargetsThanItCanEnumerateAndAutoFallsBackToFast) {
  const LegCosts big = randomCosts(3, 3, kExactMaxTargets + 1, false);
  EXPECT_THROW(allocateExact(big, Objective::TotalCost), std::invalid_argument);
  const Allocation a = allocate(big, Objective::TotalCost);
  expectValid(big, Objective::TotalCost, a);
  EXPECT_EQ(served(a), kExactMaxTargets + 1);
  const LegCosts small = randomCosts(4, 2, 5, false);
  EXPECT_DOUBLE_EQ(allocate(small, Objective::Makespan).value,
                   allocateExact(small, Objective::Makespan).value);
}

TEST(Allocation, TheSameCostsGiveTheSameAnswer) {
  const LegCosts c = randomCosts(9, 4, 10, true);
  for (Objective o : {Objective::TotalCost, Objective::Makespan}) {
    EXPECT_EQ(allocateExact(c, o).routes, allocateExact(c, o).routes);
    EXPECT_EQ(allocateFast(c, o).routes, allocateFast(c, o).routes);
  }
}

}  // namespace
}  // namespace uav::team

namespace uav::team {
namespace {

TEST(Allocation, NoUavsServeNothingAndNoTargetsCostNothing) {
  const LegCosts none(0, 3);
  for (const Allocation& a :
       {allocateExact(none, Objective::TotalCost), allocateFast(none, Objective::Makespan)}) {
    EXPECT_TRUE(a.routes.empty());
    EXPECT_EQ(a.unassigned, (std::vector<size_t>{0, 1, 2}));
    EXPECT_EQ(a.value, 0.0);
  }
  const LegCosts idle(2, 0);
  const Allocation a = allocate(idle, Objective::Makespan);
  EXPECT_EQ(a.routes, Routes(2));
  EXPECT_EQ(a.value, 0.0);
}

}  // namespace
}  // namespace uav::team
