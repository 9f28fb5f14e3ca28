#pragma once
// Ghost particles: images of real particles across walls (mirrors) and periodic faces (shifts).
// Image k copies particle `source` (a real particle, or an earlier ghost for corner images) with
// coordinate `axis` mapped to scale * x + offset and velocity component to scale * v.
// Images are chosen at each neighbour-list rebuild; their values are refreshed every stage.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/base/Types.hpp"

namespace pecm {

struct GhostImage {
  Index source;
  int axis;
  double scale;   // -1 mirror, +1 shift
  double offset;  // 2 x_wall for a mirror, +-L for a periodic shift
};

template <int D>
class GhostSet {
 public:
  void clear() { images_.clear(); }
  void add(const GhostImage& g) { images_.push_back(g); }
  std::size_t size() const { return images_.size(); }
  const std::vector<GhostImage>& images() const { return images_; }

  // Copies the n real particles' positions, velocities, densities and energies into the
  // contiguous real-then-ghost arrays (all*()) and recomputes the ghosts' from their sources.
  void update(const double* x, const double* v, const double* rho, const double* e, std::size_t n) {
    const std::size_t g = images_.size();
    n_ = n;
    x_.resize(D * (n + g));
    v_.resize(D * (n + g));
    rho_.resize(n + g);
    e_.resize(n + g);
    parallelBlocks(n, [&](std::size_t b, std::size_t end) {
      std::copy(x + D * b, x + D * end, x_.begin() + static_cast<std::ptrdiff_t>(D * b));
      std::copy(v + D * b, v + D * end, v_.begin() + static_cast<std::ptrdiff_t>(D * b));
      std::copy(rho + b, rho + end, rho_.begin() + static_cast<std::ptrdiff_t>(b));
      std::copy(e + b, e + end, e_.begin() + static_cast<std::ptrdiff_t>(b));
    });
    for (std::size_t k = 0; k < g; ++k) {
      const GhostImage& im = images_[k];
      const std::size_t s = static_cast<std::size_t>(im.source);  // real, or an earlier ghost
      const std::size_t t = n + k;
      for (int d = 0; d < D; ++d) {
        x_[D * t + d] = x_[D * s + d];
        v_[D * t + d] = v_[D * s + d];
      }
      x_[D * t + im.axis] = im.scale * x_[D * s + im.axis] + im.offset;
      v_[D * t + im.axis] = im.scale * v_[D * s + im.axis];
      rho_[t] = rho_[s];
      e_[t] = e_[s];
    }
  }

  // Volumes V_k = m_k / rho_k of every particle from the masses m (real then ghost) and the
  // densities of the last update: computed once per stage so that no pair loop divides.
  void updateVolumes(const double* m) {
    volume_.resize(rho_.size());
    parallelBlocks(rho_.size(), [&](std::size_t b, std::size_t end) {
      for (std::size_t k = b; k < end; ++k) volume_[k] = m[k] / rho_[k];
    });
  }

  // Refreshes the densities and volumes from the real particles' rho (density summation).
  void setDensity(const double* rho, std::size_t n, const double* m) {
    parallelBlocks(n, [&](std::size_t b, std::size_t end) {
      std::copy(rho + b, rho + end, rho_.begin() + static_cast<std::ptrdiff_t>(b));
    });
    for (std::size_t k = 0; k < images_.size(); ++k) rho_[n + k] = rho_[images_[k].source];
    updateVolumes(m);
  }

  // Fills the ghost part [n, n + size) of a per-particle array from the images' sources.
  template <class T>
  void copyToGhosts(T* a, std::size_t n) const {
    for (std::size_t k = 0; k < images_.size(); ++k) a[n + k] = a[images_[k].source];
  }

  // Fills the ghost part of a per-particle D-vector field (stride D) that transforms as a
  // gradient of a scalar: a mirror image flips its component along the mirror's axis.
  void copyGradientToGhosts(double* a, std::size_t n) const {
    for (std::size_t k = 0; k < images_.size(); ++k) {
      const GhostImage& im = images_[k];
      double* t = a + D * (n + k);
      const double* s = a + D * static_cast<std::size_t>(im.source);
      for (int d = 0; d < D; ++d) t[d] = s[d];
      t[im.axis] *= im.scale;
    }
  }
  // The same for a D x D tensor field (stride D * D, G_ab = d v_a / d x_b): a mirror flips
  // the elements with one index along its axis (both: unchanged).
  void copyTensorToGhosts(double* a, std::size_t n) const {
    for (std::size_t k = 0; k < images_.size(); ++k) {
      const GhostImage& im = images_[k];
      double* t = a + D * D * (n + k);
      const double* s = a + D * D * static_cast<std::size_t>(im.source);
      for (int r = 0; r < D; ++r) {
        for (int c = 0; c < D; ++c) {
          const double flip = (r == im.axis ? im.scale : 1.0) * (c == im.axis ? im.scale : 1.0);
          t[D * r + c] = flip * s[D * r + c];
        }
      }
    }
  }
  // The ghosts' values (image k at [k]).
  const double* x() const { return x_.data() + D * n_; }
  // Real then ghost, as of the last update: the pair loops' view of every particle j.
  const double* xAll() const { return x_.data(); }
  const double* vAll() const { return v_.data(); }
  const double* rhoAll() const { return rho_.data(); }
  const double* eAll() const { return e_.data(); }
  const double* volumeAll() const { return volume_.data(); }

 private:
  std::vector<GhostImage> images_;
  std::size_t n_ = 0;                    // real particles at the last update
  std::vector<double> x_, v_, rho_, e_;  // real then ghost
  std::vector<double> volume_;           // real then ghost (updateVolumes)
};

}  // namespace pecm
