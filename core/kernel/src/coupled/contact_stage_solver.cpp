// SPDX-License-Identifier: BSD-3-Clause
// The coupled system's structured implicit-stage solver (docs/simulation.md,
// "Fast step"). A stage r(q̂ + c_q x, v̂ + c_v x, â + c_a x, t) = 0 of
// r = [r_v; r_t] (coupled_system.hpp) is solved as
//
//  1. the track, linear and constant: S_t x_t = b_t − Φᵀ N with
//     S_t = c_a M_t + c_v C_t + c_q K_t factorised once (banded LDLᵀ) and
//     b_t = f_grav − M_t â_t − C_t v̂_t − K_t q̂_t; so x_t = x_t⁰ − Z_t Φᵀ N and
//     the rail height under wheel w is z_w⁰ − c_q Σ_j (φ_w Z_t φ_jᵀ) N_j:
//     one solve per stage, and the rail flexibility at the wheels read from
//     the band of Z_t = S_t⁻¹ (BandedInverse);
//  2. the vehicle, nearly linear (small pitch, linear suspensions): modified
//     Newton with S_v = c_a M_v + c_v C_v + c_q K_v at the nominal
//     configuration (factorised once), its residual evaluated exactly;
//  3. the contacts, the only strong nonlinearity: at each vehicle iteration
//     the Hertz laws N_w = 2 K_Hz δ_w^{3/2} with the linear responses of
//     track and vehicle eliminated, δ(N) = δ⁰ − F N, F = c_q (Φ Z_t Φᵀ + Eᵀ Z_v E)
//     (nw × nw), solved to round-off by Newton (on the diagonal of I + D F,
//     which dominates; the full matrix if that is slow).
//
// The track equations hold exactly for any N, so the stage's residual is the
// vehicle's r_v and the contact mismatch H(δ) − N: both are tested, scaled by
// the force scale. Nothing is assembled and nothing allocated per stage.
#include "contact_stage_solver.hpp"

#include "../numeric/all_finite.hpp"
#include <railvib/core/cpu_features.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/LU>

#include <railvib/coupled/banded_ldlt.hpp>
#include <railvib/multibody/dynamics.hpp>

