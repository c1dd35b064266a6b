// Benchmark: one evaluation of M, h, g (multibody::evaluate) for the 72-DOF
// Thalys of model C (49 bodies, 46 spring-dampers), the figure the vehicle
// issue bounds at 20 µs. Prints µs per evaluation: the best and the median
// of several timed batches, for the vehicle alone and with the rigid-rail
// Hertz contact (a user force), plus the cost of one tangent (K, C).
// Usage: vehicle_eval_bench [evaluations per batch, default 20000]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <railvib/multibody/dynamics.hpp>
#include <railvib/vehicle/vehicle_model.hpp>

namespace mb = railvib::multibody;
using namespace railvib::vehicle;

namespace {

struct Figures {
  double best_us, median_us;
};

Figures time_evaluate(const VehicleModel& vm, int per_batch) {
  const int n = vm.mb.dofs();
  mb::Workspace ws(vm.mb);
  Eigen::VectorXd q(n), qd(n);
  for (int j = 0; j < n; ++j) {
    q[j] = -1e-3 + 1e-4 * std::sin(0.7 * j);  // every wheel in contact
    qd[j] = 1e-2 * std::cos(1.3 * j);
  }
  double sink = 0;
  for (int i = 0; i < per_batch / 10 + 1; ++i) mb::evaluate(vm.mb, ws, q, qd, 1e-5 * i);  // warm-up
  std::vector<double> batches;
  for (int b = 0; b < 9; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < per_batch; ++i) {
      q[i % n] += 1e-12;  // defeat any caching of an identical input
      mb::evaluate(vm.mb, ws, q, qd, 1e-5 * i);
      sink += ws.g[i % n];
    }
    const auto t1 = std::chrono::steady_clock::now();
    batches.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / per_batch);
  }
  if (!std::isfinite(sink)) std::puts("(non-finite result)");
  std::sort(batches.begin(), batches.end());
  return {batches.front(), batches[batches.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  const int per_batch = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20000;
  const Composition c = thalys_composition();
  const VehicleModel plain = build_vehicle_model(c, ModelKind::C, {.speed_m_s = 300 / 3.6});
  const VehicleModel contact = build_vehicle_model(c, ModelKind::C, {.speed_m_s = 300 / 3.6, .rigid_rail_hertz_n_m1_5 = 9.38e10});
  std::printf("vehicle_eval_bench: Thalys model C, %d DOF, %d bodies, %zu spring-dampers, M bandwidth %d\n",
              plain.mb.dofs(), plain.mb.body_count(), plain.mb.springs().size(), plain.mb.mass_bandwidth());
  const Figures a = time_evaluate(plain, per_batch);
  std::printf("evaluate M,h,g (gravity + suspensions):          best %.2f us, median %.2f us per evaluation\n", a.best_us,
              a.median_us);
  const Figures b = time_evaluate(contact, per_batch);
  std::printf("evaluate M,h,g (+ rigid-rail Hertz, user force): best %.2f us, median %.2f us per evaluation\n", b.best_us,
              b.median_us);
  mb::Workspace ws(contact.mb);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(72, -1e-4), qd = Eigen::VectorXd::Zero(72);
  Eigen::MatrixXd K, C;
  const int reps = std::max(1, per_batch / 200);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) mb::tangent(contact.mb, ws, q, qd, 0.0, K, C);
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("tangent K, C (144 forward passes):               %.1f us\n",
              std::chrono::duration<double, std::micro>(t1 - t0).count() / reps);
  std::printf("limit: 20 us per evaluation -> %s\n", a.median_us <= 20 && b.median_us <= 20 ? "met" : "NOT met");
  return 0;
}
