// Steps that wait for each other, run on up to N threads.
//
// Each worker takes the first step, in the order they were added, whose prerequisites are
// done. Which thread runs a step depends on timing; what a step computes must not: steps that
// share mutable state (a sliding study: its warm starts and kept factorisations) are chained
// by prerequisites, so each study solves the same positions in the same order on any number
// of threads, and the results are those of one thread bit for bit.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace zg {

class TaskGraph {
 public:
  using Id = int;
  // A step after the given ones (added before it: the order added is a valid serial order).
  Id add(std::string name, std::vector<Id> after, std::function<void()> run);
  // Runs every step; a failure stops new steps from starting and is rethrown (the first
  // one) once the running steps have ended.
  void run(int threads);
  const std::string& name(Id id) const { return steps_.at(id).name; }

 private:
  struct Step {
    std::string name;
    std::vector<Id> after;
    std::function<void()> run;
  };
  std::vector<Step> steps_;
};

}  // namespace zg
