// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/coupled/coupled_system.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/SparseCholesky>

#include <railvib/coupled/simulation.hpp>
#include <railvib/multibody/dynamics.hpp>

#include "contact_stage_solver.hpp"

namespace railvib::coupled {

struct CoupledSystem::MassSolver {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool ok = false;
};

CoupledSystem::CoupledSystem(const Problem& problem, double x_shift_m)
    : CoupledSystem(problem.vehicle, problem.track, problem.profile, problem.hertz_constant_n_m1_5, problem.speed_m_s(),
                    x_shift_m, contact_surface(problem)) {}

CoupledSystem::CoupledSystem(std::shared_ptr<const vehicle::VehicleModel> vehicle,
                             std::shared_ptr<const track::TrackModel> track, irregularity::RailProfile profile,
                             double hertz_n_m1_5, double speed_m_s, double x_shift_m, ContactSurface surface)
    : vehicle_(std::move(vehicle)),
      track_(std::move(track)),
      profile_(std::move(profile)),
      surface_(std::move(surface)),
      hertz_(hertz_n_m1_5),
      speed_(speed_m_s),
      nv_(vehicle_->mb.dofs()),
      nt_(track_->dofs()),
      ws_(vehicle_->mb) {
  RAILVIB_ASSERT(!vehicle_->wheelsets.empty(), "a coupled system needs wheelsets");
  for (const auto& f : surface_.wheel_flats)
    RAILVIB_ASSERT(f.wheelset >= 0 && f.wheelset < static_cast<int>(vehicle_->wheelsets.size()), "a wheel flat on no wheelset");
  const double lead = vehicle_->wheelsets.front().x_m;
  for (const auto& w : vehicle_->wheelsets) {
    wheel_x0_.push_back(x_shift_m + (w.x_m - lead));
    wheel_dof_.push_back(w.dof);
  }
  // Track self-weight: consistent nodal loads of a uniform downward
  // acceleration, −g·M_t·u with u = 1 on every vertical translation DOF.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(nt_);
  for (int k = 0; k < track_->rail_nodes(); ++k)
    if (track_->rail_w_dof(k) >= 0) u[track_->rail_w_dof(k)] = 1.0;
  for (int s = 0; s < track_->sleepers(); ++s) {
    u[track_->sleeper_dof(s)] = 1.0;
    for (int j = 0; j < track_->foundation().dofs_per_sleeper(); ++j) u[track_->foundation_dof(s, j)] = 1.0;
  }
  track_gravity_ = -vehicle::kGravity_m_s2 * (track_->M() * u);
  weight_n_ = vehicle::kGravity_m_s2 * vehicle_->total_mass_kg - u.dot(track_gravity_);

  // Constant parts of the Jacobians (track blocks) and the contact border.
  auto add_block = [](std::vector<Eigen::Triplet<double>>& out, const Eigen::SparseMatrix<double>& m, int offset) {
    for (int k = 0; k < m.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(m, k); it; ++it)
        out.emplace_back(static_cast<int>(it.row()) + offset, static_cast<int>(it.col()) + offset, it.value());
  };
  add_block(constant_dq_, track_->K(), nv_);
  add_block(constant_dqd_, track_->C(), nv_);
  add_block(constant_dqdd_, track_->M(), nv_);
  for (int dof : wheel_dof_) constant_dq_.emplace_back(dof, dof, 0.0);
  // Vehicle tangent pattern: where the suspension couples coordinates (the
  // tangent at the nominal configuration; linear suspensions keep it).
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nv_);
  multibody::tangent(vehicle_->mb, ws_, q0, q0, 0.0, tangent_k_, tangent_c_);
  multibody::evaluate(vehicle_->mb, ws_, q0, q0, 0.0);
  const int band = std::max(1, vehicle_->mb.mass_bandwidth());
  for (int j = 0; j < nv_; ++j) {
    for (int k = 0; k < nv_; ++k) {
      if (tangent_k_(j, k) != 0.0 || std::abs(j - k) <= band) vehicle_k_pattern_.emplace_back(j, k);
      if (tangent_c_(j, k) != 0.0 || std::abs(j - k) <= band) vehicle_c_pattern_.emplace_back(j, k);
    }
  }
  // Block mass for explicit schemes.
  mass_solver_ = std::make_shared<MassSolver>();
  std::vector<Eigen::Triplet<double>> m = constant_dqdd_;
  add_block(m, ws_.M, 0);
  Eigen::SparseMatrix<double> mass(nv_ + nt_, nv_ + nt_);
  mass.setFromTriplets(m.begin(), m.end());
  mass_solver_->ldlt.compute(mass);
  mass_solver_->ok = mass_solver_->ldlt.info() == Eigen::Success && (mass_solver_->ldlt.vectorD().array() > 0).all();
  scratch_.resize(nv_ + nt_);
  zero_v_ = Eigen::VectorXd::Zero(nv_);
}

