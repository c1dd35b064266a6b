// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// CoupledSystem: vehicle multibody model + track FE model, coupled by the
// Hertz wheel/rail contact forces (paper §4.1, §5, eq. 17):
//
//   r_v = M_v(q_v) q̈_v + h_v − g_v − Σ_w N_w e_w                     (vehicle)
//   r_t = M_t q̈_t + C_t q̇_t + K_t q_t − f_grav + Σ_w N_w φ_w(x_w)     (track)
//
// q = [q_v; q_t] (eq. 18). Wheelset w rolls at x_w(t) = x_w0 + v t; its
// contact force (both wheels, DESIGN §3) is N_w = 2 K_Hz δ_w^{3/2} for δ_w > 0,
// 0 otherwise (loss of contact), with the penetration of eq. 16 in the
// vehicle's coordinates (q_v = 0: wheels just touching a rail at z = 0):
//   δ_w = z_rail(x_w) − z_w + h(x_w),  z_rail = φ_w·q_t (0 on the rigid track),
// φ_w the Hermite shape functions of the rail element under the wheel. The
// same φ_w carries the reaction onto the rail's nodal forces and torques.
// f_grav is the track's own weight (consistent load −g·M_t·u_z).
//
// The Jacobian couples each wheelset only to the rail element under it now,
// so its pattern changes as the train rolls (the assembled Newton solver
// re-analyses it when it does; a fixed border to every rail DOF would fill
// the LU factors). Implicit integrators do not need it on this system:
// make_stage_solver() returns the structured solver of the fast step
// (contact_stage_solver.cpp, docs/simulation.md): the linear track
// factorised once per step size, the contacts solved as a small problem on
// the wheelsets. Residual evaluations and stages allocate nothing.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/SparseCore>

#include <railvib/irregularity/profile_taper.hpp>
#include <railvib/irregularity/rail_profile.hpp>
#include <railvib/irregularity/wheel_flat.hpp>
#include <railvib/multibody/workspace.hpp>
#include <railvib/plugin/dynamic_system.hpp>
#include <railvib/track/track_model.hpp>
#include <railvib/vehicle/vehicle_model.hpp>

namespace railvib::coupled {

struct Problem;

/// What the wheels meet besides the rail profile's h(x): an optional taper
/// τ(x) of its sampled part, and flats on the wheels.
struct ContactSurface {
  std::optional<irregularity::ProfileTaper> taper;
  std::vector<irregularity::WheelFlat> wheel_flats;  ///< wheelset indices < the vehicle's
};

class CoupledSystem final : public DynamicSystem {
 public:
  /// `x_shift_m`: the leading wheelset is at x = x_shift_m + (its x in the
  /// composition − the leading one's) at t = 0.
  CoupledSystem(std::shared_ptr<const vehicle::VehicleModel> vehicle, std::shared_ptr<const track::TrackModel> track,
                irregularity::RailProfile profile, double hertz_n_m1_5, double speed_m_s, double x_shift_m,
                ContactSurface surface = {});
  /// The system of `problem`: its models, profile and Hertz constant, the
  /// speed its vehicle was built with (VehicleModel::speed_m_s) and its
  /// contact surface (contact_surface(problem), simulation.hpp).
  CoupledSystem(const Problem& problem, double x_shift_m);

  [[nodiscard]] int size() const override { return nv_ + nt_; }
  [[nodiscard]] int vehicle_dofs() const noexcept { return nv_; }
  [[nodiscard]] int track_dofs() const noexcept { return nt_; }
  [[nodiscard]] int wheelsets() const noexcept { return static_cast<int>(wheel_x0_.size()); }
  [[nodiscard]] const track::TrackModel& track() const noexcept { return *track_; }
  [[nodiscard]] const vehicle::VehicleModel& vehicle() const noexcept { return *vehicle_; }
  [[nodiscard]] const irregularity::RailProfile& profile() const noexcept { return profile_; }

