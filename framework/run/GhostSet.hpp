#pragma once
// Ghost particles: images of real particles across walls (mirrors) and periodic faces (shifts).
// Image k copies particle `source` (a real particle, or an earlier ghost for corner images) with
// coordinate `axis` mapped to scale * x + offset and velocity component to scale * v.
// Images are chosen at each neighbour-list rebuild; their values are refreshed every stage.
#include <cstddef>
#include <vector>

#include "framework/core/Types.hpp"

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

  // Recomputes ghost positions, velocities, densities and energies from the n real particles.
  void update(const double* x, const double* v, const double* rho, const double* e, std::size_t n) {
    const std::size_t g = images_.size();
    x_.resize(D * g);
    v_.resize(D * g);
    rho_.resize(g);
    e_.resize(g);
    for (std::size_t k = 0; k < g; ++k) {
      const GhostImage& im = images_[k];
      const std::size_t s = static_cast<std::size_t>(im.source);
      const bool real = s < n;
      const double* xs = real ? x + D * s : x_.data() + D * (s - n);
      const double* vs = real ? v + D * s : v_.data() + D * (s - n);
      for (int d = 0; d < D; ++d) {
        x_[D * k + d] = xs[d];
        v_[D * k + d] = vs[d];
      }
      x_[D * k + im.axis] = im.scale * xs[im.axis] + im.offset;
      v_[D * k + im.axis] = im.scale * vs[im.axis];
      rho_[k] = real ? rho[s] : rho_[s - n];
      e_[k] = real ? e[s] : e_[s - n];
    }
  }

  // Refreshes the ghost densities from the real particles' rho (density summation).
  void setDensity(const double* rho, std::size_t n) {
    for (std::size_t k = 0; k < images_.size(); ++k) {
      const std::size_t s = static_cast<std::size_t>(images_[k].source);
      rho_[k] = s < n ? rho[s] : rho_[s - n];
    }
  }

  // Fills the ghost part [n, n + size) of a per-particle array from the images' sources.
  template <class T>
  void copyToGhosts(T* a, std::size_t n) const {
    for (std::size_t k = 0; k < images_.size(); ++k) a[n + k] = a[images_[k].source];
  }

  const double* x() const { return x_.data(); }
  const double* v() const { return v_.data(); }
  const double* rho() const { return rho_.data(); }
  const double* e() const { return e_.data(); }

 private:
  std::vector<GhostImage> images_;
  std::vector<double> x_, v_, rho_, e_;
};

}  // namespace pecm
