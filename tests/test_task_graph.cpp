// The analysis's step graph (common/task_graph.hpp): a step starts only after its
// prerequisites have ended, on any number of threads; both workers are busy when two steps
// are ready; one thread runs the steps in the order added; a failure is rethrown, and no step
// starts after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/task_graph.hpp"

namespace {
void busy(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }
}  // namespace

TEST(TaskGraph, AStepStartsAfterItsPrerequisitesEnd) {
  // A diamond and a chain beside it: a -> {b, c} -> d, e -> f.
  std::mutex m;
  std::vector<int> ended;
  std::vector<std::vector<int>> seen(6);  // what had ended when each step started
  std::atomic<int> running{0}, most{0};
  zg::TaskGraph g;
  auto step = [&](int id, int ms) {
    return [&, id, ms] {
      {
        std::lock_guard<std::mutex> l(m);
        seen[id] = ended;
      }
      const int r = ++running;
      int prev = most.load();
      while (r > prev && !most.compare_exchange_weak(prev, r)) {
      }
      busy(ms);
      --running;
      std::lock_guard<std::mutex> l(m);
      ended.push_back(id);
    };
  };
  const auto a = g.add("a", {}, step(0, 30));
  const auto b = g.add("b", {a}, step(1, 20));
  const auto c = g.add("c", {a}, step(2, 20));
  g.add("d", {b, c}, step(3, 5));
  const auto e = g.add("e", {}, step(4, 10));
  g.add("f", {e}, step(5, 10));
  g.run(2);
  ASSERT_EQ(ended.size(), 6u);
  auto had = [&](int id, int before) { return std::count(seen[id].begin(), seen[id].end(), before) == 1; };
  EXPECT_TRUE(had(1, 0) && had(2, 0));
  EXPECT_TRUE(had(3, 1) && had(3, 2));
  EXPECT_TRUE(had(5, 4));
  EXPECT_EQ(most.load(), 2);  // a and e at once
}

TEST(TaskGraph, OneThreadRunsTheStepsInTheOrderAdded) {
  std::vector<int> order;
  zg::TaskGraph g;
  const auto a = g.add("a", {}, [&] { order.push_back(0); });
  g.add("b", {}, [&] { order.push_back(1); });
  g.add("c", {a}, [&] { order.push_back(2); });
  g.run(1);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
}

TEST(TaskGraph, AFailureIsRethrownAndNoStepStartsAfterIt) {
  std::atomic<bool> after{false};
  zg::TaskGraph g;
  const auto a = g.add("a", {}, [] { throw std::runtime_error("a failed"); });
  g.add("b", {a}, [&] { after = true; });
  g.add("c", {a}, [&] { after = true; });
  EXPECT_THROW(g.run(2), std::runtime_error);
  EXPECT_FALSE(after.load());
}

TEST(TaskGraph, APrerequisiteMustBeAddedBefore) {
  zg::TaskGraph g;
  EXPECT_THROW(g.add("a", {0}, [] {}), std::logic_error);
}