  void residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                Eigen::VectorXd& r) override;
  void jacobians(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                 SparseMatrix& dr_dq, SparseMatrix& dr_dqd, SparseMatrix& dr_dqdd) override;
  bool acceleration(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& qdd) override;
  /// The structured solver (falls back to the assembled Newton solver when
  /// an iteration matrix is not positive definite).
  [[nodiscard]] std::unique_ptr<StageSolver> make_stage_solver(const StageCoefficients& coefficients,
                                                               const NewtonOptions& options) override;
  /// g·(vehicle mass + track mass) [N]: the forces in play.
  [[nodiscard]] double force_scale() const override { return weight_n_; }
  [[nodiscard]] std::string dof_name(int i) const override;

  /// What the surfaces add to the penetration of wheelset w at time t [m]:
  /// the irregularity under it, τ(x_w)·h_sampled(x_w) + h_defects(x_w),
  /// minus its wheel flats' Δ(v t) (WheelFlat). Every contact evaluation
  /// goes through this.
  [[nodiscard]] double surface_height(int w, double t) const;
  /// Coordinate of wheelset w's bounce in q.
  [[nodiscard]] int wheel_dof(int w) const { return wheel_dof_[static_cast<std::size_t>(w)]; }
  /// Single-wheel Hertz constant K_Hz [N/m^1.5].
  [[nodiscard]] double hertz_constant() const noexcept { return hertz_; }
  /// The track's own weight as consistent nodal loads (track DOFs) [N].
  [[nodiscard]] const Eigen::VectorXd& track_gravity() const noexcept { return track_gravity_; }
  /// The vehicle's tangent K = ∂(h − g)/∂q, C = ∂(h − g)/∂q̇ at q = q̇ = 0
  /// (vehicle DOFs; dense).
  [[nodiscard]] const Eigen::MatrixXd& nominal_tangent_k() const noexcept { return tangent_k_; }
  [[nodiscard]] const Eigen::MatrixXd& nominal_tangent_c() const noexcept { return tangent_c_; }
  /// x of wheelset w at time t [m].
  [[nodiscard]] double wheel_x(int w, double t) const { return wheel_x0_[static_cast<std::size_t>(w)] + speed_ * t; }
  /// Penetration δ_w [m] (> 0: in contact).
  [[nodiscard]] double penetration(int w, double t, const Eigen::VectorXd& q) const;
  /// Contact force N_w [N] (≥ 0), both wheels of the wheelset.
  [[nodiscard]] double contact_force(int w, double t, const Eigen::VectorXd& q) const;
  /// Ground force under every sleeper [N, positive downward] (DESIGN §3).
  void ground_forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, std::vector<double>& out) const;
  /// x range the wheels cover between t0 and t1 (for the rail profile).
  [[nodiscard]] std::pair<double, double> wheel_x_range(double t0, double t1) const;

 private:
  double rail_height(const track::RailPoint& p, const Eigen::VectorXd& q) const;

  std::shared_ptr<const vehicle::VehicleModel> vehicle_;
  std::shared_ptr<const track::TrackModel> track_;
  irregularity::RailProfile profile_;
  ContactSurface surface_;
  double hertz_ = 0, speed_ = 0;
  int nv_ = 0, nt_ = 0;
  std::vector<double> wheel_x0_;
  std::vector<int> wheel_dof_;
  multibody::Workspace ws_;
  Eigen::VectorXd track_gravity_;
  double weight_n_ = 0;
  // Jacobian assembly (fixed patterns).
  std::vector<Eigen::Triplet<double>> constant_dq_, constant_dqd_, constant_dqdd_;
  Eigen::MatrixXd tangent_k_, tangent_c_;
  std::vector<std::pair<int, int>> vehicle_k_pattern_, vehicle_c_pattern_;
  // Explicit schemes: the block mass (constant for the vehicle's absolute
  // coordinates) factorised once.
  struct MassSolver;
  std::shared_ptr<MassSolver> mass_solver_;
  Eigen::VectorXd scratch_, zero_v_;
};

}  // namespace railvib::coupled