double CoupledSystem::rail_height(const track::RailPoint& p, const Eigen::VectorXd& q) const {
  if (p.element < 0) return 0.0;
  double z = 0;
  for (int i = 0; i < 4; ++i)
    if (p.dof[static_cast<std::size_t>(i)] >= 0) z += p.N[static_cast<std::size_t>(i)] * q[nv_ + p.dof[static_cast<std::size_t>(i)]];
  return z;
}

double CoupledSystem::surface_height(int w, double t) const {
  const double x = wheel_x(w, t);
  double h = profile_.sampled_height(x);
  if (surface_.taper) h *= (*surface_.taper)(x);
  h += profile_.defect_height(x);
  for (const auto& f : surface_.wheel_flats)
    if (f.wheelset == w) h -= f.radius_reduction(speed_ * t);
  return h;
}

double CoupledSystem::penetration(int w, double t, const Eigen::VectorXd& q) const {
  const auto p = track_->locate(wheel_x(w, t));
  return rail_height(p, q) - q[wheel_dof_[static_cast<std::size_t>(w)]] + surface_height(w, t);
}

double CoupledSystem::contact_force(int w, double t, const Eigen::VectorXd& q) const {
  const double d = penetration(w, t, q);
  return d > 0 ? 2.0 * hertz_ * d * std::sqrt(d) : 0.0;
}

void CoupledSystem::residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                             Eigen::VectorXd& r) {
  // The kernel takes Eigen::Ref: the vehicle segments are passed without a copy.
  multibody::residual(vehicle_->mb, ws_, q.head(nv_), qd.head(nv_), qdd.head(nv_), t, r.head(nv_));
  auto rt = r.segment(nv_, nt_);
  rt.noalias() = track_->M() * qdd.segment(nv_, nt_);
  rt.noalias() += track_->C() * qd.segment(nv_, nt_);
  rt.noalias() += track_->K() * q.segment(nv_, nt_);
  rt -= track_gravity_;
  for (int w = 0; w < wheelsets(); ++w) {
    const auto p = track_->locate(wheel_x(w, t));
    const double d = rail_height(p, q) - q[wheel_dof_[static_cast<std::size_t>(w)]] + surface_height(w, t);
    if (d <= 0) continue;
    const double n = 2.0 * hertz_ * d * std::sqrt(d);
    r[wheel_dof_[static_cast<std::size_t>(w)]] -= n;
    if (p.element < 0) continue;
    for (int i = 0; i < 4; ++i)
      if (p.dof[static_cast<std::size_t>(i)] >= 0) r[nv_ + p.dof[static_cast<std::size_t>(i)]] += n * p.N[static_cast<std::size_t>(i)];
  }
}

