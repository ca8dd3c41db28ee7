#include "common/task_graph.hpp"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace zg {

TaskGraph::Id TaskGraph::add(std::string name, std::vector<Id> after, std::function<void()> run) {
  const Id id = static_cast<Id>(steps_.size());
  for (Id a : after)
    if (a < 0 || a >= id) throw std::logic_error("TaskGraph: step '" + name + "' waits for a step not added before it");
  steps_.push_back({std::move(name), std::move(after), std::move(run)});
  return id;
}

void TaskGraph::run(int threads) {
  if (threads < 2 || steps_.size() < 2) {
    for (auto& s : steps_) s.run();
    return;
  }
  enum class State { Waiting, Running, Done };
  std::vector<State> state(steps_.size(), State::Waiting);
  std::mutex m;
  std::condition_variable cv;
  std::exception_ptr failure;
  size_t done = 0;
  const auto ready = [&](size_t i) {
    if (state[i] != State::Waiting) return false;
    for (Id a : steps_[i].after)
      if (state[a] != State::Done) return false;
    return true;
  };
  const auto work = [&] {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      size_t next = steps_.size();
      for (size_t i = 0; i < steps_.size() && next == steps_.size(); ++i)
        if (ready(i)) next = i;
      if (failure || done == steps_.size()) break;
      if (next == steps_.size()) {
        // Nothing ready: wait for a running step to end (one always is: prerequisites come first).
        cv.wait(lock);
        continue;
      }
      state[next] = State::Running;
      lock.unlock();
      std::exception_ptr err;
      try {
        steps_[next].run();
      } catch (...) {
        err = std::current_exception();
      }
      lock.lock();
      state[next] = State::Done;
      ++done;
      if (err && !failure) failure = err;
      cv.notify_all();
    }
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace zg
