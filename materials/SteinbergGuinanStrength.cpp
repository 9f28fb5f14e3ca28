#include "materials/SteinbergGuinanStrength.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

std::unique_ptr<StrengthModel> SteinbergGuinanStrength::fromScene(const SceneNode& node,
                                                                  const BuildContext& context) {
  Parameters p{};
  p.G0 = node.positive("G0");
  p.Y0 = node.nonNegative("Y0");
  p.Ymax = node.nonNegative("Y_max");
  p.beta = node.nonNegative("beta");
  p.n = node.nonNegative("n");
  p.dGdp = node.nonNegative("dG_dp");
  p.dGdT = node.number("dG_dT");
  if (!(p.dGdT <= 0.0)) {
    node.fail("dG_dT", "must be <= 0: G falls as T rises (got " + std::to_string(p.dGdT) + ")");
  }
  p.tMelt0 = node.positive("t_melt0");
  p.a = node.nonNegative("a");
  p.gamma0 = node.nonNegative("gamma0");
  p.cv = node.positive("cv");
  p.epsI = node.positive("eps_i", 0.0, /*allowZero=*/true);
  p.rho0 = node.positive("rho0", context.referenceDensity);
  p.t0 = node.positive("t0", 300.0);
  if (!(p.rho0 > 0.0)) node.fail("rho0", "needs a reference density > 0");
  if (!(p.Ymax >= p.Y0)) {
    node.fail("Y_max", "must be >= Y0 (got Y_max = " + std::to_string(p.Ymax) +
                           ", Y0 = " + std::to_string(p.Y0) + ")");
  }
  return std::make_unique<SteinbergGuinanStrength>(p);
}

double SteinbergGuinanStrength::meltTemperature(double rho) const {
  const double eta = rho / q_.rho0;
  return q_.tMelt0 * std::exp(2.0 * q_.a * (1.0 - 1.0 / eta)) *
         std::pow(eta, 2.0 * (q_.gamma0 - q_.a - 1.0 / 3.0));
}

double SteinbergGuinanStrength::softening(const StrengthState& s) const {
  const double t = temperature(s.e);
  if (t >= meltTemperature(s.rho)) return 0.0;
  const double eta = s.rho / q_.rho0;
  const double bracket =
      1.0 + q_.dGdp / q_.G0 * s.p * std::cbrt(1.0 / eta) + q_.dGdT / q_.G0 * (t - q_.t0);
  return std::max(bracket, 0.0);
}

double SteinbergGuinanStrength::yieldStress(const StrengthState& s) const {
  const double hardening =
      q_.Y0 * std::pow(1.0 + q_.beta * (std::max(s.plasticStrain, 0.0) + q_.epsI), q_.n);
  return std::min(hardening, q_.Ymax) * softening(s);
}

std::string SteinbergGuinanStrength::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "steinberg-guinan G0=" << q_.G0 << " Y0=" << q_.Y0 << " Y_max=" << q_.Ymax
    << " beta=" << q_.beta << " n=" << q_.n << " eps_i=" << q_.epsI << " dG_dp=" << q_.dGdp
    << " dG_dT=" << q_.dGdT << " t_melt0=" << q_.tMelt0 << " a=" << q_.a << " gamma0=" << q_.gamma0
    << " cv=" << q_.cv << " rho0=" << q_.rho0 << " t0=" << q_.t0;
  return s.str();
}

}  // namespace pecm