void CoupledSystem::jacobians(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd&,
                              SparseMatrix& dr_dq, SparseMatrix& dr_dqd, SparseMatrix& dr_dqdd) {
  // Called when an implicit integrator refreshes its iteration matrix, not
  // per step: building triplets here is fine. The vehicle's tangent is the
  // one at the nominal configuration (computed once): its suspensions are
  // linear and its rotations small, so it differs from the exact tangent by
  // far less than the contact stiffness changes — which are exact here. The
  // Newton iterations converge on the exact residual either way.
  (void)qd;
  multibody::evaluate(vehicle_->mb, ws_, q.head(nv_), zero_v_, t);
  std::vector<Eigen::Triplet<double>> k = constant_dq_, c = constant_dqd_, m = constant_dqdd_;
  for (const auto& [i, j] : vehicle_k_pattern_) k.emplace_back(i, j, tangent_k_(i, j));
  for (const auto& [i, j] : vehicle_c_pattern_) c.emplace_back(i, j, tangent_c_(i, j));
  for (int col = 0; col < ws_.M.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(ws_.M, col); it; ++it)
      m.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (int w = 0; w < wheelsets(); ++w) {
    const double d = penetration(w, t, q);
    if (d <= 0) continue;
    const double kc = 3.0 * hertz_ * std::sqrt(d);  // dN/dδ of N = 2 K δ^{3/2}
    const int wd = wheel_dof_[static_cast<std::size_t>(w)];
    // ∂δ/∂z_w = −1, ∂δ/∂q_i = φ_i.
    k.emplace_back(wd, wd, kc);
    const auto p = track_->locate(wheel_x(w, t));
    if (p.element < 0) continue;
    for (int a = 0; a < 4; ++a) {
      const int da = p.dof[static_cast<std::size_t>(a)];
      if (da < 0) continue;
      const double na = p.N[static_cast<std::size_t>(a)];
      k.emplace_back(wd, nv_ + da, -kc * na);
      k.emplace_back(nv_ + da, wd, -kc * na);
      for (int b = 0; b < 4; ++b) {
        const int db = p.dof[static_cast<std::size_t>(b)];
        if (db >= 0) k.emplace_back(nv_ + da, nv_ + db, kc * na * p.N[static_cast<std::size_t>(b)]);
      }
    }
  }
  matrices_from_triplets(size(), m, c, k, dr_dqdd, dr_dqd, dr_dq);
}

std::unique_ptr<StageSolver> CoupledSystem::make_stage_solver(const StageCoefficients& coefficients,
                                                             const NewtonOptions& options) {
  if (auto s = make_contact_stage_solver(*this, coefficients, options)) return s;
  return make_newton_stage_solver(*this, coefficients, options);
}

bool CoupledSystem::acceleration(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
  if (!mass_solver_->ok) return false;  // massless DOFs (e.g. a massless Winkler node)
  qdd.setZero();
  residual(t, q, qd, qdd, scratch_);
  scratch_ = -scratch_;
  qdd = mass_solver_->ldlt.solve(scratch_);
  return true;
}

void CoupledSystem::ground_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, std::vector<double>& out) const {
  out.resize(static_cast<std::size_t>(track_->sleepers()));
  const auto q_track = q.segment(nv_, track_->dofs()), qd_track = qd.segment(nv_, track_->dofs());
  for (int s = 0; s < track_->sleepers(); ++s) out[static_cast<std::size_t>(s)] = track_->ground_force(s, q_track, qd_track);
}

std::string CoupledSystem::dof_name(int i) const {
  if (i < 0 || i >= size()) return "DOF " + std::to_string(i);
  if (i < nv_) return "vehicle " + vehicle_->dof_names[static_cast<std::size_t>(i)];
  const int j = i - nv_;
  std::ostringstream m;
  for (int k = 0; k < track_->rail_nodes(); ++k) {
    if (track_->rail_w_dof(k) == j) m << "rail deflection at x = " << track_->rail_node_x(k) << " m";
    if (track_->rail_theta_dof(k) == j) m << "rail rotation at x = " << track_->rail_node_x(k) << " m";
  }
  for (int s = 0; s < track_->sleepers(); ++s) {
    if (track_->sleeper_dof(s) == j) m << "sleeper " << s << " (x = " << track_->sleeper_x(s) << " m)";
    for (int l = 0; l < track_->foundation().dofs_per_sleeper(); ++l)
      if (track_->foundation_dof(s, l) == j) m << "foundation DOF " << l << " under sleeper " << s;
  }
  return m.str();
}

std::pair<double, double> CoupledSystem::wheel_x_range(double t0, double t1) const {
  const auto [lo, hi] = std::minmax_element(wheel_x0_.begin(), wheel_x0_.end());
  const double a = *lo + speed_ * std::min(t0, t1), b = *hi + speed_ * std::max(t0, t1);
  return {a, b};
}

}  // namespace railvib::coupled
