#include "physics/burn/ProgramBurn.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/core/SubstantialMatter.hpp"
#include "framework/exact/ChapmanJouguet.hpp"
#include "framework/scene/Scene.hpp"
#include "materials/Explosive.hpp"

namespace pecm {

template <int D>
ProgramBurn<D>::ProgramBurn(const RunSetup<D>& setup)
    : explosive_(dynamic_cast<const Explosive*>(setup.source)) {
  if (!explosive_) {
    throw InputError(
        "module 'program-burn' acts for a matter of class \"explosive\"; give the explosive a "
        "detonation table instead of naming the module");
  }
  const SceneNode& node = explosive_->detonationNode();
  std::string names;
  for (const SubstantialMatter* m : setup.matters) {
    if (m->name() == explosive_->productsName()) products_ = m;
    if (m != explosive_) names += (names.empty() ? "" : ", ") + m->name();
  }
  if (!products_) {
    node.fail("products", "'" + explosive_->productsName() +
                              "' is no substantial matter of the scene; valid names: " + names);
  }
  h0_ = setup.scene.hOverDx * setup.dx;
  // The unreacted state: the explosive's initial one with the detonation energy in e.
  const double rho0 = explosive_->initialDensity(), p0 = explosive_->initialPressure();
  const double e0 = explosive_->initialEnergy() + explosive_->chemicalEnergy();
  std::ostringstream state;
  state.precision(6);
  try {
    const DetonationState cj = chapmanJouguet(products_->eos(), rho0, p0, e0);
    speed_ =
        explosive_->detonationSpeed() > 0.0 ? explosive_->detonationSpeed() : cj.detonationSpeed;
    state << "D = " << speed_ << " m/s, D_CJ = " << cj.detonationSpeed
          << " m/s, p_CJ = " << cj.pressure << " Pa";
    if (speed_ > cj.detonationSpeed) {
      state << "; a weak detonation: p = "
            << weakDetonation(products_->eos(), rho0, p0, e0, speed_).pressure
            << " Pa behind the front";
    } else if (speed_ < cj.detonationSpeed) {
      state << "; below D_CJ: no steady detonation";
    }
  } catch (const std::exception& e) {
    if (!(explosive_->detonationSpeed() > 0.0)) {
      node.fail("speed", std::string("\"chapman-jouguet\": ") + e.what() + " of '" +
                             products_->name() + "'; give the speed in m/s");
    }
    speed_ = explosive_->detonationSpeed();
    state << "D = " << speed_ << " m/s (no CJ state: " << e.what() << ")";
  }
  state_ = state.str();
  tau_ = explosive_->burnWidth() * h0_ / speed_;
  lighting_.assign(setup.particles, std::numeric_limits<double>::infinity());
  const auto& point = explosive_->detonationPoint();
  // Every particle of the explosive, by id (a distributed run's whole cloud).
  for (std::size_t i = 0; i < setup.particles; ++i) {
    if (setup.initialMatter[i] != explosive_->id()) continue;
    double r2 = 0.0;
    for (int a = 0; a < D; ++a) {
      r2 += std::pow(setup.initialX[D * i + a] - point[a], 2);
    }
    lighting_[i] = explosive_->detonationTime() + std::sqrt(r2) / speed_;
    lastLit_ = std::max(lastLit_, lighting_[i]);
  }
}

template <int D>
void ProgramBurn<D>::evaluate(StageContext<D>& s) {
  t_ = s.t;
  if (s.t >= lastLit_ + tau_) return;  // every particle has its energy
  const double q = explosive_->chemicalEnergy();
  double power = 0.0;
  // The explosive's particles still in its range (lit during this step) and those in the
  // products' range: the source follows the particle, whichever matter it is in.
  for (const SubstantialMatter* m :
       {static_cast<const SubstantialMatter*>(explosive_), products_}) {
    const std::size_t b = static_cast<std::size_t>(m->begin());
    power += blockedSum(static_cast<std::size_t>(m->end()) - b, [&](std::size_t k) {
      const std::size_t i = b + k;
      const double u = (s.t - lighting_[static_cast<std::size_t>(s.id[i])]) / tau_;
      if (!(u > 0.0 && u < 1.0)) return 0.0;
      const double rate = q * 6.0 * u * (1.0 - u) / tau_;
      s.de[i] += rate;
      return s.m[i] * rate;
    });
  }
  *s.dExternal += power;
}

template <int D>
StepLimit ProgramBurn<D>::stableTimeStep() const {
  StepLimit limit;
  if (t_ < lastLit_ + tau_) limit.offer(h0_ / speed_, -1, "detonation front");
  return limit;
}

template <int D>
bool ProgramBurn<D>::transferMatter(double t, const std::int64_t* id, std::int32_t* matter,
                                    std::size_t) {
  bool moved = false;
  for (Index i = explosive_->begin(); i < explosive_->end(); ++i) {
    if (t >= lighting_[static_cast<std::size_t>(id[i])]) {
      matter[i] = products_->id();
      moved = true;
    }
  }
  return moved;
}

template <int D>
std::string ProgramBurn<D>::transfer() const {
  return "'" + explosive_->name() + "' -> '" + products_->name() + "' as the front passes (" +
         state_ + ")";
}

template class ProgramBurn<1>;
template class ProgramBurn<2>;
template class ProgramBurn<3>;

}  // namespace pecm
