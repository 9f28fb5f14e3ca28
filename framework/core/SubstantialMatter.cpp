#include "framework/core/SubstantialMatter.hpp"

#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/core/BuildContext.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

namespace {

// A point that may be left out: the origin then.
Point3 optionalPoint(const SceneNode& node, const char* key, int dimension) {
  return node.has(key) ? readPoint(node, key, dimension) : Point3{0.0, 0.0, 0.0};
}

void readFactor(const SceneNode& f, const char* key, double& value) {
  value = f.positive(key, value, /*allowZero=*/true);
}

}  // namespace

SubstantialMatter::SubstantialMatter(const SceneNode& node, const BuildContext& context)
    : Matter(node.string("name"), node.string("class")) {
  if (name().empty()) node.fail("name", "must not be empty");
  rho0_ = node.positive("rho");
  BuildContext eosContext = context;
  eosContext.referenceDensity = rho0_;
  eos_ = context.makeEos(node.table("eos"), eosContext);
  if (!node.has("region")) {
    // A matter without region starts with no particles and receives them by mass transfer
    // (an explosive's products): it has no initial state, and rho is its EOS's reference.
    for (const char* key : {"e", "p", "v", "hot_spot"}) {
      if (node.has(key)) {
        node.fail(key,
                  "has no meaning for a matter without region: it starts with no particles "
                  "(give a region, or leave the key out)");
      }
    }
    readFactors(node);
    return;
  }
  shape_ = readShape(node, context.dimension);
  region_ = shape_->bounds();

  const int dim = context.dimension;
  if (node.isTable("v")) {
    const SceneNode field = node.table("v");
    radial_ = RadialVelocity{optionalPoint(field, "center", dim), field.number("radial")};
    if (!std::isfinite(radial_->speed)) field.fail("radial", "must be finite");
  } else if (node.has("v")) {
    std::vector<double> v;
    try {
      v = {node.number("v")};
    } catch (const InputError&) {
      v = node.numbers("v");
    }
    if (static_cast<int>(v.size()) != dim) {
      node.fail("v", "expected " + std::to_string(dim) + " component(s), got " +
                         std::to_string(v.size()));
    }
    for (int d = 0; d < dim; ++d) v0_[d] = v[d];
  }

  const bool hasE = node.has("e");
  const bool hasP = node.has("p");
  if (hasE == hasP) {
    throw InputError(node.location() + ": [" + node.path() +
                     "] needs exactly one of 'e' (J/kg) and 'p' (Pa) for the initial state");
  }
  if (hasE) {
    e0_ = node.number("e");
  } else {
    e0_ = eos_->energyFromPressure(rho0_, node.number("p"));
  }
  if (!std::isfinite(e0_) || e0_ < 0.0) {
    node.fail(hasE ? "e" : "p", "gives a negative or non-finite specific internal energy (" +
                                    std::to_string(e0_) + " J/kg)");
  }
  const double c0 = eos_->soundSpeed(rho0_, e0_);
  if (!(c0 >= 0.0) || !std::isfinite(c0)) {
    node.fail("eos", "the initial state has no real sound speed (rho = " + std::to_string(rho0_) +
                         ", e = " + std::to_string(e0_) + ")");
  }

  if (auto spot = node.optionalTable("hot_spot")) {
    hotSpot_ = HotSpot{optionalPoint(*spot, "center", dim), spot->positive("radius"),
                       spot->positive("energy"),
                       spot->choice("profile", "uniform", {"uniform", "gaussian"}) == "gaussian"};
  }

  readFactors(node);
}

void SubstantialMatter::readFactors(const SceneNode& node) {
  if (auto f = node.optionalTable("factors")) {
    readFactor(*f, "alpha", factors_.alpha);
    readFactor(*f, "beta", factors_.beta);
    readFactor(*f, "eps", factors_.eps);
    readFactor(*f, "g1", factors_.g1);
    readFactor(*f, "g2", factors_.g2);
    readFactor(*f, "eta", factors_.eta);
    readFactor(*f, "delta", factors_.delta);
    readFactor(*f, "theta", factors_.theta);
  }
}

Point3 SubstantialMatter::initialVelocityAt(const Point3& x) const {
  if (!radial_) return v0_;
  double r2 = 0.0;
  for (int a = 0; a < 3; ++a) r2 += (x[a] - radial_->center[a]) * (x[a] - radial_->center[a]);
  Point3 v{0.0, 0.0, 0.0};
  if (r2 == 0.0) return v;
  const double scale = radial_->speed / std::sqrt(r2);
  for (int a = 0; a < 3; ++a) v[a] = scale * (x[a] - radial_->center[a]);
  return v;
}

std::string SubstantialMatter::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << className() << " '" << name() << "': rho0=" << rho0_ << " e0=" << e0_
    << " p0=" << initialPressure()
    << "; region: " << (shape_ ? shape_->describe() : std::string("none (starts empty)"));
  if (radial_) s << "; radial velocity " << radial_->speed;
  if (hotSpot_) s << "; hot spot " << hotSpot_->energy << " within " << hotSpot_->radius;
  s << "; eos: " << eos_->describe() << "; factors: " << factors_.describe();
  return s.str();
}

void SubstantialMatter::updateState(std::span<const double> rho, std::span<const double> e,
                                    std::span<double> p, std::span<double> c) const {
  eos_->evaluate(rho, e, p, c);
}

}  // namespace pecm
