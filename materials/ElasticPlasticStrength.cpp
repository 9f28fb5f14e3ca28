#include "materials/ElasticPlasticStrength.hpp"

#include <sstream>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

std::unique_ptr<StrengthModel> ElasticPlasticStrength::fromScene(const SceneNode& node,
                                                                 const BuildContext&) {
  return std::make_unique<ElasticPlasticStrength>(node.positive("G"), node.nonNegative("Y0"));
}

std::string ElasticPlasticStrength::describe() const {
  std::ostringstream s;
  s.precision(17);
  s << "elastic-plastic G=" << g_ << " Y0=" << y0_;
  return s.str();
}

}  // namespace pecm
