#pragma once
// Which state a hydro member's pair sums use ([METHOD] pair_state): the pair means of the
// paper's equations ("mean"), the acoustic Riemann state of the pair (AcousticRiemann.hpp) on
// every pair ("riemann"), or on pairs of two different matters only ("riemann-interface", the
// contact SPH of Parshikov & Medin 2002 at material interfaces). Read once per run; the sweep
// asks usesRiemann per pair.
#include <cstdint>
#include <optional>
#include <string>

#include "framework/scene/SceneNode.hpp"

namespace pecm {

enum class PairState { Mean, Riemann, RiemannInterface };

// pair_state of a method's options table (no table: "mean").
inline PairState readPairState(const std::optional<SceneNode>& options) {
  if (!options) return PairState::Mean;
  const std::string word =
      options->choice("pair_state", "mean", {"mean", "riemann", "riemann-interface"});
  return word == "riemann"             ? PairState::Riemann
         : word == "riemann-interface" ? PairState::RiemannInterface
                                       : PairState::Mean;
}

// Whether the pair of matters (a, b) takes the Riemann state.
inline bool usesRiemann(PairState state, std::int32_t a, std::int32_t b) {
  return state == PairState::Riemann || (state == PairState::RiemannInterface && a != b);
}

}  // namespace pecm
