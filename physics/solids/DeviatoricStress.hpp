#pragma once
// The deviatoric stress of a solid in D dimensions (docs/solids.md): its objective rate, its
// von Mises invariant and the radial return to the yield surface. S is held as its D x D
// in-plane part; the rest of the traceless 3 x 3 deviator is implied by the geometry:
//   1D (uniaxial strain): S_yy = S_zz = -S_xx / 2;
//   2D (plane strain):    S_zz = -(S_xx + S_yy), S_xz = S_yz = 0;
//   3D:                   tr S = 0.
// Rate (Jaumann, Libersky et al. 1993, Gray, Monaghan & Swift 2001 eq. 2.6), with the velocity
// gradient L_ab = d v_a / d x_b, strain rate eps = (L + L^T)/2 and spin W = (L - L^T)/2:
//   dS/dt = 2 G (eps - tr(eps)/3 I) + W S - S W.
// (The form S Omega - Omega S is this with Omega = -W, Omega_ab = (dv_b/dx_a -
// dv_a/dx_b)/2.) A rigid rotation x' = R x with R = exp(W t) leaves S as R S R^T: its norm and
// every invariant unchanged (S : (W S - S W) = 0 exactly).
// Radial return (Wilkins 1964): with J2 = S:S / 2 over the whole 3 x 3 deviator and the
// equivalent stress sigma = sqrt(3 J2), a state beyond the yield stress Y is scaled back onto
// the surface, S <- (Y / sigma) S, and the equivalent plastic strain grows by
// (sigma - Y) / (3 G).
#include <Eigen/Dense>
#include <cmath>

namespace pecm::solids {

template <int D>
using Tensor = Eigen::Matrix<double, D, D>;

// The Jaumann rate of the deviator S under velocity gradient L (L(a, b) = dv_a/dx_b), shear
// modulus G.
template <int D>
Tensor<D> jaumannRate(const Tensor<D>& s, const Tensor<D>& l, double g) {
  const Tensor<D> strain = 0.5 * (l + l.transpose());
  const Tensor<D> spin = 0.5 * (l - l.transpose());
  const Tensor<D> deviator = strain - (strain.trace() / 3.0) * Tensor<D>::Identity();
  return 2.0 * g * deviator + spin * s - s * spin;
}

// J2 = S:S / 2 of the whole 3 x 3 deviator that the in-plane part s stands for.
template <int D>
double secondInvariant(const Tensor<D>& s) {
  const double inPlane = s.squaredNorm();
  if constexpr (D == 3) {
    return 0.5 * inPlane;
  } else {
    // The 3 - D implied diagonal entries share -tr(s) equally.
    const double implied = s.trace() / (3 - D);
    return 0.5 * (inPlane + (3 - D) * implied * implied);
  }
}

// sqrt(3 J2): the uniaxial stress of the same distortion (1D: 3/2 |S_xx|).
template <int D>
double equivalentStress(const Tensor<D>& s) {
  return std::sqrt(3.0 * secondInvariant<D>(s));
}

// Scales s onto the yield surface if it lies beyond it; returns the plastic strain increment
// (sigma - Y) / (3 G), 0 for an elastic state. Y = 0 returns s to zero (a fluid, or a melted
// or fully damaged solid).
template <int D>
double radialReturn(Tensor<D>& s, double yield, double g) {
  const double sigma = equivalentStress<D>(s);
  if (!(sigma > yield)) return 0.0;
  s *= yield / sigma;
  return (sigma - yield) / (3.0 * g);
}

}  // namespace pecm::solids
