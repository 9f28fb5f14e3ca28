#include "physics/pecm/PecmReading.hpp"

namespace pecm {

namespace {

// The refused pairings, each named at the key that makes it.
void refuseInconsistent(const SceneNode& options, const std::string& pressure,
                        const std::string& momentum, const std::string& energy,
                        const std::string& heatGradient) {
  if (energy == "compatible" && momentum != "antisymmetric") {
    options.fail("energy",
                 "\"compatible\" splits each pair's work between its two particles, which "
                 "conserves energy only with equal and opposite pair forces: set momentum = "
                 "\"antisymmetric\" too");
  }
  if (momentum == "antisymmetric" && pressure == "difference") {
    options.fail(options.has("momentum") ? "momentum" : "reading",
                 "\"antisymmetric\" momentum (the compatible reading's) takes the reaction of "
                 "the reverse pair, whose difference q_ji = p_i - p_j estimates the same force "
                 "as q_ij = p_j - p_i, so the two cancel to first order (measured: Sod does not "
                 "move, ex1 is torn apart): take pressure = \"literal\", or reading = "
                 "\"literal\"");
  }
  if (energy == "compatible" && heatGradient == "rkpm") {
    options.fail("heat_gradient",
                 "\"rkpm\" is not antisymmetric in the pair, so it does not conserve energy "
                 "under energy = \"compatible\": take \"kernel\"");
  }
}

}  // namespace

PecmReading PecmReading::read(const std::string& method, const std::optional<SceneNode>& options) {
  PecmReading r;
  const bool consistent = method == "pecm-consistent";
  std::string preset = method == "pecm" ? "compatible" : "literal";
  if (options) {
    preset = consistent ? options->choice("reading", preset, {"literal"})
                        : options->choice("reading", preset, {"compatible", "literal"});
  }
  const bool c = preset == "compatible";
  std::string pressure = consistent ? "difference" : "literal";
  std::string gradient = c ? "full-within" : "kernel";
  std::string heatGradient = "kernel", viscousWork = "rkpm";
  std::string momentum = c ? "antisymmetric" : "printed", energy = c ? "compatible" : "printed";
  std::string split = c ? "energy-weighted" : "equal", splitScale = "smaller";
  std::string corrections = "per-stage", viscosity = "mean";
  std::string adjustSwitch = c ? "approach" : "always", heatSwitch = c ? "convergence" : "always";
  if (options) {
    const long order = options->integer("order", 2);
    if (order < 1 || order > 2) {
      options->fail("order", "must be 1 or 2 (got " + std::to_string(order) + ")");
    }
    r.order = static_cast<int>(order);
    pressure = options->choice("pressure", pressure, {"literal", "difference"});
    gradient = options->choice("gradient", gradient, {"full", "kernel", "full-within"});
    heatGradient = options->choice("heat_gradient", heatGradient, {"kernel", "rkpm"});
    viscousWork = options->choice("viscous_work", viscousWork, {"rkpm", "kernel"});
    momentum = options->choice("momentum", momentum, {"printed", "antisymmetric"});
    energy = options->choice("energy", energy, {"printed", "compatible"});
    split = options->choice("work_split", split, {"equal", "energy-weighted"});
    splitScale = options->choice("split_scale", splitScale, {"sum", "smaller"});
    r.splitWidth = options->positive("split_width", r.splitWidth, /*allowZero=*/true);
    corrections = options->choice("corrections", corrections, {"per-stage", "per-step"});
    viscosity = options->choice("viscosity", viscosity, {"mean", "limited"});
    adjustSwitch = options->choice("adjust_switch", adjustSwitch,
                                   {"always", "approach", "approach-within", "interface"});
    heatSwitch = options->choice("heat_switch", heatSwitch, {"always", "convergence", "approach"});
    const std::string adjustWork =
        options->choice("adjust_work", "exchange", {"exchange", "none", "isentropic"});
    r.adjustWork = adjustWork == "none"         ? AdjustWork::None
                   : adjustWork == "isentropic" ? AdjustWork::Isentropic
                                                : AdjustWork::Exchange;
    refuseInconsistent(*options, pressure, momentum, energy, heatGradient);
  }
  r.pairState = readPairState(options);
  r.differencePressure = pressure == "difference";
  r.fullGradient = gradient != "kernel";
  r.fullWithinOnly = gradient == "full-within";
  r.rkHeatGradient = heatGradient == "rkpm";
  r.kernelViscousWork = viscousWork == "kernel";
  r.antisymmetricMomentum = momentum == "antisymmetric";
  r.compatibleEnergy = energy == "compatible";
  r.energyWeightedSplit = split == "energy-weighted";
  r.splitOfSmaller = splitScale == "smaller";
  r.perStepCorrections = corrections == "per-step";
  r.limitedViscosity = viscosity == "limited";
  r.adjustOnApproach = adjustSwitch == "approach" || adjustSwitch == "approach-within";
  r.adjustAcrossAlways = adjustSwitch == "approach-within";
  r.adjustAcrossOnly = adjustSwitch == "interface";
  r.heatOnConvergence = heatSwitch == "convergence";
  r.heatOnApproach = heatSwitch == "approach";
  return r;
}

}  // namespace pecm
