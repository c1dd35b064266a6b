// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// parallel_for: independent work items shared among a few threads with a
// static schedule, so that which worker handles which item, and in which
// order, depends only on the item count and the worker count — never on
// timing. Work whose result depends on that (a reduction into per-worker
// partial sums, a factorisation reused from one item to the next) gives the
// same bits run after run for a given worker count.
//
//   blocks       worker w takes the contiguous items [w·c, min(n, (w+1)·c)),
//                c = ⌈n / workers⌉, in increasing order (for per-worker state
//                that carries from one item to the next);
//   interleaved  worker w takes items w, w + workers, w + 2·workers, … (for
//                items whose cost grows along the range);
//   dynamic      each worker takes the next item not yet taken, in
//                increasing order: which worker runs an item depends on
//                timing, so only for items that share no per-worker state
//                and whose results do not depend on the order (a campaign's
//                runs, each of a different cost).
//
// body(item, worker) runs on a thread of its own for each worker (on the
// caller's thread when there is one worker). An exception thrown by a body
// stops that worker; after every worker has finished, the exception of the
// lowest-numbered failed worker is rethrown.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace railvib {

enum class Schedule { blocks, interleaved, dynamic };

/// How many workers to use: `threads` (≤ 0: the hardware's concurrency),
/// capped so that each gets at least `min_items` of the `items` (and at
/// least one worker).
[[nodiscard]] inline int worker_count(int threads, std::size_t items, std::size_t min_items = 1) {
  const int wanted = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto cap = static_cast<long long>(items / std::max<std::size_t>(1, min_items));
  return static_cast<int>(std::max(1LL, std::min<long long>(wanted, cap)));
}

template <class Body>
void parallel_for(std::size_t items, int workers, Schedule schedule, Body&& body) {
  workers = std::max(1, workers);
  const auto n = static_cast<std::size_t>(workers);
  const std::size_t chunk = (items + n - 1) / n;
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  auto run = [&](std::size_t w) {
    try {
      if (schedule == Schedule::dynamic) {
        for (std::size_t i = next++; i < items; i = next++) body(i, static_cast<int>(w));
      } else if (schedule == Schedule::blocks) {
        const std::size_t end = std::min(items, (w + 1) * chunk);
        for (std::size_t i = w * chunk; i < end; ++i) body(i, static_cast<int>(w));
      } else {
        for (std::size_t i = w; i < items; i += n) body(i, static_cast<int>(w));
      }
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  if (n == 1) {
    run(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(n);
    for (std::size_t w = 0; w < n; ++w) pool.emplace_back(run, w);
    for (auto& t : pool) t.join();
  }
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace railvib
