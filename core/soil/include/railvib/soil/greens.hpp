// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Surface Green's functions of a layered soil (layered_soil.hpp) for a
// vertical harmonic load on the surface: a point load, a uniform load over a
// disc, and the mean displacement over a disc due to a uniform load over an
// equal disc (the building block of rigid-ish footprints, footprint.hpp).
// Displacements are per unit total load [m/N], e^{+iωt}; vertical is positive
// in the direction of the load, radial positive away from the load.
//
// Wavenumber integration (one set of quadrature nodes per frequency, shared
// by every distance):
//   u(r) = (1/2π) ∫_0^∞ [G(k) − G_s(k)] S(k) J_n(kr) k dk + u_s(r),
// with G_s = G_zz(∞)/k the static kernel of the top layer, whose spatial
// field u_s is added in closed form (Boussinesq point: (1 − ν)/(2πμ* r);
// uniform disc: complete elliptic integrals; disc-to-disc mean at r ≥ 6a:
// 1/r (1 + a²/4r² + 15a⁴/64r⁴)). S(k) is the load shape (1, 2J1(ka)/ka or
// its square). Quadrature:
//   - [0, k_c], k_c = max(2 k_s,max, 8/h_top): adaptive Gauss–Kronrod
//     (15/7) panels on G(k)·k, started at the body-wave branch points and
//     refined until the Kronrod–Gauss difference is below 1e-9 of ∫|G k| dk,
//     which resolves the surface-wave poles (width ≈ β k_R with damping β);
//   - every panel at most 4π/r_max wide (two periods of J_n at the largest
//     r), so oscillation at 100 m is integrated as well as near the source;
//   - a second subtracted term c3 k (k² + α²)^{-3/2} (spatial field
//     c3 e^{−αr}/α) leaves a remainder ∝ (k_s/k)⁴, cut where it is below the
//     tolerance (≥ 6 k_s, ≥ 10/h_top for the layering's e^{−2kh}).
// Disc-to-disc means closer than 6a (overlapping or touching discs) are
// integrated without subtraction up to k = 80/a, plus the analytic k⁻³
// tail at r = 0.
// Accuracy (tests/soil/greens_test.cpp, docs/soil.md): Boussinesq < 1e-3,
// Rayleigh-pole far field at 20 wavelengths 0.9 % / 0.4°, identical layers
// 1e-11; the tolerance is relative to the near-field scale 1/r. The method
// needs damping β > 0 (β = 1e-3 is enough): the undamped Rayleigh pole lies
// on the real axis.
#include <complex>
#include <vector>

#include <railvib/soil/layered_soil.hpp>

namespace railvib::soil {

enum class LoadShape {
  point,      ///< a point load; r > 0
  disc,       ///< uniform pressure over a disc of radius a; any r ≥ 0
  disc_mean,  ///< mean over a disc of radius a centred at r, load uniform over an equal disc at 0
};

struct Source {
  LoadShape shape = LoadShape::point;
  double radius_m = 0;  ///< disc radius (disc shapes)
};

struct SurfaceResponse {
  std::vector<Complex> uz;  ///< vertical [m/N]
  std::vector<Complex> ur;  ///< radial [m/N] (empty unless asked; not for disc_mean)
};

/// Surface displacement at each distance r (m from the load centre) for a
/// unit total vertical load. `tolerance` is the target relative accuracy of
/// the wavenumber truncation (the cost grows like tolerance^{-1/4}). Throws
/// InputError for r ≤ 0 with a point load, r < 0, or a disc
/// radius ≤ 0.
[[nodiscard]] SurfaceResponse surface_response(const LayeredSoil& soil, const Source& source,
                                               const std::vector<double>& radii_m, bool radial = false,
                                               double tolerance = 1e-5);

/// Vertical displacement on a uniform grid of distances r_i = r0 + i·dr,
/// i < count (r0 > 0), for a point or disc load: the same integral as
/// surface_response, with J0 at kr ≥ 16 from its Hankel expansion advanced
/// along the grid by phase rotation (several times faster; relative
/// difference below 1e-7). Interpolate it (4-point Lagrange) for tables.
[[nodiscard]] std::vector<Complex> surface_response_grid(const LayeredSoil& soil, const Source& source, double r0_m,
                                                         double dr_m, std::size_t count, double tolerance = 1e-5);

/// Convenience: vertical point-load Green's function u_z(f, r) on a grid,
/// row-major (frequency, distance), for `railvib soil`. Frequencies are
/// shared among `threads` (≤ 0: hardware concurrency). f = 0 is evaluated at
/// 1e-3 Hz (the static limit of this formulation is degenerate).
[[nodiscard]] std::vector<Complex> point_greens_table(const std::vector<Layer>& layers,
                                                      const std::vector<double>& frequencies_hz,
                                                      const std::vector<double>& distances_m, int threads = 0);

/// The frequency at which a requested f is evaluated (f, or 1e-3 Hz for f < 1e-3).
[[nodiscard]] double evaluated_frequency_hz(double f_hz);

}  // namespace railvib::soil
