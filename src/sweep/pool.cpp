#include "sweep/pool.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace hlpm::sweep {

namespace {

// The lanes' shared state: the next task of the order and whether the pool has stopped.
class Lanes {
 public:
  Lanes(const std::vector<std::size_t>& order, const PoolTasks& tasks) : order_(order), tasks_(tasks) {}

  void work() {
    for (;;) {
      std::size_t i = 0;
      {
        std::lock_guard lock(mutex_);
        if (next_ == order_.size() || stopped_ || (tasks_.stopping && tasks_.stopping())) break;
        i = order_[next_++];
      }
      if (!tasks_.run(i)) {
        std::lock_guard lock(mutex_);
        stopped_ = true;
        break;
      }
    }
    std::lock_guard lock(mutex_);
    ++lanes_done_;
    changed_.notify_all();
  }

  void wait(int lanes) {
    std::unique_lock lock(mutex_);
    while (!changed_.wait_for(lock, tasks_.tick_every, [&] { return lanes_done_ == lanes; }))
      if (tasks_.tick) {
        lock.unlock();
        tasks_.tick();
        lock.lock();
      }
  }

 private:
  const std::vector<std::size_t>& order_;
  const PoolTasks& tasks_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_ = 0;
  bool stopped_ = false;
  int lanes_done_ = 0;
};

}  // namespace

void run_pool(const std::vector<std::size_t>& order, int jobs, const PoolTasks& tasks) {
  Lanes lanes(order, tasks);
  if (jobs <= 1) {
    lanes.work();
    return;
  }
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back([&lanes] { lanes.work(); });
  lanes.wait(jobs);
  for (std::thread& t : threads) t.join();
}

std::vector<std::size_t> dearest_first(const std::vector<double>& cost) {
  std::vector<std::size_t> order(cost.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

}  // namespace hlpm::sweep
