#include "materials/Solid.hpp"

#include "framework/core/BuildContext.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

Solid::Solid(const SceneNode& node, const BuildContext& context)
    : SubstantialMatter(node, context) {
  BuildContext strengthContext = context;
  strengthContext.referenceDensity = initialDensity();
  strength_ = context.makeStrength(node.table("strength"), strengthContext);
}

std::string Solid::describe() const {
  return SubstantialMatter::describe() + "; strength " + strength_->describe();
}

}  // namespace pecm
