#include "framework/run/EosModule.hpp"

#include <cmath>
#include <sstream>

#include "framework/core/Errors.hpp"
#include "framework/core/SubstantialMatter.hpp"

namespace pecm {

namespace {

[[noreturn]] void unphysical(double t, std::size_t i, const SubstantialMatter& m,
                             const std::string& what, double rho, double e) {
  std::ostringstream s;
  s.precision(6);
  s << "non-physical state at t = " << t << " s: particle " << i << " of matter '" << m.name()
    << "' has " << what << " (rho = " << rho << " kg/m^3, e = " << e << " J/kg)";
  throw NonPhysicalStateError(s.str());
}

}  // namespace

template <int D>
void checkPhysicalState(const StageContext<D>& s,
                        const std::vector<const SubstantialMatter*>& matters) {
  for (const SubstantialMatter* m : matters) {
    const Eos& eos = m->eos();
    for (Index i = m->begin(); i < m->end(); ++i) {
      const double rho = s.rho[i];
      const double e = s.e[i];
      if (!(rho > 0.0) || !std::isfinite(rho)) {
        unphysical(s.t, i, *m, "a non-positive or non-finite density", rho, e);
      }
      if (!std::isfinite(e)) unphysical(s.t, i, *m, "a non-finite specific energy", rho, e);
      if (const double eMin = eos.minimumEnergy(rho); e < eMin) {
        std::ostringstream what;
        what.precision(6);
        what << "a specific energy below the bound of its EOS (" << eos.typeName()
             << ": e >= " << eMin << " J/kg at this density)";
        unphysical(s.t, i, *m, what.str(), rho, e);
      }
      for (int d = 0; d < D; ++d) {
        if (!std::isfinite(s.x[D * i + d]) || !std::isfinite(s.v[D * i + d])) {
          unphysical(s.t, i, *m, "a non-finite position or velocity", rho, e);
        }
      }
    }
  }
}

template <int D>
void EosModule<D>::evaluate(StageContext<D>& s) {
  checkPhysicalState(s, matters_);
  for (const SubstantialMatter* m : matters_) {
    const std::size_t b = static_cast<std::size_t>(m->begin());
    const std::size_t len = static_cast<std::size_t>(m->end() - m->begin());
    m->updateState({s.rho + b, len}, {s.e + b, len}, {s.p + b, len}, {s.c + b, len});
    for (std::size_t i = b; i < b + len; ++i) {
      if (!std::isfinite(s.p[i])) unphysical(s.t, i, *m, "a non-finite pressure", s.rho[i], s.e[i]);
      if (!std::isfinite(s.c[i])) {
        unphysical(s.t, i, *m,
                   "no real sound speed (c^2 < 0: the EOS is not hyperbolic in this state)",
                   s.rho[i], s.e[i]);
      }
    }
  }
  s.ghosts->copyToGhosts(s.p, s.n);
  s.ghosts->copyToGhosts(s.c, s.n);
}

template class EosModule<1>;
template class EosModule<2>;
template class EosModule<3>;
template void checkPhysicalState<1>(const StageContext<1>&,
                                    const std::vector<const SubstantialMatter*>&);
template void checkPhysicalState<2>(const StageContext<2>&,
                                    const std::vector<const SubstantialMatter*>&);
template void checkPhysicalState<3>(const StageContext<3>&,
                                    const std::vector<const SubstantialMatter*>&);

}  // namespace pecm