namespace railvib::coupled {

namespace {

// Beyond this normalised size the entries of S⁻¹ are dropped (2⁻⁵⁶: a
// sixteenth of the unit round-off of the entries kept).
constexpr double kInverseCutoff = 0x1p-56;

constexpr const char* kNonFiniteHint =
    " (NaN or Inf: reduce dt, and check the stiffness, damping and mass values of the vehicle, track and foundation)";

// y = f − (M a + C v + K q) for constant sparse M, C, K: the diagonals at
// least an eighth full stored densely (streaming loops across the rows,
// which the compiler vectorises: a dense entry costs a quarter of a vector
// multiply-add, a sparse one an index load and scalar arithmetic, about
// eight times more), the entries of the sparser ones by rows (CSR, one
// index list for the three matrices, only the rows that have any). For the track: the rail, pad and
// ballast terms near the diagonal, and the far, nearly empty diagonals of
// the element ends and of the CLM's foundation coupling.
class ConstantOperator {
 public:
  void build(const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& C,
             const Eigen::SparseMatrix<double>& K) {
    n_ = static_cast<int>(M.rows());
    Eigen::SparseMatrix<double, Eigen::RowMajor> pattern = (M.cwiseAbs() + C.cwiseAbs() + K.cwiseAbs()).eval();
    pattern.makeCompressed();
    std::vector<int> count(static_cast<std::size_t>(2 * n_ + 1), 0);
    for (int i = 0; i < n_; ++i)
      for (int e = pattern.outerIndexPtr()[i]; e < pattern.outerIndexPtr()[i + 1]; ++e)
        ++count[static_cast<std::size_t>(pattern.innerIndexPtr()[e] - i + n_)];
    offset_.clear();
    std::vector<int> slot(static_cast<std::size_t>(2 * n_ + 1), -1);
    for (int o = -n_; o <= n_; ++o)
      if (8 * count[static_cast<std::size_t>(o + n_)] >= n_ - std::abs(o) && count[static_cast<std::size_t>(o + n_)] > 0) {
        slot[static_cast<std::size_t>(o + n_)] = static_cast<int>(offset_.size());
        offset_.push_back(o);
      }
    start_.assign(static_cast<std::size_t>(n_) + 1, 0);
    col_.clear();
    for (int i = 0; i < n_; ++i) {
      for (int e = pattern.outerIndexPtr()[i]; e < pattern.outerIndexPtr()[i + 1]; ++e) {
        const int j = pattern.innerIndexPtr()[e];
        if (slot[static_cast<std::size_t>(j - i + n_)] < 0) col_.push_back(j);
      }
      start_[static_cast<std::size_t>(i) + 1] = static_cast<int>(col_.size());
    }
    sparse_rows_.clear();
    for (int i = 0; i < n_; ++i)
      if (start_[static_cast<std::size_t>(i) + 1] > start_[static_cast<std::size_t>(i)]) sparse_rows_.push_back(i);
    const std::size_t dense = offset_.size() * static_cast<std::size_t>(n_);
    for (auto* v : {&m_, &c_, &k_}) v->assign(dense, 0.0);
    for (auto* v : {&ms_, &cs_, &ks_}) v->assign(col_.size(), 0.0);
    auto fill = [&](const Eigen::SparseMatrix<double>& a, std::vector<double>& diagonal, std::vector<double>& rows) {
      for (int j = 0; j < a.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it) {
          const int i = static_cast<int>(it.row()), d = slot[static_cast<std::size_t>(j - i + n_)];
          if (d >= 0) {
            diagonal[static_cast<std::size_t>(d) * n_ + i] += it.value();
          } else {
            const int* b = col_.data() + start_[static_cast<std::size_t>(i)];
            const int* e = col_.data() + start_[static_cast<std::size_t>(i) + 1];
            rows[static_cast<std::size_t>(std::lower_bound(b, e, j) - col_.data())] += it.value();
          }
        }
    };
    fill(M, m_, ms_);
    fill(C, c_, cs_);
    fill(K, k_, ks_);
    // Which of M, C, K each dense diagonal holds: a track's dampers (pads,
    // ballast, foundation) sit on 5 of its 11–13 diagonals, and a product
    // with an empty one adds only a signed zero, so it is not streamed.
    holds_.assign(offset_.size(), 0);
    for (std::size_t d = 0; d < offset_.size(); ++d)
      for (int i = 0; i < n_; ++i) {
        const std::size_t e = d * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i);
        holds_[d] = static_cast<unsigned char>(holds_[d] | (m_[e] != 0.0 ? kHoldsM : 0) | (c_[e] != 0.0 ? kHoldsC : 0) | (k_[e] != 0.0 ? kHoldsK : 0));
      }
    avx2_ = numeric::cpu_has_avx2();
  }

  /// y = f − (M a + C v + K q); f and a may be null (zero).
  void residual(const double* __restrict f, const double* __restrict q, const double* __restrict v,
                const double* __restrict a, double* __restrict y) const {
    if (avx2_) diagonals_avx2(f, q, v, a, y);
    else diagonals(f, q, v, a, y);
    for (const int i : sparse_rows_) {
      const int b = start_[static_cast<std::size_t>(i)], e = start_[static_cast<std::size_t>(i) + 1];
      double s = 0;
      for (int x = b; x < e; ++x) {
        const auto j = static_cast<std::size_t>(col_[static_cast<std::size_t>(x)]);
        s += cs_[static_cast<std::size_t>(x)] * v[j] + ks_[static_cast<std::size_t>(x)] * q[j];
      }
      if (a != nullptr)
        for (int x = b; x < e; ++x) s += ms_[static_cast<std::size_t>(x)] * a[col_[static_cast<std::size_t>(x)]];
      y[i] -= s;
    }
  }

 private:
  // The dense diagonals, four wide where the processor has AVX2 (chosen at
  // run time; the same arithmetic, the same results).
  [[gnu::always_inline]] inline void diagonal_loops(const double* __restrict f, const double* __restrict q,
                                                    const double* __restrict v, const double* __restrict a,
                                                    double* __restrict y) const {
    for (int i = 0; i < n_; ++i) y[i] = f != nullptr ? f[i] : 0.0;
    for (std::size_t d = 0; d < offset_.size(); ++d) {
      const int o = offset_[d], lo = std::max(0, -o), hi = std::min(n_, n_ - o);
      const double* __restrict cd = c_.data() + d * static_cast<std::size_t>(n_);
      const double* __restrict kd = k_.data() + d * static_cast<std::size_t>(n_);
      if ((holds_[d] & kHoldsC) != 0) {
        for (int i = lo; i < hi; ++i) y[i] -= cd[i] * v[i + o] + kd[i] * q[i + o];
      } else if ((holds_[d] & kHoldsK) != 0) {
        for (int i = lo; i < hi; ++i) y[i] -= kd[i] * q[i + o];
      }
      if (a != nullptr && (holds_[d] & kHoldsM) != 0) {
        const double* __restrict md = m_.data() + d * static_cast<std::size_t>(n_);
        for (int i = lo; i < hi; ++i) y[i] -= md[i] * a[i + o];
      }
    }
  }
  void diagonals(const double* f, const double* q, const double* v, const double* a, double* y) const {
    diagonal_loops(f, q, v, a, y);
  }
  RAILVIB_TARGET("avx2") void diagonals_avx2(const double* f, const double* q, const double* v, const double* a,
                                             double* y) const {
    diagonal_loops(f, q, v, a, y);
  }

