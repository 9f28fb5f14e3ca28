// The initial particles of a scene: each matter's lattice points inside its shape, their state,
// the hot spots, and the check that no particle lies in two matters' shapes; and the cloud's
// regrouping by matter after a mass transfer (or on a restart of a run with one).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "framework/base/Errors.hpp"
#include "framework/run/Lattice.hpp"
#include "framework/run/Simulation.hpp"

namespace pecm {

namespace {

// A number in [-1, 1) from (seed, particle, axis): splitmix64 of their combination.
double uniformSigned(std::uint64_t seed, std::size_t particle, int axis) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + 3 * static_cast<std::uint64_t>(particle) +
                    static_cast<std::uint64_t>(axis) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

}  // namespace

template <int D>
void Simulation<D>::buildParticles() {
  // Lattice spacing per matter: dx everywhere ("equal-volume", the paper's choice), or dx for the
  // densest matter and dx (rho_max / rho)^(1/D) for the others ("equal-mass").
  const SceneNode disc = scene_.root.table("discretization");
  const bool equalMass =
      disc.choice("spacing", "equal-volume", {"equal-volume", "equal-mass"}) == "equal-mass";
  // Smoothing length: "fixed" (the paper's h0 = h_over_dx dx per particle) or "density":
  // h_i = h_over_dx (m_i / rho_i)^(1/D), the particle's own spacing scaled, at every stage.
  const MethodNeeds needs = catalog_.methodNeeds(scene_.method);
  variableH_ = disc.choice("smoothing", needs.variableH ? "density" : "fixed",
                           {"fixed", "density"}) == "density";
  if (needs.variableH && !variableH_) {
    disc.fail("smoothing", "method '" + scene_.method +
                               "' solves each smoothing length with its density: it takes "
                               "\"density\" (or the key left out)");
  }
  // A cap on the density-scaled h, in lattice spacings: where the density falls towards vacuum
  // (Sedov's core) h grows without bound, and with h_ij = (h_i + h_j)/2 such a particle reaches
  // (and pushes) gas far ahead of the shock. No cap by default.
  hCap_ = disc.positive("max_h_over_dx", kInfinity) * scene_.dx;
  if (hCap_ < scene_.hOverDx * scene_.dx) {
    disc.fail("max_h_over_dx", "must be at least h_over_dx (" + std::to_string(scene_.hOverDx) +
                                   "): it caps h_i = h_over_dx (m_i / rho_i)^(1/D) from above");
  }
  double rhoMax = 0.0;
  for (const auto* m : matterView_) {
    if (!m->startsEmpty()) rhoMax = std::max(rhoMax, m->initialDensity());
  }
  std::vector<double> spacing;
  for (const auto* m : matterView_) {
    spacing.push_back(equalMass && !m->startsEmpty()
                          ? scene_.dx * std::pow(rhoMax / m->initialDensity(), 1.0 / D)
                          : scene_.dx);
  }
  const double dx = *std::max_element(spacing.begin(), spacing.end());
  std::vector<Region> fill;
  for (const auto* m : matterView_) fill.push_back(m->region());
  support_ = kernelSupport(kernel_);
  range_ = support_ * scene_.hOverDx * dx;
  skinFactor_ = disc.positive("skin", 0.25);
  // Layout stress (docs/stability.md): each coordinate moved by up to `jitter` of the lattice
  // spacing, uniformly, from a hash of (seed, particle, axis), so that a layout is the same on
  // every run and thread count. Below 0.5 no particle leaves its lattice cell.
  const double jitter = disc.positive("jitter", 0.0, /*allowZero=*/true);
  if (jitter >= 0.5) disc.fail("jitter", "must be in [0, 0.5): a fraction of the spacing");
  const auto seed = static_cast<std::uint64_t>(disc.integer("jitter_seed", 1));
  for (const auto& b : boundaries_) b->extendRegions(matterView_, fill, dx, range_);
  const std::string lattice = disc.choice("lattice", "cubic", {"cubic", "hexagonal"});
  if (lattice == "hexagonal" && D == 1) disc.fail("lattice", "\"hexagonal\" needs 2D or 3D");
  const LatticeKind kind = lattice == "hexagonal" ? LatticeKind::Hexagonal : LatticeKind::Cubic;

  // The count first, in floating point: a spacing far too small is bad input, not an allocation
  // that fails (or a count that overflows).
  double estimate = 0.0;
  for (std::size_t k = 0; k < fill.size(); ++k) {
    if (!matterView_[k]->startsEmpty()) {
      estimate += Lattice<D>::estimateCells(fill[k], spacing[k], kind);
    }
  }
  if (!(estimate <= static_cast<double>(scene_.maxParticles))) {
    std::ostringstream m;
    m.precision(4);
    m << "the scene would make " << estimate << " particles (dx = " << scene_.dx
      << " m), more than discretization.max_particles = " << scene_.maxParticles
      << "; give a larger dx (or a larger max_particles, if the machine holds them)";
    disc.fail(disc.has("n_left") ? "n_left" : "dx", m.str());
  }
  // Each matter keeps the points of its lattice that its shape contains; beyond its bounding
  // box (a buffer) the shape is tested at the point moved back onto the box, so a buffer
  // continues the shape's cross-section at the face.
  std::vector<std::vector<double>> positions(fill.size());
  std::vector<double> volumes(fill.size());
  std::size_t n = 0;
  for (std::size_t k = 0; k < fill.size(); ++k) {
    const SubstantialMatter* m = matterView_[k];
    if (m->startsEmpty()) continue;  // it receives particles by mass transfer
    const Lattice<D> L(fill[k], spacing[k], kind);
    volumes[k] = L.pointVolume();
    const Region& box = m->region();
    std::array<double, 3> x{}, inside{};
    std::array<long, 3> index{};
    for (long q = 0; q < L.cells(); ++q) {
      if (!L.point(q, x, index)) continue;
      for (int a = 0; a < 3; ++a) inside[a] = std::clamp(x[a], box.lo[a], box.hi[a]);
      if (!m->isBox() && !m->shape().contains(inside)) continue;
      for (int a = 0; a < D; ++a) {
        const double offset = jitter > 0.0 ? jitter * uniformSigned(seed, n, a) : 0.0;
        positions[k].push_back(L.coordinate(a, index[a], offset));
      }
      ++n;
    }
    if (positions[k].empty()) {
      substantialNodes_[k].fail("region",
                                "holds no lattice point at dx = " + std::to_string(spacing[k]) +
                                    " m: make it larger or dx smaller");
    }
    // A region thinner than one kernel support (2 h) along an axis has no particle with its
    // own matter on both sides: its density and gradients are not measured, and the errors
    // are NaN or the size of the region (a dx in metres for millimetres).
    const double support = support_ * scene_.hOverDx;
    for (int a = 0; a < D; ++a) {
      if (scene_.boundary[a][0] == "periodic") continue;  // a slab: its images continue it
      const double across = (box.hi[a] - box.lo[a]) / spacing[k];
      if (across >= support) continue;
      std::ostringstream why;
      why.precision(4);
      why << "is " << across << " lattice spacings across "
          << "xyz"[a] << " at dx = " << spacing[k] << " m, thinner than one kernel support ("
          << support << " spacings): give dx <= " << (box.hi[a] - box.lo[a]) / support
          << " m (10 spacings across, dx <= " << (box.hi[a] - box.lo[a]) / 10.0
          << " m, for errors below the region's size)";
      substantialNodes_[k].fail("region", why.str());
    }
  }
  cloud_.layout.n = n;
  cloud_.state.assign(cloud_.layout.size(), 0.0);
  cloud_.m.resize(n);
  cloud_.h.resize(n);
  cloud_.matter.resize(n);
  cloud_.p.resize(n);
  cloud_.c.resize(n);
  cloud_.id.resize(n);
  cloud_.region.resize(n);
  std::size_t i = 0;
  for (std::size_t k = 0; k < fill.size(); ++k) {
    SubstantialMatter* m = const_cast<SubstantialMatter*>(matterView_[k]);
    const std::size_t count = positions[k].size() / D;
    m->setParticleRange(static_cast<Index>(i), static_cast<Index>(i + count));
    for (std::size_t q = 0; q < count; ++q, ++i) {
      std::array<double, 3> x{0.0, 0.0, 0.0};
      for (int a = 0; a < D; ++a) x[a] = cloud_.x()[D * i + a] = positions[k][D * q + a];
      const auto v = m->initialVelocityAt(x);
      for (int a = 0; a < D; ++a) cloud_.v()[D * i + a] = v[a];
      cloud_.rho()[i] = m->initialDensity();
      cloud_.e()[i] = m->initialEnergy();
      cloud_.m[i] = m->initialDensity() * volumes[k];
      cloud_.h[i] = scene_.hOverDx * spacing[k];
      cloud_.matter[i] = m->id();
      cloud_.id[i] = static_cast<std::int64_t>(i);
      bool inBuffer = false;
      for (int a = 0; a < D; ++a) {
        const double tol = 1e-9 * std::max(1.0, std::abs(x[a]));
        inBuffer |= x[a] < m->region().lo[a] - tol || x[a] > m->region().hi[a] + tol;
      }
      cloud_.region[i] = inBuffer ? 1 : 0;
    }
  }
  checkShapeOverlaps();
  depositHotSpots();
  summedRho_.assign(cloud_.rho(), cloud_.rho() + n);
  radius_.resize(n);
  for (std::size_t k = 0; k < n; ++k) radius_[k] = support_ * cloud_.h[k];
  scratchRates_.assign(cloud_.layout.size(), 0.0);
}

template <int D>
void Simulation<D>::checkShapeOverlaps() const {
  // Boxes were compared in buildMatters; other shapes by their particles: no particle of one
  // matter may lie inside the shape of another.
  for (std::size_t a = 0; a < matterView_.size(); ++a) {
    for (std::size_t b = 0; b < matterView_.size(); ++b) {
      const SubstantialMatter *ma = matterView_[a], *mb = matterView_[b];
      if (a == b || (ma->isBox() && mb->isBox()) || ma->startsEmpty()) continue;
      for (Index i = mb->begin(); i < mb->end(); ++i) {
        std::array<double, 3> x{0.0, 0.0, 0.0};
        for (int d = 0; d < D; ++d) x[d] = cloud_.x()[D * i + d];
        if (!ma->shape().contains(x)) continue;
        std::ostringstream s;
        s.precision(6);
        s << "overlaps the region of matter '" << ma->name() << "' (its particle at x = [";
        for (int d = 0; d < D; ++d) s << (d ? ", " : "") << x[d];
        s << "] lies in both); regions may touch but not intersect";
        substantialNodes_[std::max(a, b)].fail("region", s.str());
      }
    }
  }
}

template <int D>
void Simulation<D>::depositHotSpots() {
  for (std::size_t k = 0; k < matterView_.size(); ++k) {
    const auto& spot = matterView_[k]->hotSpot();
    if (!spot) continue;
    std::vector<Index> inside;
    std::vector<double> weight;
    double mass = 0.0;
    for (Index i = matterView_[k]->begin(); i < matterView_[k]->end(); ++i) {
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) r2 += std::pow(cloud_.x()[D * i + d] - spot->center[d], 2);
      const double w = spot->gaussian ? std::exp(-0.5 * r2 / (spot->radius * spot->radius)) : 1.0;
      if (!spot->gaussian && r2 > spot->radius * spot->radius) continue;
      inside.push_back(i);
      weight.push_back(w);
      mass += cloud_.m[i] * w;
    }
    if (inside.empty()) {
      substantialNodes_[k]
          .table("hot_spot")
          .fail("radius",
                "holds no particle of the matter: give a radius of at least the spacing (" +
                    std::to_string(scene_.dx) + " m) or a center inside the region");
    }
    for (std::size_t q = 0; q < inside.size(); ++q) {
      cloud_.e()[inside[q]] += weight[q] * spot->energy / mass;
    }
  }
}

