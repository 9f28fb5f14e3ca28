#pragma once
// RayBeam: a collimated beam of radiation (x-rays, a laser), a virtual matter in the paper's
// classification (Ma & Zhao 2017, section 2): no mass, no macro-density, dominated by the
// substantial matter it crosses. Its only state is its intensity I along the beam, which the
// matter attenuates (Beer-Lambert),
//   dI/ds = -kappa_m rho I        (kappa_m: the mass absorption coefficient of matter m, m^2/kg),
// depositing kappa_m rho I per unit volume in the particles (module "beam-deposition",
// physics/beam/BeamDeposition.hpp, which also says how the columns are integrated).
//
// Usage (one [[matter]] table; the beam enters on the upstream side of everything):
//   [[matter]]
//   name = "laser"   class = "ray-beam"
//   direction = [1.0, 0.0]          # D components, any length (default +x)
//   intensity = 1.0e12              # W/m^2, constant; or a piecewise-linear time profile,
//   intensity = { t = [0.0, 1e-6, 2e-6], value = [0.0, 1e12, 0.0] }  # held beyond its ends
//   absorption = { metal = 0.02 }   # kappa_m per substantial matter (m^2/kg); 0 where omitted
#include <array>
#include <string>
#include <vector>

#include "framework/core/VirtualMatter.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

struct BuildContext;

class RayBeam final : public VirtualMatter {
 public:
  RayBeam(const SceneNode& node, const BuildContext& context);
  std::string describe() const override;
  std::vector<std::string> sourceModules() const override { return {"beam-deposition"}; }

  // The unit direction of propagation (D components used).
  const std::array<double, 3>& direction() const { return direction_; }
  // The intensity entering the matter at time t (W/m^2).
  double intensity(double t) const;
  // The [[matter]] table: its `absorption`, kappa_m by matter name (m^2/kg), is read by the
  // deposition module, which knows the scene's matters.
  const SceneNode& node() const { return node_; }

 private:
  SceneNode node_;
  std::array<double, 3> direction_{1.0, 0.0, 0.0};
  std::vector<double> times_, values_;  // one point for a constant intensity
};

}  // namespace pecm