  static constexpr unsigned char kHoldsM = 1, kHoldsC = 2, kHoldsK = 4;
  int n_ = 0;
  bool avx2_ = false;
  std::vector<unsigned char> holds_;  ///< per dense diagonal: kHolds* of the matrices with an entry there
  std::vector<int> offset_;       ///< j − i of each dense diagonal (entry (i, i + o) at [d n + i] of m_, c_, k_)
  std::vector<double> m_, c_, k_;
  std::vector<int> start_, col_;  ///< the other entries, by rows
  std::vector<int> sparse_rows_;  ///< the rows that have any of them
  std::vector<double> ms_, cs_, ks_;
};

// y_j −= Σ_m f_m z_m[j] for j in [lo, hi]: the track's response to one
// wheel's contact force, from the four rows of Z_t of its element. Four wide
// where the processor has AVX2 (chosen at run time; the same arithmetic in
// the same order, so the same results).
[[gnu::always_inline]] inline void rows4_loop(double* __restrict y, const double* __restrict z0,
                                              const double* __restrict z1, const double* __restrict z2,
                                              const double* __restrict z3, const std::array<double, 4>& f, int lo,
                                              int hi) {
  const double f0 = f[0], f1 = f[1], f2 = f[2], f3 = f[3];
  for (int j = lo; j <= hi; ++j) y[j] -= f0 * z0[j] + f1 * z1[j] + f2 * z2[j] + f3 * z3[j];
}
void rows4_default(double* y, const std::array<const double*, 4>& z, const std::array<double, 4>& f, int lo, int hi) {
  rows4_loop(y, z[0], z[1], z[2], z[3], f, lo, hi);
}
RAILVIB_TARGET("avx2") void rows4_avx2(double* y, const std::array<const double*, 4>& z, const std::array<double, 4>& f,
                                       int lo, int hi) {
  rows4_loop(y, z[0], z[1], z[2], z[3], f, lo, hi);
}
void subtract_rows4(double* y, const std::array<const double*, 4>& z, const std::array<double, 4>& f, int lo, int hi) {
  if (numeric::cpu_has_avx2()) rows4_avx2(y, z, f, lo, hi);
  else rows4_default(y, z, f, lo, hi);
}

class ContactStageSolverImpl final : public StageSolver {
 public:
  ContactStageSolverImpl(CoupledSystem& sys, const StageCoefficients& c, const NewtonOptions& o)
      : sys_(sys), c_(c), o_(o), ws_(sys.vehicle().mb) {}


  /// False when an iteration matrix is not positive definite.
  bool prepare() {
    const auto& track = sys_.track();
    nv_ = sys_.vehicle_dofs();
    nt_ = sys_.track_dofs();
    nw_ = sys_.wheelsets();
    Eigen::SparseMatrix<double> st = c_.c_a * track.M() + c_.c_v * track.C() + c_.c_q * track.K();
    if (!track_lu_.compute(st)) return false;
    // Without c_q the contacts do not feel the track's flexibility (the
    // stage of a consistent initial acceleration): no Z_t, a second solve.
    flexible_ = c_.c_q != 0.0;
    if (flexible_) track_z_.compute(track_lu_, kInverseCutoff);
    track_rows_.build(track.M(), track.C(), track.K());
    // Vehicle: M at the nominal configuration (constant in the absolute
    // coordinates of eqs. 19–36), K and C its tangent there.
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nv_);
    multibody::evaluate(sys_.vehicle().mb, ws_, q0, q0, 0.0);
    const Eigen::MatrixXd& kv = sys_.nominal_tangent_k();
    const Eigen::MatrixXd& cv = sys_.nominal_tangent_c();
    Eigen::MatrixXd sv = c_.c_a * Eigen::MatrixXd(ws_.M) + c_.c_v * cv + c_.c_q * kv;
    vehicle_rows_.build(ws_.M, cv.sparseView(), kv.sparseView());
    if (!vehicle_lu_.compute(sv)) return false;
    vehicle_z_.compute(vehicle_lu_, kInverseCutoff);

