// The cases of a campaign over MPI ranks (campaign/mpi.hpp, docs/mpi.md).
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include <railvib/campaign/mpi.hpp>
#include <railvib/core/error.hpp>

namespace railvib::campaign::mpi {

namespace {

constexpr int kTagRequest = 1;  // worker → root: [u64 case or kNone][record]
constexpr int kTagGrant = 2;    // root → worker: u64 case or kNone (stop)
constexpr std::uint64_t kNone = ~std::uint64_t{0};
constexpr auto kIdle = std::chrono::milliseconds(1);
using Clock = std::chrono::steady_clock;

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw NumericalError(std::string("MPI: ") + what + " failed");
}

// Waits for a request without spinning a core (OpenMPI's blocking calls
// busy-poll): for the barriers, where a rank may wait for a whole case.
void wait(MPI_Request& r) {
  for (int done = 0;;) {
    check(MPI_Test(&r, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(kIdle);
  }
}

class MpiDistributor final : public CaseDistributor {
 public:
  MpiDistributor(int& argc, char**& argv) {
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_FUNNELED) throw NumericalError("MPI: the library does not give MPI_THREAD_FUNNELED");
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiDistributor() override {
    // Unwinding: the other ranks may wait for this one forever; end the job.
    if (std::uncaught_exceptions() > 0) MPI_Abort(MPI_COMM_WORLD, 2);
    try {
      barrier();
    } catch (...) {
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    MPI_Finalize();
  }
  bool root() const override { return rank_ == 0; }
  int size() const override { return size_; }

  void barrier() override {
    MPI_Request r;
    check(MPI_Ibarrier(MPI_COMM_WORLD, &r), "MPI_Ibarrier");
    wait(r);
  }

  void run(const std::vector<std::size_t>& todo, const std::function<void()>& first,
           const std::function<std::string(std::size_t)>& work,
           const std::function<void(std::size_t, std::string&&)>& gather) override {
    if (rank_ == 0) dispatch(todo, first, work, gather);
    else serve(work);
  }

 private:
  // A worker: ask, run, send the record with the next request, until told to stop.
  void serve(const std::function<std::string(std::size_t)>& work) {
    // RAILVIB_MPI_STATS: each worker prints its cases and its time in MPI
    // (sending records, waiting for a grant) at the end (benchmarks/mpi_throughput.sh).
    double in_mpi_s = 0, working_s = 0;
    std::size_t cases = 0, bytes = 0;
    std::string message(sizeof kNone, '\0');
    std::memcpy(message.data(), &kNone, sizeof kNone);
    for (;;) {
      const auto t0 = Clock::now();
      // Blocking calls: rank 0 answers within its polling interval, so a
      // worker busy-waits at most about a millisecond per case.
      check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD), "MPI_Send");
      bytes += message.size();
      std::uint64_t next = kNone;
      check(MPI_Recv(&next, 1, MPI_UINT64_T, 0, kTagGrant, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      const auto t1 = Clock::now();
      in_mpi_s += std::chrono::duration<double>(t1 - t0).count();
      if (next == kNone) break;
      const std::string record = work(static_cast<std::size_t>(next));
      working_s += std::chrono::duration<double>(Clock::now() - t1).count();
      ++cases;
      if (record.size() > static_cast<std::size_t>(INT32_MAX) - sizeof next) throw NumericalError("MPI: a case record over 2 GB");
      message.resize(sizeof next);
      std::memcpy(message.data(), &next, sizeof next);
      message += record;
    }
    if (std::getenv("RAILVIB_MPI_STATS"))
      std::fprintf(stderr, "railvib mpi: rank %d: %zu cases, %.6f s computing, %.6f s in MPI (%.3f ms per case), %zu bytes sent\n", rank_,
                   cases, working_s, in_mpi_s, cases ? 1e3 * in_mpi_s / static_cast<double>(cases + 1) : 0.0, bytes);
  }

  // The root: its main thread answers the workers; a second thread computes.
  void dispatch(const std::vector<std::size_t>& todo, const std::function<void()>& first,
                const std::function<std::string(std::size_t)>& work,
                const std::function<void(std::size_t, std::string&&)>& gather) {
    std::mutex m;
    std::size_t next = 0;
    auto take = [&]() -> std::uint64_t {
      std::lock_guard lock(m);
      return next < todo.size() ? todo[next++] : kNone;
    };
    std::deque<std::pair<std::size_t, std::string>> local;  // records of the root's own cases
    std::atomic<bool> computing = true;
    std::exception_ptr failure;
    std::thread compute([&] {
      try {
        first();
        for (std::uint64_t i; (i = take()) != kNone;) {
          std::string record = work(static_cast<std::size_t>(i));
          std::lock_guard lock(m);
          local.emplace_back(static_cast<std::size_t>(i), std::move(record));
        }
      } catch (...) {
        failure = std::current_exception();
        std::lock_guard lock(m);
        next = todo.size();  // the workers get "stop"
      }
      computing = false;
    });
    int stopped = 0;
    std::string buffer;
    double serving_s = 0, fastest_s = HUGE_VAL;  // receiving, granting, gathering the workers' records (RAILVIB_MPI_STATS)
    std::size_t served = 0;
    while (stopped < size_ - 1 || computing || !local.empty()) {
      bool busy = false;
      int flag = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
      if (flag) {
        busy = true;
        const auto t0 = Clock::now();
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        buffer.resize(static_cast<std::size_t>(bytes));
        check(MPI_Recv(buffer.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        std::uint64_t done = kNone;
        if (buffer.size() < sizeof done) throw NumericalError("MPI: a short message from a worker");
        std::memcpy(&done, buffer.data(), sizeof done);
        const std::uint64_t grant = take();
        check(MPI_Send(&grant, 1, MPI_UINT64_T, status.MPI_SOURCE, kTagGrant, MPI_COMM_WORLD), "MPI_Send");
        stopped += grant == kNone ? 1 : 0;
        if (done != kNone) gather(static_cast<std::size_t>(done), buffer.substr(sizeof done)), ++served;
        const double took = std::chrono::duration<double>(Clock::now() - t0).count();
        serving_s += took;
        if (done != kNone) fastest_s = std::min(fastest_s, took);
      }
      for (;;) {
        std::pair<std::size_t, std::string> r;
        {
          std::lock_guard lock(m);
          if (local.empty()) break;
          r = std::move(local.front());
          local.pop_front();
        }
        busy = true;
        gather(r.first, std::move(r.second));
      }
      if (!busy) std::this_thread::sleep_for(kIdle);
    }
    compute.join();
    if (std::getenv("RAILVIB_MPI_STATS"))
      std::fprintf(stderr, "railvib mpi: rank 0: %zu records of other ranks, %.6f s serving them (%.3f ms per record, fastest %.3f ms)\n",
                   served, serving_s, served ? 1e3 * serving_s / static_cast<double>(served) : 0.0, served ? 1e3 * fastest_s : 0.0);
    if (failure) std::rethrow_exception(failure);
  }

  int rank_ = 0, size_ = 1;
};

}  // namespace

bool built() noexcept { return true; }

bool launched() noexcept {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (const char* s = std::getenv(v); s && *s) return true;
  return false;
}

std::unique_ptr<CaseDistributor> start(int& argc, char**& argv) {
  if (!launched()) return nullptr;
  return std::make_unique<MpiDistributor>(argc, argv);
}

void abort(int code) {
  int up = 0;
  MPI_Initialized(&up);
  if (up) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace railvib::campaign::mpi
