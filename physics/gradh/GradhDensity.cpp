#include "physics/gradh/GradhDensity.hpp"

#include <cmath>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/base/Parallel.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm {

namespace {

// A particle's kernel sums at a trial h: rho(h) and d rho / dh (j = i included), and the
// velocity's divergence and curl sums.
struct DensitySums {
  double rho = 0.0;
  double drhodh = 0.0;
  double div = 0.0;                                                       // sum_j m_j v_ji . grad W
  Eigen::Matrix<double, 3, 1> rot = Eigen::Matrix<double, 3, 1>::Zero();  // sum_j m_j v_ji x grad W
};

// dW(r, h)/dh = -(D W + r dW/dr) / h, for W = h^-D w(r/h).
template <class K, int D>
double kernelDh(double r, double h, double w) {
  return -(D * w + r * kernelDerivative<K, D>(r, h)) / h;
}

double power(double x, int D) {
  return D == 1 ? x : D == 2 ? x * x : x * x * x;
}

}  // namespace

template <int D>
GradhDensity<D>::GradhDensity(const RunSetup<D>& setup, Weights weights)
    : weights_(weights), eta_(setup.scene.hOverDx) {
  const SceneNode disc = setup.scene.root.table("discretization");
  hCap_ = disc.positive("max_h_over_dx", kInfinity) * setup.scene.dx;
  omega_ = setup.fields->at(kOmegaField, kName);
  curl_ = setup.fields->at(kCurlField, kName);
}

template <int D>
void GradhDensity<D>::evaluate(StageContext<D>& s) {
  std::visit([&](auto k) { solve<decltype(k)>(s); }, s.kernel);
}

