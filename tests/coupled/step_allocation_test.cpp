// Model/workspace split (DESIGN §2) in the time loop: once an integrator
// has made its stage solver (implicit schemes) or its odeint buffers
// (explicit ones), a step of the coupled system — the structured solve, the
// vehicle's evaluation, the contact iterations, or acceleration() — and the
// sampling of ground and contact forces allocate nothing.
//
// Every allocation of this test program is counted: operator new, and
// malloc itself (Eigen's heap goes through malloc; the shared libraries'
// calls resolve to this definition). Under AddressSanitizer, which owns
// malloc, only operator new is counted.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include <railvib/coupled/simulation.hpp>
#include <railvib/irregularity/irregularity_config.hpp>
#include <railvib/vehicle/rigid_track.hpp>

#include "support/cli_runner.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

#if defined(__SANITIZE_ADDRESS__)
#define RAILVIB_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RAILVIB_COUNT_MALLOC 0
#endif
#endif
#ifndef RAILVIB_COUNT_MALLOC
#define RAILVIB_COUNT_MALLOC 1
#endif

#if RAILVIB_COUNT_MALLOC
extern "C" void* __libc_malloc(std::size_t) noexcept;
extern "C" void* malloc(std::size_t n) noexcept {
  ++g_allocations;
  return __libc_malloc(n);
}
#endif

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

using namespace railvib;

TEST_CASE("Steps of the coupled system allocate nothing", "[coupled][allocation]") {
  // The Thalys on the CLM track over FRA class 6: every wheelset in play,
  // the train entering the flexible track.
  const std::string file = testing::example_study("thalys-mevergnies/C.toml");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  for (const char* integrator : {"newmark", "hht", "generalized-alpha", "rk4", "dopri5"}) {
    INFO(integrator);
    const bool explicit_scheme = std::string(integrator) == "rk4" || std::string(integrator) == "dopri5";
    const double dt = explicit_scheme ? 1e-6 : 1e-4;  // explicit: below the transition zones' stability limit
    std::ostringstream step;
    step << "simulation.dt=" << dt;
    const Study study = parse_study(text.str(), file, {std::string("simulation.integrator=") + integrator, step.str()});
    const auto& vc = *study.vehicle;
    const auto track = std::make_shared<const track::TrackModel>(*study.track, study.foundation_model);
    vehicle::VehicleModelOptions o;
    o.speed_m_s = vc.speed_m_s;
    const auto vehicle = std::make_shared<const vehicle::VehicleModel>(build_vehicle_model(vc.composition, vc.model, o));
    o.rigid_rail_hertz_n_m1_5 = vc.hertz_constant_n_m1_5;
    const vehicle::VehicleModel rigid = build_vehicle_model(vc.composition, vc.model, o);
    const double start = 5.0;
    coupled::CoupledSystem system(vehicle, track, irregularity::make_rail_profile(*study.irregularity, -200, 100),
                                  vc.hertz_constant_n_m1_5, vc.speed_m_s, start);
    IntegratorState s{0.0, Eigen::VectorXd::Zero(system.size()), Eigen::VectorXd::Zero(system.size()),
                      Eigen::VectorXd::Zero(system.size())};
    s.q.head(system.vehicle_dofs()) = vehicle::static_equilibrium(rigid).q;
    for (int w = 0; w < system.wheelsets(); ++w) s.q[system.wheel_dof(w)] += system.surface_height(w, 0.0);
    coupled::solve_static_equilibrium(system, 0.0, s.q);
    const auto stepper = study.plugin_loader().make_integrator(integrator, study.simulation->integrator_parameters);
    stepper->initialize(system, s, dt);
    std::string why;
    std::vector<double> ground;
    system.ground_forces(s.q, s.qd, ground);
    REQUIRE(stepper->step(system, s, 1.0, why));  // makes the stage solver
    const long before = g_allocations.load();
    double sink = 0;
    for (int k = 0; k < 300; ++k) {
      REQUIRE(stepper->step(system, s, 1.0, why));
      system.ground_forces(s.q, s.qd, ground);
      for (int w = 0; w < system.wheelsets(); ++w) sink += system.contact_force(w, s.t, s.q);
    }
    CHECK(g_allocations.load() - before == 0);
    CHECK(sink > 0);
  }
  // The counter does see allocations: operator new, and Eigen's malloc.
  long before = g_allocations.load();
  { const std::vector<int> control(3); }
  CHECK(g_allocations.load() - before >= 1);
#if RAILVIB_COUNT_MALLOC
  before = g_allocations.load();
  { const Eigen::VectorXd control = Eigen::VectorXd::Ones(64); }
  CHECK(g_allocations.load() - before == 1);
#endif
}
