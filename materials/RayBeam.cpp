#include "materials/RayBeam.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/catalog/Catalog.hpp"

namespace pecm {

RayBeam::RayBeam(const SceneNode& node, const BuildContext& context)
    : VirtualMatter(node.string("name"), node.string("class")), node_(node) {
  if (name().empty()) node.fail("name", "must not be empty");
  const int dim = context.dimension;
  if (node.has("direction")) {
    const std::vector<double> d = node.numbers("direction");
    if (static_cast<int>(d.size()) != dim) {
      node.fail("direction", "expected " + std::to_string(dim) + " component(s), got " +
                                 std::to_string(d.size()));
    }
    double norm = 0.0;
    for (double c : d) norm += c * c;
    norm = std::sqrt(norm);
    if (!(norm > 0.0) || !std::isfinite(norm)) {
      node.fail("direction", "must be a finite vector of nonzero length");
    }
    direction_ = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim; ++a) direction_[a] = d[a] / norm;
  }
  if (node.isTable("intensity")) {
    const SceneNode profile = node.table("intensity");
    times_ = profile.numbers("t");
    values_ = profile.numbers("value");
    if (times_.empty() || times_.size() != values_.size()) {
      profile.fail("value", "needs as many values as times (" + std::to_string(times_.size()) +
                                " times, " + std::to_string(values_.size()) + " values)");
    }
    for (std::size_t k = 1; k < times_.size(); ++k) {
      if (!(times_[k] > times_[k - 1])) profile.fail("t", "must increase strictly");
    }
    for (double v : values_) {
      if (!(v >= 0.0) || !std::isfinite(v)) profile.fail("value", "must be finite and >= 0");
    }
  } else {
    times_ = {0.0};
    values_ = {node.positive("intensity", 0.0, /*allowZero=*/true)};
  }
}

double RayBeam::intensity(double t) const {
  if (t <= times_.front()) return values_.front();
  if (t >= times_.back()) return values_.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  const double w = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
  return (1.0 - w) * values_[k - 1] + w * values_[k];
}

std::string RayBeam::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "ray-beam direction=[" << direction_[0] << ", " << direction_[1] << ", " << direction_[2]
    << "] intensity=";
  for (std::size_t k = 0; k < times_.size(); ++k) {
    s << (k ? ", " : "") << "(" << times_[k] << " s, " << values_[k] << " W/m^2)";
  }
  if (node_.has("absorption")) s << " absorption=" << node_.table("absorption").text();
  return s.str();
}

}  // namespace pecm