template <int D>
template <class K>
void GradhDensity<D>::solve(StageContext<D>& s) {
  const std::size_t n = s.n;
  h_.resize(s.nAll);
  rho_.resize(n);
  double* omega = s.field(omega_);
  double* curl = s.field(curl_);
  double* divv = s.field(Field::VelocityDivergence);
  const double etaD = power(eta_, D);
  // The sums' weights: the masses, or one per particle (the number density).
  if (weights_ == Weights::Number && ones_.size() < s.nAll) ones_.assign(s.nAll, 1.0);
  const double* weight = weights_ == Weights::Number ? ones_.data() : s.m;
  // Pairs closer than E_i - d_i - d are listed (NeighborList.hpp).
  const std::span<const double> x{s.x, D * n};
  const double drift = s.neighbors->largestDisplacement(x, n);
  constexpr double support = K::kSupport;
  constexpr int kMaxIterations = 100;
  long bounded = 0, iterations = 0;
  std::size_t failed = n;
  // Under individual time steps only the active particles are solved; the others keep the h,
  // density, Omega, div v and curl v of their last solve. An active particle starts its solve
  // from its last h carried along its last div v (dh/dt = h div v / D): 1.55 kernel sums per
  // solve instead of 1.80 on 3D Sedov's octant.
  const std::size_t owners = s.owners();
  const bool subset = s.subset;
  solvedAt_.resize(n, s.t);
  parallelFor(owners, [&](std::size_t k) {
    const std::size_t i = s.owner(k);
    const Index ii = static_cast<Index>(i);
    const Vec<D> xi = s.position(ii);
    const double mi = weight[i];
    const double target = mi * etaD;  // (weighted) rho h^D at the solution
    const auto neighbours = s.neighbors->neighbors(i);
    const Vec<D> vi = s.velocity(ii);
    // The sums at a trial h; div v and curl v come with them (the last trial's are kept).
    auto sums = [&](double h) {
      const double w0 = kernelValue<K, D>(0.0, h);
      DensitySums r{mi * w0, mi * kernelDh<K, D>(0.0, h, w0)};
      const double reach2 = support * support * h * h;
      const double invH = 1.0 / h;  // no division per pair
      for (Index j : neighbours) {
        const Vec<D> xij = xi - s.position(j);
        const double r2 = xij.squaredNorm();
        if (r2 >= reach2 || r2 == 0.0) continue;
        const double rj = std::sqrt(r2);
        const double w = kernelValue<K, D>(rj, h);
        const double dw = kernelDerivative<K, D>(rj, h);
        const double mj = weight[static_cast<std::size_t>(j)];
        r.rho += mj * w;
        r.drhodh -= mj * (D * w + rj * dw) * invH;
        // grad_i W = dW/dr x_ij / r_ij, in 1D the sign of x_ij.
        Vec<D> g;
        if constexpr (D == 1) {
          g[0] = xij[0] < 0.0 ? -dw : dw;
        } else {
          g = (dw / rj) * xij;
        }
        const Vec<D> vji = s.velocity(j) - vi;
        r.div += mj * vji.dot(g);
        if constexpr (D == 2) r.rot[2] += mj * (vji[0] * g[1] - vji[1] * g[0]);
        if constexpr (D == 3) r.rot += mj * vji.cross(g);
      }
      return r;
    };
    const double listed = s.neighbors->extendedRadius(i) - s.neighbors->displacement(x, i) - drift;
    const double bound = std::min(hCap_, listed / support);
    const double start = subset ? s.h[i] * std::exp(divv[i] * (s.t - solvedAt_[i]) / D) : s.h[i];
    double lo = 0.0, hi = bound, h = std::min(start, bound);
    bool bracketed = false;  // f(hi) >= 0 seen
    bool lastStep = false;   // h is a Newton step too small to need its sums again
    DensitySums S;
    int it = 0;
    for (; it < kMaxIterations; ++it) {
      S = sums(h);
      const double hD = power(h, D);
      const double f = S.rho - target / hD;
      if (std::abs(f) <= kTolerance * S.rho) break;
      if (f < 0.0) {
        lo = h;
        if (h >= bound) {  // no root inside the listed reach (or the cap): keep the bound
#pragma omp atomic
          ++bounded;
          break;
        }
      } else {
        hi = h;
        bracketed = true;
      }
      const double slope = S.drhodh + D * target / (hD * h);
      double next = h - f / slope;
      const bool inside = slope > 0.0 && next > lo && (bracketed ? next < hi : next <= bound);
      if (!inside) next = bracketed ? 0.5 * (lo + hi) : std::min(bound, 2.0 * h);
      // Newton converges quadratically: after a step of less than kLastStep h the residual
      // is of order kLastStep^2, and rho is m eta^D / h^D itself.
      lastStep = inside && std::abs(next - h) <= kLastStep * h;
      h = next;
      if (lastStep) break;
    }
#pragma omp atomic
    iterations += it + 1;
    if (it == kMaxIterations || !(S.rho > 0.0)) {
#pragma omp critical(pecm_gradh_failure)
      failed = std::min(failed, i);
      return;
    }
    const double rho = lastStep ? target / power(h, D) : S.rho;  // the weighted sum
    h_[i] = h;
    rho_[i] = weights_ == Weights::Number ? s.m[i] * rho : rho;
    omega[i] = 1.0 + h / (D * S.rho) * S.drhodh;
    const double div = S.div;
    const Eigen::Matrix<double, 3, 1> rot = S.rot;
    divv[i] = div / rho;
    curl[i] = rot.norm() / rho;
    solvedAt_[i] = s.t;
  });
  if (failed < n) {
    std::ostringstream msg;
    msg << "gradh-density: the smoothing length of particle " << s.id[failed]
        << " at x = " << s.position(static_cast<Index>(failed)).transpose()
        << " did not converge (rho h^D = m eta^D has no root with a positive density)";
    throw UnstableError(msg.str());
  }
  solves_ += static_cast<long>(owners);
  bounded_ += bounded;
  iterations_ += iterations;
  s.ghosts->copyToGhosts(h_.data(), n);
  for (double* f : {omega, curl, divv}) s.ghosts->copyToGhosts(f, n);
  s.h = h_.data();
  s.rho = rho_.data();
  s.ghosts->setDensity(rho_.data(), n, s.m);
}

template <int D>
std::string GradhDensity<D>::report() const {
  std::ostringstream s;
  s.precision(3);
  s << solves_ << " solves, " << bounded_ << " bounded by their lists' reach or the cap, "
    << (solves_ > 0 ? static_cast<double>(iterations_) / static_cast<double>(solves_) : 0.0)
    << " kernel sums per solve";
  return s.str();
}

template class GradhDensity<1>;
template class GradhDensity<2>;
template class GradhDensity<3>;

}  // namespace pecm
