// SPDX-License-Identifier: BSD-3-Clause
// parallel_for: every item once, on the worker its static schedule names,
// and errors come back after every worker has finished.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>
#include <stdexcept>

#include <railvib/core/parallel.hpp>

using railvib::parallel_for;
using railvib::Schedule;

TEST_CASE("Each item runs once, on the worker the schedule assigns", "[fast][parallel]") {
  for (const Schedule s : {Schedule::blocks, Schedule::interleaved}) {
    for (int workers : {1, 2, 3, 7}) {
      const std::size_t n = 20;
      std::vector<int> owner(n, -1), visits(n, 0);
      parallel_for(n, workers, s, [&](std::size_t i, int w) {
        owner[i] = w;  // distinct items: no two workers write the same slot
        ++visits[i];
      });
      const std::size_t chunk = (n + workers - 1) / workers;
      for (std::size_t i = 0; i < n; ++i) {
        CHECK(visits[i] == 1);
        const auto expected = s == Schedule::blocks ? i / chunk : i % static_cast<std::size_t>(workers);
        CHECK(owner[i] == static_cast<int>(expected));
      }
    }
  }
}

TEST_CASE("A worker takes its items in increasing order", "[fast][parallel]") {
  std::vector<std::vector<std::size_t>> seen(3);
  parallel_for(11, 3, Schedule::blocks, [&](std::size_t i, int w) { seen[static_cast<std::size_t>(w)].push_back(i); });
  CHECK(seen[0] == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(seen[2] == std::vector<std::size_t>{8, 9, 10});
}

TEST_CASE("The dynamic schedule runs each item once, each worker's in increasing order", "[fast][parallel]") {
  for (int workers : {1, 2, 3, 7}) {
    const std::size_t n = 50;
    std::vector<std::atomic<int>> visits(n);
    std::vector<std::vector<std::size_t>> seen(static_cast<std::size_t>(workers));
    parallel_for(n, workers, Schedule::dynamic, [&](std::size_t i, int w) {
      ++visits[i];
      seen[static_cast<std::size_t>(w)].push_back(i);  // a worker's own list
    });
    for (std::size_t i = 0; i < n; ++i) CHECK(visits[i] == 1);
    for (const auto& s : seen) CHECK(std::is_sorted(s.begin(), s.end()));
  }
  // A free worker takes the next item: one slow item does not hold back the
  // items a static schedule would have given its worker.
  std::vector<int> owner(6, -1);
  std::atomic<bool> slow_done{false};
  parallel_for(6, 2, Schedule::dynamic, [&](std::size_t i, int w) {
    owner[i] = w;
    if (i == 0)
      while (!slow_done) std::this_thread::yield();
    if (i == 5) slow_done = true;
  });
  // Item 0 blocks its worker until item 5 is done: the other worker ran 1–5.
  for (std::size_t i = 1; i < 6; ++i) CHECK(owner[i] != owner[0]);
}

TEST_CASE("The lowest failed worker's exception is rethrown after all have run", "[fast][parallel]") {
  std::atomic<int> done{0};
  CHECK_THROWS_WITH(parallel_for(8, 4, Schedule::interleaved,
                                 [&](std::size_t i, int w) {
                                   ++done;
                                   if (w >= 1 && i >= 4) throw std::runtime_error("worker " + std::to_string(w));
                                 }),
                    "worker 1");
  CHECK(done == 8);  // workers 1–3 stop at their second item, after it ran
}

TEST_CASE("worker_count caps the workers by the items each must get", "[fast][parallel]") {
  CHECK(railvib::worker_count(8, 100, 64) == 1);
  CHECK(railvib::worker_count(8, 200, 64) == 3);
  CHECK(railvib::worker_count(2, 5) == 2);
  CHECK(railvib::worker_count(4, 0) == 1);
  CHECK(railvib::worker_count(0, 1000) >= 1);
}
