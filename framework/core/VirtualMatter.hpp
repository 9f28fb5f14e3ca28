#pragma once
// VirtualMatter: matter without macroscopic density (x, alpha, gamma rays, neutrons, fields),
// dominated by substantial matter (Ma & Zhao 2017, section 2). It owns no particles of the
// hydrodynamic cloud; it acts through the physics modules it names, which add source terms
// to the substantial matters' equations.
#include <string>
#include <vector>

#include "framework/core/Matter.hpp"

namespace pecm {

class VirtualMatter : public Matter {
 public:
  using Matter::Matter;
  bool isSubstantial() const final { return false; }
  // A virtual matter acts only through its modules: every class names them.
  std::vector<std::string> sourceModules() const override = 0;
};

}  // namespace pecm
