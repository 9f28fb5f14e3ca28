#pragma once
// Module "program-burn": the detonation of an Explosive (materials/Explosive.hpp) by program
// burn, with mass transfer from the explosive's cloud to its products' (PECM principle 6).
//   Lighting time    t_l(X) = t_0 + |X - X_d| / D       (X the particle's initial position;
//                    D the scene's, or D_CJ of the products for speed = "chapman-jouguet");
//   transfer         at the end of the first step with t >= t_l the particle leaves the
//                    explosive's range of the cloud for the products' (m, x, v, rho, e
//                    unchanged: mass, momentum and energy are conserved through it);
//   energy release   de/dt = q dlambda/dt,  lambda(s) = s^2 (3 - 2 s),  s = (t - t_l) / tau,
//                    tau = w h0 / D (w the burn width in h0 = h_over_dx dx),
// so each particle receives q over the burn width behind the front, at a rate continuous in
// time (ARKODE's stages see no jump). The power released is the rate of the external-energy
// account (the chemical energy), so E - E_external is the conservation check. The front may
// cross at most h0 per step at Courant number 1: the stable step is h0 / D while it burns.
#include <limits>
#include <string>
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

class Explosive;

template <int D>
class ProgramBurn final : public PhysicsModule<D> {
 public:
  explicit ProgramBurn(const RunSetup<D>& setup);
  static constexpr const char* kName = "program-burn";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {}; }
  FieldSet writes() const override { return {Field::EnergyRate, Field::ExternalEnergy}; }
  void evaluate(StageContext<D>& s) override;
  StepLimit stableTimeStep() const override;
  bool transferMatter(double t, const std::int64_t* id, std::int32_t* matter,
                      std::size_t n) override;
  std::string transfer() const override;

 private:
  const Explosive* explosive_;
  const SubstantialMatter* products_ = nullptr;
  double speed_ = 0.0;  // D: the scene's, or D_CJ of the products
  std::string state_;   // the detonation state behind the front, for the module graph
  double tau_ = 0.0;    // burn time w h0 / D
  double h0_ = 0.0;
  double lastLit_ = 0.0;          // the latest lighting time
  double t_ = 0.0;                // time of the latest evaluation
  std::vector<double> lighting_;  // by particle id
};

extern template class ProgramBurn<1>;
extern template class ProgramBurn<2>;
extern template class ProgramBurn<3>;

}  // namespace pecm
