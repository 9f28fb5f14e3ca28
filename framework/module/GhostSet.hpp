#pragma once
// Ghost particles: images of real particles across walls (mirrors) and periodic faces (shifts).
// Image k copies particle `source` (a real particle, or an earlier ghost for corner images) with
// coordinate `axis` mapped to scale * x + offset and velocity component to scale * v.
// Images are chosen at each neighbour-list rebuild; their values are refreshed every stage.
// In a distributed run the first remoteCount() ghosts stand for particles that another rank
// owns (the halo): their values come from the owners through RemoteGhosts, and walls and
// periodic faces make images of them as of any ghost. A module that extends a per-particle
// field to the ghosts by hand (reproducing-kernel coefficients) calls fillRemote first and
// maps the images from localBegin().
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

// The owners' values of the remote ghosts (the run layer's halo exchange).
class RemoteGhosts {
 public:
  virtual ~RemoteGhosts() = default;
  // The remote ghosts' elements of `a` (n real points then the ghosts, `bytes` per point),
  // ghost r at a + (n + r) * bytes, from their owners' real elements of their own `a`. Every
  // rank calls it at once with the same field (a collective exchange).
  virtual void fill(void* a, std::size_t bytes, std::size_t n) const = 0;
  virtual std::size_t count() const = 0;
};

template <int D>
class GhostSet {
 public:
  void clear() {
    images_.clear();
    remoteCount_ = 0;
  }
  // The first ghosts, stand-ins for remote's particles (after clear(), before any image).
  void setRemote(const RemoteGhosts* remote) {
    remote_ = remote;
    remoteCount_ = remote ? remote->count() : 0;
    images_.assign(remoteCount_, GhostImage{-1, 0, 1.0, 0.0});
  }
  std::size_t remoteCount() const { return remoteCount_; }
  // The first image made from a real particle or another ghost (after the remote ghosts).
  std::size_t localBegin() const { return remoteCount_; }
  // Fills the remote ghosts of a per-particle array a (real then ghost) from their owners.
  template <class T>
  void fillRemote(T* a, std::size_t n, std::size_t width = 1) const {
    // Collective: a rank without remote ghosts still sends its particles to the others.
    if (remote_) remote_->fill(a, sizeof(T) * width, n);
  }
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
    fillRemote(x_.data(), n, D);
    fillRemote(v_.data(), n, D);
    fillRemote(rho_.data(), n);
    fillRemote(e_.data(), n);
    for (std::size_t k = remoteCount_; k < g; ++k) {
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
    fillRemote(rho_.data(), n);
    for (std::size_t k = remoteCount_; k < images_.size(); ++k) {
      rho_[n + k] = rho_[images_[k].source];
    }
    updateVolumes(m);
  }

  // Fills the ghost part [n, n + size) of a per-particle array from the images' sources.
  template <class T>
  void copyToGhosts(T* a, std::size_t n) const {
    fillRemote(a, n);
    for (std::size_t k = remoteCount_; k < images_.size(); ++k) a[n + k] = a[images_[k].source];
  }

  // Fills the ghost part of a per-particle D-vector field (stride D) that transforms as a
  // gradient of a scalar: a mirror image flips its component along the mirror's axis.
  void copyGradientToGhosts(double* a, std::size_t n) const {
    fillRemote(a, n, D);
    for (std::size_t k = remoteCount_; k < images_.size(); ++k) {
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
    fillRemote(a, n, D * D);
    for (std::size_t k = remoteCount_; k < images_.size(); ++k) {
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
  const RemoteGhosts* remote_ = nullptr;
  std::size_t remoteCount_ = 0;
  std::size_t n_ = 0;                    // real particles at the last update
  std::vector<double> x_, v_, rho_, e_;  // real then ghost
  std::vector<double> volume_;           // real then ghost (updateVolumes)
};

}  // namespace pecm
