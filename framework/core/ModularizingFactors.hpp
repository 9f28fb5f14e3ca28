#pragma once
// The modularizing factors of a substantial matter (Ma & Zhao 2017, section 3): coefficients of the
// viscous pressure Pi (alpha, beta, eps), the heat flux H (g1, g2, eta) and the velocity
// adjustment Phi (delta, theta). Defaults are the paper's Table 3.
#include <string>

namespace pecm {

struct ModularizingFactors {
  double alpha = 1.0;   // linear (bulk) viscosity coefficient
  double beta = 2.0;    // quadratic (von Neumann-Richtmyer) viscosity coefficient
  double eps = 0.01;    // singularity guard of mu_ij: r^2 + eps h^2
  double g1 = 0.1;      // heat-flux coefficient on h c
  double g2 = 0.2;      // heat-flux coefficient on h^2 (|div v| - div v)
  double eta = 0.01;    // singularity guard of the heat flux
  double delta = 0.5;   // velocity adjustment coefficient
  double theta = 0.01;  // singularity guard of the velocity adjustment

  bool viscosityOn() const { return alpha != 0.0 || beta != 0.0; }
  bool heatFluxOn() const { return g1 != 0.0 || g2 != 0.0; }
  bool velocityAdjustmentOn() const { return delta != 0.0; }

  // The coefficients used between two matters: the arithmetic mean of each coefficient.
  static ModularizingFactors pair(const ModularizingFactors& a, const ModularizingFactors& b);

  std::string describe() const;
};

}  // namespace pecm