template <int D>
std::vector<Index> Simulation<D>::transferMatter(double t) {
  const bool moved =
      scheduler_->transferMatter(t, cloud_.id.data(), cloud_.matter.data(), cloud_.size());
  if (distributed_)
    return Communicator::world().any(moved) ? regroupAcrossRanks() : std::vector<Index>{};
  if (!moved) return {};
  // A stable counting sort by matter id: each matter's particles keep their order.
  const std::size_t n = cloud_.size();
  std::vector<std::size_t> next(matterView_.size() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++next[static_cast<std::size_t>(cloud_.matter[i]) + 1];
  for (std::size_t k = 1; k < next.size(); ++k) next[k] += next[k - 1];
  std::vector<Index> from(n), to(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = next[static_cast<std::size_t>(cloud_.matter[i])]++;
    from[k] = static_cast<Index>(i);
    to[i] = static_cast<Index>(k);
  }
  permuteParticles(from);
  if (!updateRanges()) throw std::logic_error("mass transfer left the cloud out of matter order");
  return to;
}

template <int D>
bool Simulation<D>::adoptOrder(const std::vector<std::int64_t>& id,
                               const std::vector<std::int32_t>& matter) {
  const std::size_t n = cloud_.size();
  if (distributed_) {
    // Each particle's row of the whole snapshot is its place in the one-rank cloud.
    std::vector<Index> rowOf(id.size(), -1);
    for (std::size_t k = 0; k < id.size(); ++k) rowOf[static_cast<std::size_t>(id[k])] = Index(k);
    std::vector<Index> from(n);
    for (std::size_t i = 0; i < n; ++i) {
      serial_[i] = rowOf[static_cast<std::size_t>(cloud_.id[i])];
      from[i] = static_cast<Index>(i);
    }
    std::sort(from.begin(), from.end(), [&](Index a, Index b) {
      return serial_[static_cast<std::size_t>(a)] < serial_[static_cast<std::size_t>(b)];
    });
    permuteParticles(from);
    for (std::size_t i = 0; i < n; ++i) {
      cloud_.matter[i] = matter[static_cast<std::size_t>(serial_[i])];
    }
    return updateRanges();
  }
  std::vector<Index> where(n, -1), from(n);
  for (std::size_t i = 0; i < n; ++i) where[static_cast<std::size_t>(cloud_.id[i])] = Index(i);
  for (std::size_t k = 0; k < n; ++k) from[k] = where[static_cast<std::size_t>(id[k])];
  permuteParticles(from);
  std::copy(matter.begin(), matter.end(), cloud_.matter.begin());
  return updateRanges();
}

template <int D>
void Simulation<D>::permuteParticles(const std::vector<Index>& from) {
  const std::size_t n = cloud_.size();
  // Every per-particle array of the real particles: new particle k is old particle from[k].
  auto permute = [&](auto* data, std::size_t width) {
    using T = std::remove_reference_t<decltype(*data)>;
    const std::vector<T> old(data, data + width * n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = static_cast<std::size_t>(from[k]);
      std::copy(old.begin() + width * i, old.begin() + width * (i + 1), data + width * k);
    }
  };
  permute(cloud_.x(), D);
  permute(cloud_.v(), D);
  permute(cloud_.rho(), 1);
  permute(cloud_.e(), 1);
  permute(cloud_.m.data(), 1);
  permute(cloud_.h.data(), 1);
  permute(cloud_.matter.data(), 1);
  permute(cloud_.p.data(), 1);
  permute(cloud_.c.data(), 1);
  permute(cloud_.id.data(), 1);
  if (!serial_.empty()) permute(serial_.data(), 1);
  permute(cloud_.region.data(), 1);
  permute(initialX_.data(), D);
  permute(summedRho_.data(), 1);
  std::vector<Index> to(n);
  for (std::size_t k = 0; k < n; ++k) to[static_cast<std::size_t>(from[k])] = Index(k);
  // (A distributed run's tracker names particles by id, in the gathered cloud.)
  if (!distributed_) interfaceGaps_.renumber(to);
  for (std::size_t k = 0; k < n; ++k) radius_[k] = support_ * cloud_.h[k];
  neighbors_.invalidate();  // ghosts and lists name the old indices
  haveRates_ = false;       // and so do the latest rates
}

template <int D>
bool Simulation<D>::updateRanges() {
  // The cloud is grouped by matter id, in id order.
  const std::size_t n = cloud_.size();
  Index begin = 0;
  for (const auto* m : matterView_) {
    Index end = begin;
    while (end < Index(n) && cloud_.matter[end] == m->id()) ++end;
    const_cast<SubstantialMatter*>(m)->setParticleRange(begin, end);
    begin = end;
  }
  return begin == Index(n);
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace pecm
