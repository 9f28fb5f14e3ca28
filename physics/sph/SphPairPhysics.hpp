#pragma once
// The pair interactions of the SPH family (sph, rkpm, cspm, msph; SphHydro.hpp), each the
// contribution of neighbour j to the rates of owner i, with g = grad_i W^C_ij the method's
// (corrected) kernel gradient and u = v_ij . g:
//   mean pair (sphMeanPair), the paper's eqs. (1)-(3) and their variants:
//     drho_i/dt += w_j u                   w_j = m_j (mass continuity, eq. 1) or V_j ("volume",
//                                          times rho_i after the sum)
//     dv_i/dt   -= F_ij g                  symmetric  F = m_j p_j/rho_j^2 + m_j p_i/rho_i^2
//                                                         + m_j Pi_ij                 (eq. 2)
//                                          difference F = V_j p_j / rho_i - V_j p_i / rho_i
//                                                         + m_j Pi_ij
//     de_i/dt   += G_ij u                  symmetric    G = F_sym / 2                 (eq. 3)
//                                          own-pressure G = m_j p_i/rho_i^2 + m_j Pi_ij / 2
//                                          difference   G = V_j p_i / rho_i + m_j Pi_ij / 2
//   Riemann pair (sphRiemannPair), the contact SPH of Parshikov & Medin (2002) with the pair's
//   acoustic state (P*, v*) (physics/common/AcousticRiemann.hpp), u* = 2 (v_i - v*) . g:
//     drho_i/dt += w_j u*
//     dv_i/dt   -= 2 V_j / rho_i (P* - k p_i) g      k = 1 difference, 0 symmetric
//     de_i/dt   += (V_j / rho_i) P_e u*              P_e = p_i (difference) or P*
// With the plain kernel gradient the symmetric (and own-pressure) forms conserve the pair's
// momentum, m_i dv_i + m_j dv_j = 0, and its total energy, m_i (de_i + v_i . dv_i) + m_j (...) = 0
// (tests/test_pair_physics.cpp); the difference forms are exact for linear fields instead.
// The heat flux is ArtificialHeatFlux.hpp's heatFluxTerm, the viscosity monaghanViscosity.
#include "framework/base/Types.hpp"
#include "physics/common/AcousticRiemann.hpp"

namespace pecm {

enum class SphEnergyForm { Symmetric, OwnPressure, Difference };

// The forms of a run ([METHOD] continuity, momentum_form, energy_form).
struct SphPairForms {
  bool volumeContinuity = false;
  bool differenceMomentum = false;
  SphEnergyForm energy = SphEnergyForm::Symmetric;
};

// Owner i as its pair sums see it (once per owner).
struct SphOwner {
  double p = 0.0;
  double invRho = 0.0;    // 1 / rho_i
  double A = 0.0;         // p_i / rho_i^2
  double halfA = 0.0;     // A / 2
  double pOverRho = 0.0;  // p_i / rho_i
  static SphOwner of(double p, double rho) {
    SphOwner o;
    o.p = p;
    o.invRho = 1.0 / rho;
    o.A = p * o.invRho * o.invRho;
    o.halfA = 0.5 * o.A;
    o.pOverRho = p * o.invRho;
    return o;
  }
};

// Neighbour j's weights (once per particle and stage).
struct SphNeighbour {
  double m = 0.0;
  double V = 0.0;   // m_j / rho_j
  double mA = 0.0;  // m_j p_j / rho_j^2
  double Vp = 0.0;  // V_j p_j
};

template <int D>
struct SphPairRates {
  double drho = 0.0;
  Vec<D> dv = Vec<D>::Zero();
  double de = 0.0;
};

// F_ij of the momentum equation (dv_i/dt -= F_ij g).
inline double sphMomentumFactor(const SphPairForms& forms, const SphOwner& i, const SphNeighbour& j,
                                double Pi) {
  if (forms.differenceMomentum) return j.Vp * i.invRho + j.V * (-i.pOverRho) + j.m * Pi;
  return j.mA + j.m * i.A + j.m * Pi;
}

// G_ij of the energy equation (de_i/dt += G_ij v_ij . g).
inline double sphEnergyFactor(const SphPairForms& forms, const SphOwner& i, const SphNeighbour& j,
                              double Pi) {
  switch (forms.energy) {
    case SphEnergyForm::OwnPressure:
      return j.m * i.A + 0.5 * j.m * Pi;
    case SphEnergyForm::Difference:
      return j.V * i.pOverRho + 0.5 * j.m * Pi;
    case SphEnergyForm::Symmetric:
      break;
  }
  return j.mA * 0.5 + j.m * i.halfA + 0.5 * j.m * Pi;
}

inline double sphContinuityWeight(const SphPairForms& forms, const SphNeighbour& j) {
  return forms.volumeContinuity ? j.V : j.m;
}

template <int D>
inline SphPairRates<D> sphMeanPair(const SphPairForms& forms, const SphOwner& i,
                                   const SphNeighbour& j, const Vec<D>& vij, const Vec<D>& g,
                                   double Pi) {
  const double u = vij.dot(g);
  SphPairRates<D> r;
  r.drho = sphContinuityWeight(forms, j) * u;
  r.dv = -(sphMomentumFactor(forms, i, j, Pi) * g);
  r.de = sphEnergyFactor(forms, i, j, Pi) * u;
  return r;
}

template <int D>
inline SphPairRates<D> sphRiemannPair(const SphPairForms& forms, const SphOwner& i,
                                      const SphNeighbour& j, const Vec<D>& vi,
                                      const RiemannPairState<D>& star, const Vec<D>& g) {
  const double u = 2.0 * (vi - star.v).dot(g);
  const double VjOverRhoi = j.V * i.invRho;
  const double shift = forms.differenceMomentum ? i.p : 0.0;
  const double energyPressure = forms.energy == SphEnergyForm::Difference ? i.p : star.p;
  SphPairRates<D> r;
  r.drho = sphContinuityWeight(forms, j) * u;
  r.dv = -((2.0 * VjOverRhoi * (star.p - shift)) * g);
  r.de = energyPressure * VjOverRhoi * u;
  return r;
}

}  // namespace pecm
