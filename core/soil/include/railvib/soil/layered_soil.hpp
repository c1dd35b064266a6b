// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Horizontally layered visco-elastic half-space (layer.hpp) and its surface
// flexibility in the wavenumber domain.
//
// Method: direct stiffness matrices of Kausel & Roësset (1981, "Stiffness
// matrices for layered soils", BSSA 71) for P-SV waves, written with the
// layer's down-going waves normalised at its top and up-going waves at its
// bottom, so that only decaying exponentials e^{−ν h} (Re ν ≥ 0) appear:
// the layer matrices stay bounded for any thickness and frequency (no
// growing exponentials). The layers are condensed bottom-up onto the surface
// (K_top = A − B (D + K_below)⁻¹ C, 2×2 blocks), so the cost per wavenumber
// is one 4×4 inverse per layer.
//
// Conventions: e^{+iωt}; hysteretic damping β as complex Lamé moduli
// μ(1 + 2iβ), λ(1 + 2iβ) (DESIGN §3); z is depth inside the solid, so the
// vertical kernel is the displacement in the direction of a downward load.
// Axisymmetric loads use Hankel transforms: for a surface pressure q(r) with
// Q(k) = ∫ q(r) J0(kr) r dr,
//   u_z(r) = ∫ G_zz(k) Q(k) J0(kr) k dk,   u_r(r) = ∫ G_rz(k) Q(k) J1(kr) k dk,
// (this is the same algebra as the plane-strain problem with u_x ∝ sin kx,
// u_z ∝ cos kx). For a point load P, Q = P / 2π.
// At large k the kernel tends to the static one of the top layer,
// G_zz ≈ (1 − ν)/(μ* k), G_rz ≈ −(1 − 2ν)/(2 μ* k) (μ* complex), which the
// spatial integration subtracts and adds back in closed form (Boussinesq).
#include <complex>
#include <vector>

#include <railvib/soil/layer.hpp>

namespace railvib::soil {

/// The revision of the soil's numerics (kernels, Bessel functions,
/// quadratures), part of every key of the soil cache (the free-field
/// transfer functions, the decoupling check): a cache written by code whose
/// numbers differ, even in their last bits, is then not read, and a warm run
/// gives the bits a cold one gives. Raise it with any such change.
/// 2: the vectorised Hankel rows (0.9.0, issue 23; 2e-12 relative).
inline constexpr int kSoilNumericsRevision = 2;

using Complex = std::complex<double>;

/// Surface flexibility in the Hankel domain per unit vertical load: vertical
/// (zz) and radial (rz) displacement; xz is the vertical displacement for a
/// unit horizontal load, equal to rz by reciprocity.
struct SurfaceKernel {
  Complex zz, rz, zr, rr;
};

/// The soil at one circular frequency ω > 0: complex moduli and wavenumbers
/// precomputed; kernel(k) evaluates the surface flexibility at real k ≥ 0.
class LayeredSoil {
 public:
  /// Throws InputError for an empty list or a bad layer, and for
  /// ω ≤ 0 (the static limit is degenerate in this formulation: use a small ω).
  LayeredSoil(const std::vector<Layer>& layers, double omega_rad_s);

  [[nodiscard]] double omega() const noexcept { return omega_; }
  [[nodiscard]] std::size_t layer_count() const noexcept { return mu_.size(); }
  [[nodiscard]] SurfaceKernel kernel(double k) const;

  /// Large-k limit coefficients of the top layer: G_zz ≈ zz_static / k,
  /// G_rz ≈ rz_static / k.
  [[nodiscard]] Complex zz_static() const noexcept { return zz_static_; }
  [[nodiscard]] Complex rz_static() const noexcept { return rz_static_; }

  /// Real parts of the body wavenumbers (ω/c) of every layer: where the
  /// kernel has branch points.
  [[nodiscard]] const std::vector<double>& branch_points() const noexcept { return branch_; }
  /// Largest shear wavenumber Re(ω/c_s) over the layers (all surface-wave
  /// poles lie below about 1.1 times it).
  [[nodiscard]] double max_shear_wavenumber() const noexcept { return ks_max_; }
  [[nodiscard]] double top_thickness_m() const noexcept { return h_top_; }

 private:
  double omega_;
  std::vector<Complex> mu_, kp2_, ks2_;
  std::vector<double> h_;
  std::vector<double> branch_;
  double ks_max_ = 0, h_top_ = 0;
  Complex zz_static_, rz_static_;
};

/// Rayleigh wavenumber of a homogeneous undamped half-space made of `layer`
/// at ω: the real root k > ω/c_s of det K_halfspace(k) (the pole of the
/// stiffness-method kernel), found by bracketing and bisection.
[[nodiscard]] double rayleigh_wavenumber(const Layer& layer, double omega_rad_s);

}  // namespace railvib::soil
