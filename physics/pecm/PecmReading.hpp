#pragma once
// Which reading of PECM's equations a run takes (docs/methods.md, "PECM's readings"): the
// options of the method's table ([pecm] or [pecm-consistent]), each defaulting to the preset
// that `reading` names:
//   reading = "compatible" (pecm's default) | "literal" (the paper's equations as printed;
//             pecm-literal's default, pecm-consistent's only preset). The compatible preset is
//             momentum = "antisymmetric", energy = "compatible", work_split = "energy-weighted",
//             gradient = "full-within", adjust_switch = "approach", heat_switch =
//             "convergence"; the literal one is every option's printed form below.
// Each option on its own (PecmHydro.hpp says what each term becomes):
//   order = 2 | 1; pressure = "literal" | "difference"; gradient = "kernel" | "full" |
//   "full-within"; heat_gradient = "kernel" | "rkpm"; viscous_work = "rkpm" | "kernel";
//   momentum = "printed" | "antisymmetric"; energy = "printed" | "compatible";
//   work_split = "equal" | "energy-weighted" (split_scale = "smaller" | "sum", split_width);
//   corrections = "per-stage" | "per-step"; viscosity = "mean" | "limited";
//   adjust_switch = "always" | "approach" | "approach-within" | "interface";
//   heat_switch = "always" | "convergence" | "approach"; adjust_work = "exchange" | "none" |
//   "isentropic";
//   pair_state (PairState.hpp).
#include <optional>
#include <string>

#include "framework/scene/SceneNode.hpp"
#include "physics/common/PairState.hpp"

namespace pecm {

// Phi's share of the compatible energy (adjust_work): the exchange -(1/2) a_ij . Phi_ij to
// each side, none, or each side's own p dV with the pair's remainder shared by mass.
enum class AdjustWork { Exchange, None, Isentropic };

struct PecmReading {
  int order = 2;
  bool differencePressure = false;
  bool fullGradient = false;
  bool fullWithinOnly = false;                   // gradient = "full-within"
  bool rkHeatGradient = false;                   // heat_gradient = "rkpm"
  bool kernelViscousWork = false;                // viscous_work = "kernel"
  bool antisymmetricMomentum = false;            // momentum = "antisymmetric"
  bool compatibleEnergy = false;                 // energy = "compatible"
  bool energyWeightedSplit = false;              // work_split = "energy-weighted"
  bool splitOfSmaller = true;                    // split_scale = "smaller"
  double splitWidth = 0.1;                       // split_width
  bool perStepCorrections = false;               // corrections = "per-step"
  bool limitedViscosity = false;                 // viscosity = "limited"
  bool adjustOnApproach = false;                 // adjust_switch = "approach" or "approach-within"
  bool adjustAcrossAlways = false;               // "approach-within"
  bool adjustAcrossOnly = false;                 // "interface"
  bool heatOnConvergence = false;                // heat_switch = "convergence"
  bool heatOnApproach = false;                   // heat_switch = "approach"
  AdjustWork adjustWork = AdjustWork::Exchange;  // adjust_work
  PairState pairState = PairState::Mean;

  // method: "pecm", "pecm-literal" or "pecm-consistent"; options: its table, if any.
  static PecmReading read(const std::string& method, const std::optional<SceneNode>& options);
};

}  // namespace pecm
