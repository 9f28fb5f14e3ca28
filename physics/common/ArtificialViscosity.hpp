#pragma once
// Monaghan (1992) artificial viscosity, SPH form of the paper's eq. (2):
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij   if v_ij . x_ij < 0, else 0,
//   mu_ij = h_ij v_ij . x_ij / (r_ij^2 + eps h_ij^2),
// with pair means h_ij, c_ij, rho_ij (arithmetic). The paper's PECM viscous pressure is the
// same bracket times rho_ij instead of divided by it.
namespace pecm {

struct ViscosityTerm {
  double pi = 0.0;  // Pi_ij (J/kg per kg/m^3, i.e. m^5 / (kg s^2))
  double mu = 0.0;  // mu_ij (m/s), for the signal-speed time step
};

inline ViscosityTerm monaghanViscosity(double vdotx, double r2, double hij, double cij,
                                       double rhoij, double alpha, double beta, double eps) {
  if (vdotx >= 0.0) return {};
  const double mu = hij * vdotx / (r2 + eps * hij * hij);
  return {(-alpha * cij * mu + beta * mu * mu) / rhoij, mu};
}

}  // namespace pecm
