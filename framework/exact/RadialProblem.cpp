#include "framework/exact/RadialProblem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace pecm {

namespace {

// Directions that cover the symmetry sector: all of them, each component's sign fixed on the
// axes with a symmetry plane (sign[a] = +1 or -1; 0: free). The axes are among them (the
// nearest faces of a box about its corner); a direction along a face stays inside (faces
// belong to the box). The radius found is exact for boxes, balls about c and their
// intersections, and within 1e-5 relative (the angular step) otherwise.
std::vector<Point3> sectorDirections(int D, const std::array<int, 3>& sign) {
  std::vector<Point3> dirs;
  if (D == 1) {
    dirs = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  } else if (D == 2) {
    const int n = 1440;  // every quarter degree, the axes included
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / n;
      dirs.push_back({std::cos(phi), std::sin(phi), 0.0});
    }
  } else {
    for (int a = 0; a < 3; ++a) {  // the axes, where a box's faces are nearest
      for (double sgn : {1.0, -1.0}) {
        Point3 d{0.0, 0.0, 0.0};
        d[a] = sgn;
        dirs.push_back(d);
      }
    }
    const int n = 4000;  // a Fibonacci sphere
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
      const double z = 1.0 - 2.0 * (k + 0.5) / n;
      const double s = std::sqrt(1.0 - z * z);
      dirs.push_back({s * std::cos(golden * k), s * std::sin(golden * k), z});
    }
  }
  for (Point3& d : dirs) {
    for (int a = 0; a < D; ++a) {
      if (sign[a] != 0) d[a] = sign[a] * std::abs(d[a]);
    }
  }
  return dirs;
}

// The distance from c along d to the first point outside the shape (within `step`, refined by
// bisection), or 0 if c + step/2 d is outside.
double exitDistance(const Shape& shape, const Point3& c, const Point3& d, double step,
                    double limit) {
  auto inside = [&](double r) {
    Point3 x;
    for (int a = 0; a < 3; ++a) x[a] = c[a] + r * d[a];
    return shape.contains(x);
  };
  double lo = 0.0, hi = step;
  while (hi <= limit && inside(hi)) lo = hi, hi += step;
  if (hi > limit) return limit;
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

std::optional<RadialProblem> RadialProblem::of(const std::vector<const SubstantialMatter*>& matters,
                                               int dimension,
                                               const std::vector<MirrorPlane>& mirrors,
                                               double spacing, double margin) {
  if (matters.size() != 1) return std::nullopt;
  const SubstantialMatter& m = *matters.front();
  const double gamma = m.eos().gammaLawIndex();
  if (!(gamma > 1.0)) return std::nullopt;
  RadialProblem p;
  if (m.radialVelocity() && !m.hotSpot() && m.radialVelocity()->speed < 0.0) {
    p.kind_ = Kind::Noh;
    p.center_ = m.radialVelocity()->center;
  } else if (m.hotSpot() && !m.hotSpot()->gaussian && !m.radialVelocity() &&
             std::all_of(m.initialVelocity().begin(), m.initialVelocity().end(),
                         [](double v) { return v == 0.0; })) {
    p.kind_ = Kind::Sedov;
    p.center_ = m.hotSpot()->center;
  } else {
    return std::nullopt;
  }
  p.j_ = dimension;
  p.gamma_ = gamma;
  p.rho0_ = m.initialDensity();
  p.margin_ = margin;
  const Region& box = m.region();
  std::array<int, 3> sign{0, 0, 0};
  for (const MirrorPlane& plane : mirrors) {
    const double tol = 1e-9 * std::max(1.0, box.length(plane.axis));
    if (std::abs(plane.position - p.center_[plane.axis]) > tol) continue;
    if (sign[plane.axis] != 0) continue;  // both faces of a zero-width axis: not a scene
    sign[plane.axis] = box.lo[plane.axis] >= plane.position - tol ? 1 : -1;
    ++p.planes_;
  }
  double diagonal = 0.0;
  for (int a = 0; a < dimension; ++a) diagonal += box.length(a) * box.length(a);
  diagonal = std::sqrt(diagonal);
  p.rIn_ = diagonal;
  for (const Point3& d : sectorDirections(dimension, sign)) {
    p.rIn_ = std::min(p.rIn_, exitDistance(m.shape(), p.center_, d, 0.25 * spacing, diagonal));
  }
  if (p.kind_ == Kind::Noh) {
    p.noh_.emplace(dimension, gamma, p.rho0_, -m.radialVelocity()->speed);
  } else {
    // SedovSolution's planar E is the energy on one side of the plane (Kamm & Timmes).
    const double full = m.hotSpot()->energy * std::pow(2.0, p.planes_);
    const double energy = dimension == 1 ? 0.5 * full : full;
    p.sedov_ = std::make_shared<SedovSolution>(dimension, gamma, p.rho0_, energy);
  }
  return p;
}

double RadialProblem::shockRadius(double t) const {
  return noh_ ? noh_->shockRadius(t) : sedov_->shockRadius(t);
}

double RadialProblem::postShockDensity(double t) const {
  return noh_ ? noh_->postShockDensity() : sedov_->postShock(t).rho;
}

double RadialProblem::preShockDensity(double t) const {
  return noh_ ? noh_->preShockDensity(shockRadius(t), t) : rho0_;
}

FluidState RadialProblem::at(double r, double t) const {
  if (noh_) return noh_->at(r, t);
  const SedovPoint q = sedov_->at(r, t);
  return {q.rho, q.u, q.p, q.e};
}

double RadialProblem::measureRadius(double t) const {
  if (fixedRadius_ > 0.0) return fixedRadius_;
  if (noh_) return std::max(0.0, rIn_ - noh_->speed() * t - margin_);
  return rIn_;
}

double RadialProblem::validUntil() const {
  if (noh_) {
    // R(t) = us t reaches r_in - u0 t - margin (or the fixed radius).
    const double us = noh_->shockRadius(1.0);
    if (fixedRadius_ > 0.0) return fixedRadius_ / us;
    return std::max(0.0, rIn_ - margin_) / (us + noh_->speed());
  }
  // R(t) = (E t^2 / (alpha rho0))^(1/(j+2)) reaches the measured radius, less the margin.
  const double r = std::max(0.0, measureRadius(0.0) - margin_);
  const double r1 = sedov_->shockRadius(1.0);
  return std::pow(r / r1, 0.5 * (j_ + 2));
}

std::string RadialProblem::describe() const {
  std::ostringstream s;
  s.precision(6);
  s << (noh_ ? "Noh implosion" : "Sedov blast") << " (geometry j = " << j_ << ", gamma " << gamma_
    << ", rho0 " << rho0_ << ") about [";
  for (int a = 0; a < j_; ++a) s << (a ? ", " : "") << center_[a];
  s << "]";
  if (planes_ > 0)
    s << ", " << planes_ << " symmetry plane(s) (the scene is 1/" << (1 << planes_) << " of it)";
  if (noh_) {
    s << ": inflow speed " << noh_->speed() << ", post-shock density " << noh_->postShockDensity()
      << ", shock at " << noh_->shockRadius(1.0) << " t";
  } else {
    s << ": energy " << (j_ == 1 ? 2.0 : 1.0) * sedov_->energy() << " (alpha " << sedov_->alpha()
      << "), shock at " << sedov_->shockRadius(1.0) << " t^(2/" << j_ + 2 << ")";
  }
  s << "; region holds a ball of radius " << rIn_ << " about the center";
  return s.str();
}

}  // namespace pecm
