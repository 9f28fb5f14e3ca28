#include "framework/core/ModularizingFactors.hpp"

#include <sstream>

namespace pecm {

ModularizingFactors ModularizingFactors::pair(const ModularizingFactors& a,
                                              const ModularizingFactors& b) {
  auto mean = [](double x, double y) { return 0.5 * (x + y); };
  ModularizingFactors f;
  f.alpha = mean(a.alpha, b.alpha);
  f.beta = mean(a.beta, b.beta);
  f.eps = mean(a.eps, b.eps);
  f.g1 = mean(a.g1, b.g1);
  f.g2 = mean(a.g2, b.g2);
  f.eta = mean(a.eta, b.eta);
  f.delta = mean(a.delta, b.delta);
  f.theta = mean(a.theta, b.theta);
  return f;
}

std::string ModularizingFactors::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "alpha=" << alpha << " beta=" << beta << " eps=" << eps << " g1=" << g1 << " g2=" << g2
    << " eta=" << eta << " delta=" << delta << " theta=" << theta;
  return s.str();
}

}  // namespace pecm
