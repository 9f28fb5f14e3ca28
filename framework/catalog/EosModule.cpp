#include "framework/catalog/EosModule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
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

// Whether particle i's state is physical, given the EOS's energy bound at its density (any
// value where the density is not positive and finite).
template <int D>
inline bool isPhysical(const StageContext<D>& s, std::size_t i, double eMin) {
  const double rho = s.rho[i];
  const double e = s.e[i];
  double v2 = 0.0;
  for (int d = 0; d < D; ++d) v2 += s.v[D * i + d] * s.v[D * i + d];
  bool ok = rho > 0.0 && std::isfinite(rho) && std::isfinite(e) &&
            e >= eMin - energyRoundOffBand(e, eMin, v2);
  for (int d = 0; d < D; ++d) {
    ok = ok && std::isfinite(s.x[D * i + d]) && std::isfinite(s.v[D * i + d]);
  }
  return ok;
}

// Throws the reason why particle i's state is not physical.
template <int D>
[[noreturn]] void reportUnphysical(const StageContext<D>& s, const SubstantialMatter& m,
                                   std::size_t i) {
  const double rho = s.rho[i];
  const double e = s.e[i];
  if (!(rho > 0.0 && std::isfinite(rho))) {
    unphysical(s.t, i, m, "a non-positive or non-finite density", rho, e);
  }
  if (!std::isfinite(e)) unphysical(s.t, i, m, "a non-finite specific energy", rho, e);
  const double eMin = m.eos().minimumEnergy(rho);
  double v2 = 0.0;
  for (int d = 0; d < D; ++d) v2 += s.v[D * i + d] * s.v[D * i + d];
  if (std::isfinite(v2) && e < eMin) {
    std::ostringstream what;
    what.precision(6);
    what << "a specific energy below the bound of its EOS (" << m.eos().typeName()
         << ": e >= " << eMin << " J/kg at this density, less a round-off band of "
         << energyRoundOffBand(e, eMin, v2) << ")";
    unphysical(s.t, i, m, what.str(), rho, e);
  }
  unphysical(s.t, i, m, "a non-finite position or velocity", rho, e);
}

}  // namespace

// The particles are checked in parallel, in chunks whose energy bounds come from one batched
// EOS call (no virtual call per particle); the first failing one (in particle order: the one a
// serial scan names) is reported.
template <int D>
void checkPhysicalState(const StageContext<D>& s,
                        const std::vector<const SubstantialMatter*>& matters) {
  constexpr std::size_t kCheckChunk = 256;
  for (const SubstantialMatter* m : matters) {
    const Eos& eos = m->eos();
    const std::size_t b = static_cast<std::size_t>(m->begin());
    const std::size_t len = static_cast<std::size_t>(m->end() - m->begin());
    const std::size_t chunks = (len + kCheckChunk - 1) / kCheckChunk;
    std::size_t bad = len;
#pragma omp parallel for schedule(static) reduction(min : bad) if (len > kBlock)
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::size_t k0 = c * kCheckChunk, count = std::min(len, k0 + kCheckChunk) - k0;
      if (k0 >= bad) continue;
      std::array<double, kCheckChunk> eMin;
      eos.minimumEnergies({s.rho + b + k0, count}, {eMin.data(), count});
      for (std::size_t k = 0; k < count; ++k) {
        if (!isPhysical(s, b + k0 + k, eMin[k])) {
          bad = std::min(bad, k0 + k);
          break;
        }
      }
    }
    if (bad < len) reportUnphysical(s, *m, b + bad);
  }
}

template <int D>
void EosModule<D>::evaluate(StageContext<D>& s) {
  checkPhysicalState(s, matters_);
  for (const SubstantialMatter* m : matters_) {
    const std::size_t b = static_cast<std::size_t>(m->begin());
    const std::size_t len = static_cast<std::size_t>(m->end() - m->begin());
    // One call per block: a matter's updateState is safe on disjoint spans (its contract).
    parallelBlocks(len, [&](std::size_t k0, std::size_t k1) {
      const std::size_t i = b + k0, count = k1 - k0;
      m->updateState({s.rho + i, count}, {s.e + i, count}, {s.p + i, count}, {s.c + i, count});
    });
    // A non-finite p or c: an energy in the round-off band below the bound (which the check
    // above let through) is evaluated at the bound; anything else stops the step.
    for (std::size_t from = 0; from < len;) {
      const std::size_t bad =
          from + firstWhere(len - from, [&](std::size_t k) {
            return !std::isfinite(s.p[b + from + k]) || !std::isfinite(s.c[b + from + k]);
          });
      if (bad >= len) break;
      const std::size_t i = b + bad;
      double eBound = m->eos().minimumEnergy(s.rho[i]);
      if (s.e[i] < eBound) m->updateState({s.rho + i, 1}, {&eBound, 1}, {s.p + i, 1}, {s.c + i, 1});
      if (!std::isfinite(s.p[i])) unphysical(s.t, i, *m, "a non-finite pressure", s.rho[i], s.e[i]);
      if (!std::isfinite(s.c[i])) {
        unphysical(s.t, i, *m,
                   "no real sound speed (c^2 < 0: the EOS is not hyperbolic in this state)",
                   s.rho[i], s.e[i]);
      }
      from = bad + 1;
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
