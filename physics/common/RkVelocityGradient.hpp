#pragma once
// The velocity gradient of a reproducing kernel, dv_i = sum_j V_j (v_j - v_i) (x) grad_i W^R_ij
// (dv_a / dx_b: row a, column b), for the owners, then copied onto the ghosts: a periodic image
// takes its source's, a mirror across axis a flips v_a and x_a, so the entries with exactly
// one index a change sign. It feeds the limited reconstruction of the velocities to a pair's
// midpoint (CrkPairPhysics.hpp, crkReconstructedApproach; Frontiere, Raskin & Owen 2017
// section 2.3) in CRKSPH and PECM.
#include <Eigen/Core>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/module/PairLoop.hpp"

namespace pecm {

template <class K, int D, class Rk>
void rkVelocityGradient(const StageContext<D>& s, const Rk& rk,
                        std::vector<Eigen::Matrix<double, D, D>>& gradV) {
  using Tensor = Eigen::Matrix<double, D, D>;
  gradV.resize(s.nAll);
  parallelFor(s.n, [&](std::size_t i) {
    const Vec<D> xi = s.position(static_cast<Index>(i));
    const Vec<D> vi = s.velocity(static_cast<Index>(i));
    Tensor g = Tensor::Zero();
    forEachPair<K>(s, i, xi, s.h[i], [&](const PairGeometry<D>& pair) {
      const Vec<D> gi =
          rk.gradient(i, pair.xij, kernelValue<K, D>(pair.r, pair.hij), kernelGradient<K>(pair));
      g += (s.volume(pair.j) * (s.velocity(pair.j) - vi)) * gi.transpose();
    });
    gradV[i] = g;
  });
  const auto& images = s.ghosts->images();
  s.ghosts->fillRemote(gradV.data(), s.n);
  for (std::size_t k = s.ghosts->localBegin(); k < images.size(); ++k) {
    Tensor g = gradV[static_cast<std::size_t>(images[k].source)];
    if (images[k].scale < 0.0) {
      const int a = images[k].axis;
      g.row(a) *= -1.0;
      g.col(a) *= -1.0;
    }
    gradV[s.n + k] = g;
  }
}

}  // namespace pecm