    xt_.resize(nt_);
    bt_.resize(nt_);
    xv_.resize(nv_);
    rv_.resize(nv_);
    dv_.resize(nv_);
    for (Eigen::VectorXd* z : {&r_last_, &q_last_, &v_last_, &a_last_, &dq_, &dvel_, &da_}) z->setZero(nv_);
    wheel_.resize(static_cast<std::size_t>(nw_));
    first_.assign(static_cast<std::size_t>(nw_), 0);
    last_.assign(static_cast<std::size_t>(nw_), nw_ - 1);
    n_.setZero(nw_);
    n_new_.setZero(nw_);
    dn_.setZero(nw_);
    g_.setZero(nw_);
    dh_.setZero(nw_);
    delta_base_.setZero(nw_);
    ft_.setZero(nw_, nw_);
    fv_.setZero(nw_, nw_);
    f_.setZero(nw_, nw_);
    jac_.setZero(nw_, nw_);
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nw_);
    for (int w = 0; w < nw_; ++w)
      for (int j = 0; j < nw_; ++j) fv_(w, j) = c_.c_q * vehicle_z_(sys_.wheel_dof(w), sys_.wheel_dof(j));
    vehicle_coupling_range();
    return true;
  }

  const StageCoefficients& coefficients() const override { return c_; }
  int iterations() const override { return iterations_; }

  bool solve(const ImplicitStage& s, Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
             std::string& why) override {
    const Eigen::VectorXd &qh = *s.q_hat, &vh = *s.v_hat;
    const double* ah = s.a_hat != nullptr ? s.a_hat->data() : nullptr;
    const double tol = o_.tolerance * sys_.force_scale();
    iterations_ = 0;

    // 1. Track response without contact forces, and the rail at the wheels.
    track_rows_.residual(sys_.track_gravity().data(), qh.data() + nv_, vh.data() + nv_, ah != nullptr ? ah + nv_ : nullptr,
                         xt_.data());
    if (!flexible_) bt_ = xt_;
    track_lu_.solve_in_place(xt_.data());
    locate_wheels(s.t, qh);
    flexibility();

    // 2.–3. Vehicle iterations with the contacts solved exactly inside.
    xv_ = x.head(nv_);
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < o_.max_iterations; ++it) {
      vehicle_state(s, xv_, q, v, a);
      const bool estimate = it == 0 && have_last_;
      if (estimate) {
        // The first iterate's vehicle residual from the last exact one and
        // the nominal tangent: it only seeds the Newton step, the stage is
        // accepted on exact residuals.
        for (int i = 0; i < nv_; ++i) {
          dq_[i] = q[i] - q_last_[i];
          dvel_[i] = v[i] - v_last_[i];
          da_[i] = a[i] - a_last_[i];
        }
        vehicle_rows_.residual(nullptr, dq_.data(), dvel_.data(), da_.data(), rv_.data());
        rv_ = r_last_ - rv_;
      } else {
        multibody::residual(sys_.vehicle().mb, ws_, q.head(nv_), v.head(nv_), a.head(nv_), s.t, rv_);
        r_last_ = rv_;
        q_last_ = q.head(nv_);
        v_last_ = v.head(nv_);
        a_last_ = a.head(nv_);
        have_last_ = true;
      }
      double mismatch = 0;
      int worst_wheel = -1;
      for (int w = 0; w < nw_; ++w) {
        rv_[sys_.wheel_dof(w)] -= n_[w];
        const double m = std::abs(hertz(penetration(w, q)) - n_[w]);
        if (!(m <= mismatch)) {
          mismatch = m;
          worst_wheel = w;
        }
      }
      ++iterations_;
      const double residual = rv_.lpNorm<Eigen::Infinity>();
      if (!std::isfinite(residual) || !std::isfinite(mismatch)) {
        std::ostringstream m;
        m << "non-finite residual at t = " << s.t << " s at ";
        const auto bad = static_cast<int>(numeric::first_non_finite(rv_.data(), static_cast<std::size_t>(nv_)));
        int wheel = 0;
        while (wheel < nw_ - 1 && std::isfinite(hertz(penetration(wheel, q)) - n_[wheel])) ++wheel;
        if (bad < nv_) m << sys_.dof_name(bad);
        else m << "the contact of wheelset " << wheel;
        m << origin(s) << kNonFiniteHint;
        why = m.str();
        return false;
      }
      if (!estimate && residual <= tol && mismatch <= tol) return finish(s, x, q, v, a, why);

      // Vehicle: modified Newton step at the current contact forces …
      dv_ = rv_;
      vehicle_lu_.solve_in_place(dv_.data());
      xv_ -= dv_;
      // … then the contact forces that the linear responses of the vehicle
      // and the track make consistent with the Hertz laws.
      for (int w = 0; w < nw_; ++w) {
        const auto& c = wheel_[static_cast<std::size_t>(w)];
        const double z_wheel = qh[sys_.wheel_dof(w)] + c_.c_q * xv_[sys_.wheel_dof(w)];
        delta_base_[w] = c.z_free - z_wheel + c.surface + coupled(fv_, w, n_);
      }
      if (!solve_contacts(tol)) {
        std::ostringstream m;
        m << "the contact forces did not converge at t = " << s.t << " s (try a smaller dt)";
        why = m.str();
        return false;
      }
      dn_ = n_new_ - n_;
      for (int w = 0; w < nw_; ++w) {
        if (dn_[w] == 0.0) continue;
        const int d = sys_.wheel_dof(w), wz = vehicle_z_.width();
        const double* z = vehicle_z_.row(d);
        for (int j = std::max(0, d - wz); j <= std::min(nv_ - 1, d + wz); ++j) xv_[j] += dn_[w] * z[j - d + wz];
      }
      n_ = n_new_;
      const double step = std::max((dv_.lpNorm<Eigen::Infinity>()) / std::max(xv_.lpNorm<Eigen::Infinity>(), 1e-300),
                                   dn_.lpNorm<Eigen::Infinity>() / std::max(n_.lpNorm<Eigen::Infinity>(), 1e-300));
      if (!estimate && increments_at_round_off(step, previous)) {
        vehicle_state(s, xv_, q, v, a);
        return finish(s, x, q, v, a, why);
      }
      previous = step;
      if (it + 1 == o_.max_iterations) {
        Eigen::Index worst = 0;
        rv_.cwiseAbs().maxCoeff(&worst);
        std::ostringstream m;
        m << "Newton iterations did not converge in " << o_.max_iterations << " iterations at t = " << s.t
          << " s: largest residual ";
        if (mismatch > std::abs(rv_[worst]) && worst_wheel >= 0)
          m << mismatch << " N in the contact of wheelset " << worst_wheel;
        else
          m << std::abs(rv_[worst]) << " at " << sys_.dof_name(static_cast<int>(worst));
        m << " (tolerance " << tol << "; try a smaller dt)";
        why = m.str();
      }
    }
    return false;
  }

 private:
  struct Wheel {
    int element = -1;           ///< rail element under the wheel (−1: rigid rail)
    std::array<int, 4> dof{};   ///< track-local DOFs (−1: clamped)
    std::array<double, 4> phi{};
    double z_free = 0;          ///< rail height without contact forces [m]
    double surface = 0;         ///< irregularity (and defects) under the wheel [m]
    int dof_min = 0, dof_max = 0;  ///< smallest and largest of the element's DOFs
  };

  // Where a NaN or Inf came in, when the stage's own inputs (the state of
  // the step before) already hold one: the solves spread it everywhere.
  std::string origin(const ImplicitStage& s) const {
    for (const Eigen::VectorXd* in : {s.q_hat, s.v_hat, s.a_hat}) {
      if (in == nullptr) continue;
      const auto n = static_cast<std::size_t>(in->size());
      if (const std::size_t i = numeric::first_non_finite(in->data(), n); i < n)
        return ", from a non-finite state of " + sys_.dof_name(static_cast<int>(i)) + " before the step";
    }
    return "";
  }

  static bool increments_at_round_off(double step, double previous) {
    // As the assembled solver: at the last bits, or no longer halving deep
    // inside the converged range (relative increments).
    return step <= 64 * std::numeric_limits<double>::epsilon() || (step > 0.5 * previous && step <= 1e-8);
  }

  double hertz(double delta) const { return delta > 0 ? 2.0 * sys_.hertz_constant() * delta * std::sqrt(delta) : 0.0; }

  // δ_w at the stage state q, the track part of q from x_t⁰ and the current N.
  double penetration(int w, const Eigen::VectorXd& q) const {
    const auto& c = wheel_[static_cast<std::size_t>(w)];
    return c.z_free - coupled(ft_, w, n_) - q[sys_.wheel_dof(w)] + c.surface;
  }

  void vehicle_state(const ImplicitStage& s, const Eigen::VectorXd& xv, Eigen::VectorXd& q, Eigen::VectorXd& v,
                     Eigen::VectorXd& a) const {
    q.head(nv_) = s.q_hat->head(nv_) + c_.c_q * xv;
    v.head(nv_) = s.v_hat->head(nv_) + c_.c_v * xv;
    if (s.a_hat != nullptr) a.head(nv_) = s.a_hat->head(nv_) + c_.c_a * xv;
    else a.head(nv_) = c_.c_a * xv;
  }

  void locate_wheels(double t, const Eigen::VectorXd& qh) {
    for (int w = 0; w < nw_; ++w) {
      auto& c = wheel_[static_cast<std::size_t>(w)];
      const double xw = sys_.wheel_x(w, t);
      const track::RailPoint p = sys_.track().locate(xw);
      c.element = p.element;
      c.dof = p.dof;
      c.phi = p.N;
      c.surface = sys_.surface_height(w, t);
      c.z_free = 0;
      if (p.element < 0) continue;
      c.dof_min = nt_;
      c.dof_max = -1;
      for (int d : p.dof)
        if (d >= 0) {
          c.dof_min = std::min(c.dof_min, d);
          c.dof_max = std::max(c.dof_max, d);
        }
      for (int i = 0; i < 4; ++i)
        if (p.dof[static_cast<std::size_t>(i)] >= 0) {
          const int d = p.dof[static_cast<std::size_t>(i)];
          c.z_free += p.N[static_cast<std::size_t>(i)] * (qh[nv_ + d] + c_.c_q * xt_[d]);
        }
    }
  }

  // F_t = c_q Φ Z_t Φᵀ between the wheels on the flexible rail, and F = F_t + F_v.
  void flexibility() {
    first_ = vehicle_first_;
    last_ = vehicle_last_;
    if (!flexible_) {
      f_ = fv_;
      return;
    }
    const int wz = track_z_.width();
    for (int w = 0; w < nw_; ++w) {
      const auto& a = wheel_[static_cast<std::size_t>(w)];
      for (int j = w + 1; j < nw_; ++j) ft_(w, j) = ft_(j, w) = 0.0;
      ft_(w, w) = 0.0;
      if (a.element < 0) continue;
      for (int j = w; j < nw_; ++j) {
        const auto& b = wheel_[static_cast<std::size_t>(j)];
        // Wheels further apart than the band of Z_t do not feel each other
        // through the rail (DOFs grow along the track with the elements).
        if (b.element < 0 || b.dof_min - a.dof_max > wz || a.dof_min - b.dof_max > wz) continue;
        double f = 0;
        for (int i = 0; i < 4; ++i) {
          const int di = a.dof[static_cast<std::size_t>(i)];
          if (di < 0) continue;
          for (int k = 0; k < 4; ++k) {
            const int dk = b.dof[static_cast<std::size_t>(k)];
            if (dk < 0 || std::abs(dk - di) > wz) continue;
            f += a.phi[static_cast<std::size_t>(i)] * track_z_(di, dk) * b.phi[static_cast<std::size_t>(k)];
          }
        }
        if (f == 0.0) continue;
        ft_(w, j) = ft_(j, w) = c_.c_q * f;
        const auto uw = static_cast<std::size_t>(w), uj = static_cast<std::size_t>(j);
        first_[uw] = std::min(first_[uw], j);
        last_[uw] = std::max(last_[uw], j);
        first_[uj] = std::min(first_[uj], w);
        last_[uj] = std::max(last_[uj], w);
      }
    }
    f_ = ft_ + fv_;
  }

  // The wheelsets j with F(j, w) ≠ 0 lie in first_[w] … last_[w]: a wheel
  // feels only those of its own vehicle (vehicle_first_ … vehicle_last_,
  // constant) and of the rail within the band of Z_t (added per stage).
  void vehicle_coupling_range() {
    vehicle_first_.assign(static_cast<std::size_t>(nw_), 0);
    vehicle_last_.assign(static_cast<std::size_t>(nw_), 0);
    for (int w = 0; w < nw_; ++w) {
      int lo = w, hi = w;
      for (int j = 0; j < nw_; ++j)
        if (fv_(j, w) != 0.0) {
          lo = std::min(lo, j);
          hi = std::max(hi, j);
        }
      vehicle_first_[static_cast<std::size_t>(w)] = lo;
      vehicle_last_[static_cast<std::size_t>(w)] = hi;
    }
  }

  // (F N)_w for one of the symmetric nw × nw matrices, over the coupled wheels.
  double coupled(const Eigen::MatrixXd& f, int w, const Eigen::VectorXd& n) const {
    const int lo = first_[static_cast<std::size_t>(w)], len = last_[static_cast<std::size_t>(w)] - lo + 1;
    return f.col(w).segment(lo, len).dot(n.segment(lo, len));
  }

  // N = H(δ_base − F N) for n_new_, from n_. Newton on the diagonal of
  // I + D F (D = dH/dδ): the wheels interact only through the suspensions
  // and the rail between them, far less than each with its own contact; the
  // full matrix takes over if the iterations stop contracting fast.
  bool solve_contacts(double tol) {
    n_new_ = n_;
    const double target = 1e-3 * tol;
    double previous = std::numeric_limits<double>::infinity();
    for (int it = 0; it < 60; ++it) {
      double worst = 0;
      for (int w = 0; w < nw_; ++w) {
        const double delta = delta_base_[w] - coupled(f_, w, n_new_);
        double h = 0, dh = 0;
        if (delta > 0) {
          const double r = std::sqrt(delta);
          h = 2.0 * sys_.hertz_constant() * delta * r;
          dh = 3.0 * sys_.hertz_constant() * r;
        }
        g_[w] = n_new_[w] - h;
        dh_[w] = dh;
        worst = std::max(worst, std::abs(g_[w]));
      }
      if (worst <= target || worst <= 4 * std::numeric_limits<double>::epsilon() * n_new_.lpNorm<Eigen::Infinity>())
        return true;
      if (it < 8 && worst < 0.1 * previous + target) {
        for (int w = 0; w < nw_; ++w) n_new_[w] -= g_[w] / (1.0 + dh_[w] * f_(w, w));
      } else {
        jac_ = dh_.asDiagonal() * f_;
        jac_.diagonal().array() += 1.0;
        lu_.compute(jac_);
        dn_ = lu_.solve(g_);
        n_new_ -= dn_;
      }
      previous = worst;
      if (!std::isfinite(worst)) return false;
    }
    return false;
  }

  bool finish(const ImplicitStage& s, Eigen::VectorXd& x, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
              std::string& why) {
    if (!flexible_) {
      xt_ = bt_;
      for (int w = 0; w < nw_; ++w) {
        const auto& c = wheel_[static_cast<std::size_t>(w)];
        if (c.element < 0) continue;
        for (int i = 0; i < 4; ++i)
          if (c.dof[static_cast<std::size_t>(i)] >= 0) xt_[c.dof[static_cast<std::size_t>(i)]] -= n_[w] * c.phi[static_cast<std::size_t>(i)];
      }
      track_lu_.solve_in_place(xt_.data());
    }
    // The track's response to the contact forces, from the rows of Z_t: the
    // four DOFs of a wheel's element together where their rows overlap.
    const int wz = flexible_ ? track_z_.width() : 0;
    for (int w = 0; w < nw_ && flexible_; ++w) {
      const auto& c = wheel_[static_cast<std::size_t>(w)];
      if (c.element < 0 || n_[w] == 0.0) continue;
      int used = 0, dmin = nt_, dmax = -1;
      std::array<int, 4> d{};
      std::array<double, 4> f{};
      std::array<const double*, 4> z{};
      for (int i = 0; i < 4; ++i) {
        if (c.dof[static_cast<std::size_t>(i)] < 0) continue;
        d[static_cast<std::size_t>(used)] = c.dof[static_cast<std::size_t>(i)];
        f[static_cast<std::size_t>(used)] = n_[w] * c.phi[static_cast<std::size_t>(i)];
        z[static_cast<std::size_t>(used)] = track_z_.row(d[static_cast<std::size_t>(used)]) + wz - d[static_cast<std::size_t>(used)];
        dmin = std::min(dmin, d[static_cast<std::size_t>(used)]);
        dmax = std::max(dmax, d[static_cast<std::size_t>(used)]);
        ++used;
      }
      // z[m][j] = Z(d_m, j) for |j − d_m| ≤ wz.
      const int lo = std::max(0, dmax - wz), hi = std::min(nt_ - 1, dmin + wz);
      if (used == 4 && lo <= hi) {
        subtract_rows4(xt_.data(), z, f, lo, hi);
      } else if (lo <= hi) {
        for (int m = 0; m < used; ++m)
          for (int j = lo; j <= hi; ++j) xt_[j] -= f[static_cast<std::size_t>(m)] * z[static_cast<std::size_t>(m)][j];
      }
      for (int m = 0; m < used; ++m) {  // the fringes outside the common range
        const auto aa = static_cast<std::size_t>(m);
        const int first = std::max(0, d[aa] - wz), last = std::min(nt_ - 1, d[aa] + wz);
        if (lo > hi) {  // no common range (a band narrower than the element)
          for (int j = first; j <= last; ++j) xt_[j] -= f[aa] * z[aa][j];
          continue;
        }
        for (int j = first; j < lo; ++j) xt_[j] -= f[aa] * z[aa][j];
        for (int j = hi + 1; j <= last; ++j) xt_[j] -= f[aa] * z[aa][j];
      }
    }
    x.head(nv_) = xv_;
    // x, q, v, a of the track in one pass (and a sum that a NaN or Inf
    // anywhere would make non-finite).
    {
      const double *qh = s.q_hat->data() + nv_, *vh = s.v_hat->data() + nv_;
      const double* ah = s.a_hat != nullptr ? s.a_hat->data() + nv_ : nullptr;
      double *xo = x.data() + nv_, *qo = q.data() + nv_, *vo = v.data() + nv_, *ao = a.data() + nv_;
      const double cq = c_.c_q, cv = c_.c_v, ca = c_.c_a;
      const double* xi = xt_.data();
      for (int i = 0; i < nt_; ++i) {
        xo[i] = xi[i];
        qo[i] = qh[i] + cq * xi[i];
        vo[i] = vh[i] + cv * xi[i];
      }
      if (ah != nullptr)
        for (int i = 0; i < nt_; ++i) ao[i] = ah[i] + ca * xi[i];
      else
        for (int i = 0; i < nt_; ++i) ao[i] = ca * xi[i];
      finite_ = numeric::all_finite(xi, static_cast<std::size_t>(nt_));
    }
    x.head(nv_) = xv_;
    if (!finite_) {
      std::ostringstream m;
      const auto bad = static_cast<int>(numeric::first_non_finite(xt_.data(), static_cast<std::size_t>(nt_)));
      m << "non-finite track state at t = " << s.t << " s at " << sys_.dof_name(nv_ + bad) << origin(s) << kNonFiniteHint;
      why = m.str();
      return false;
    }
    return true;
  }

  CoupledSystem& sys_;
  StageCoefficients c_;
  NewtonOptions o_;
  multibody::Workspace ws_;
  int nv_ = 0, nt_ = 0, nw_ = 0, iterations_ = 0;
  BandedLdlt track_lu_, vehicle_lu_;
  BandedInverse track_z_, vehicle_z_;
  ConstantOperator track_rows_, vehicle_rows_;
  std::vector<Wheel> wheel_;
  std::vector<int> first_, last_;  ///< per wheelset, the range of the wheelsets it is coupled to
  std::vector<int> vehicle_first_, vehicle_last_;  ///< the same through the vehicle alone
  bool finite_ = true;
  bool flexible_ = true;  ///< c_q ≠ 0: contacts see the rail flexibility (Z_t computed)
  Eigen::VectorXd xt_, bt_, xv_, rv_, dv_;
  bool have_last_ = false;  ///< r_last_ holds an exact vehicle residual (contact forces excluded) at *_last_
  Eigen::VectorXd r_last_, q_last_, v_last_, a_last_, dq_, dvel_, da_;
  Eigen::VectorXd n_, n_new_, dn_, g_, dh_, delta_base_;  ///< per wheelset
  Eigen::MatrixXd ft_, fv_, f_, jac_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace

std::unique_ptr<StageSolver> make_contact_stage_solver(CoupledSystem& system, const StageCoefficients& c,
                                                       const NewtonOptions& o) {
  auto s = std::make_unique<ContactStageSolverImpl>(system, c, o);
  if (!s->prepare()) return nullptr;
  return s;
}

}  // namespace railvib::coupled
