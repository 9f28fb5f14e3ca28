#pragma once
// Monaghan's (1992) artificial viscosity in the forms of the three hydro families. For an
// approaching pair (v_ij . x_ij < 0)
//   mu_ij = h_ij v_ij . x_ij / (r_ij^2 + eps h_ij^2)            (< 0)
// and the bracket (-alpha c_ij mu_ij + beta mu_ij^2) (>= 0) is
//   SPH, the paper's eq. (2):      Pi_ij = bracket / rho_ij          (monaghanViscosity)
//   PECM, the paper's section 3:   Pi_ij = bracket * rho_ij, a pressure (pecmViscousPressure)
// with pair means h_ij, c_ij, rho_ij (arithmetic); a receding pair has Pi_ij = 0 and mu_ij = 0.
// Both are symmetric in (i, j): v_ji . x_ji = v_ij . x_ij.
namespace pecm {

struct ViscosityTerm {
  double pi = 0.0;  // Pi_ij (SPH: J/kg per kg/m^3, i.e. m^5 / (kg s^2); PECM: Pa)
  double mu = 0.0;  // mu_ij (m/s), for the signal-speed time step
};

inline double approachingMu(double vdotx, double r2, double hij, double eps) {
  return hij * vdotx / (r2 + eps * hij * hij);
}

inline double viscosityBracket(double mu, double cij, double alpha, double beta) {
  return -alpha * cij * mu + beta * mu * mu;
}

inline ViscosityTerm monaghanViscosity(double vdotx, double r2, double hij, double cij,
                                       double rhoij, double alpha, double beta, double eps) {
  if (vdotx >= 0.0) return {};
  const double mu = approachingMu(vdotx, r2, hij, eps);
  return {viscosityBracket(mu, cij, alpha, beta) / rhoij, mu};
}

inline ViscosityTerm pecmViscousPressure(double vdotx, double r2, double hij, double cij,
                                         double rhoij, double alpha, double beta, double eps) {
  if (vdotx >= 0.0) return {};
  const double mu = approachingMu(vdotx, r2, hij, eps);
  return {viscosityBracket(mu, cij, alpha, beta) * rhoij, mu};
}

}  // namespace pecm
