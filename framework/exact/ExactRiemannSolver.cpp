#include "framework/exact/ExactRiemannSolver.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "framework/exact/Hugoniot.hpp"
#include "framework/exact/Isentrope.hpp"

namespace pecm {

namespace {

double consistentC(const Eos& eos, double rho, double e) {
  const double c2 = eos.consistentSoundSpeed2(rho, e);
  return c2 > 0.0 ? std::sqrt(c2) : 0.0;
}

}  // namespace

ExactRiemannSolver::ExactRiemannSolver(const RiemannSide& left, const RiemannSide& right)
    : in_{left, right} {
  SideSolution* sides[2] = {&left_, &right_};
  double pLowest[2];
  for (int k = 0; k < 2; ++k) {
    const RiemannSide& s = in_[k];
    if (!s.eos || !(s.rho > 0.0)) throw std::invalid_argument("Riemann side needs rho > 0");
    SideSolution& out = *sides[k];
    out.outer = {s.rho, s.u, s.eos->pressure(s.rho, s.e), s.e};
    out.cOuter = consistentC(*s.eos, s.rho, s.e);
    if (!(out.cOuter > 0.0)) {
      throw std::domain_error("Riemann side has no real consistent sound speed");
    }
    if (out.outer.p < s.pressureFloor) {
      throw std::domain_error("Riemann side starts below its pressure floor");
    }
    // The lowest pressure this side reaches by expansion.
    const Isentrope isentrope(*s.eos, s.rho, s.e);
    const auto end = isentrope.expandToPressure(s.pressureFloor);
    pLowest[k] = end.ended ? std::max(end.point.p, s.pressureFloor) : s.pressureFloor;
    if (end.ended && end.point.c <= 1e-11 * out.cOuter && end.point.p < 1e-12 * out.outer.p) {
      pLowest[k] = std::max(0.0, s.pressureFloor);  // a gamma-law gas: vacuum at p = 0
    }
  }
  const double du = in_[1].u - in_[0].u;
  auto F = [&](double p) { return waveFunction(0, p) + waveFunction(1, p) + du; };
  const double pLo = std::max(pLowest[0], pLowest[1]);
  const double fLo = F(pLo);
  if (fLo >= 0.0) {
    // Even expanded to their lowest pressures the sides separate: a cavity (or, at equality,
    // the threshold case where the two fans just touch).
    cavity_ = fLo > 0.0;
    finishSide(0, pLowest[0]);
    finishSide(1, pLowest[1]);
    return;
  }
  double pHi = std::max({left_.outer.p, right_.outer.p, pLo + 1.0});
  double fHi = F(pHi);
  for (int k = 0; k < 200 && fHi < 0.0; ++k) {
    pHi = pLo + 2.0 * (pHi - pLo);
    fHi = F(pHi);
  }
  if (fHi < 0.0) throw std::domain_error("Riemann solver: no star pressure bracket found");
  boost::uintmax_t iterations = 300;
  const auto [a, b] = boost::math::tools::toms748_solve(
      F, pLo, pHi, fLo, fHi, boost::math::tools::eps_tolerance<double>(50), iterations);
  const double p = 0.5 * (a + b);
  finishSide(0, p);
  finishSide(1, p);
}

double ExactRiemannSolver::waveFunction(int side, double p) const {
  const RiemannSide& s = in_[side];
  const double pK = s.eos->pressure(s.rho, s.e);
  if (p > pK) return shockState(*s.eos, s.rho, s.e, pK, p).jump;
  if (p == pK) return 0.0;
  return -Isentrope(*s.eos, s.rho, s.e).expandToPressure(p).point.w;
}

void ExactRiemannSolver::finishSide(int side, double p) {
  const RiemannSide& s = in_[side];
  SideSolution& out = side == 0 ? left_ : right_;
  const double sign = side == 0 ? -1.0 : 1.0;  // left waves move left of the contact
  if (p > out.outer.p) {
    const ShockState sh = shockState(*s.eos, s.rho, s.e, out.outer.p, p);
    out.wave = Wave::Shock;
    out.star = {sh.rho, s.u + sign * sh.jump, p, sh.e};
    out.cStar = consistentC(*s.eos, sh.rho, sh.e);
    out.head = out.tail = s.u + sign * sh.massFlux / s.rho;
  } else {
    const auto r = Isentrope(*s.eos, s.rho, s.e).expandToPressure(p);
    out.wave = Wave::Rarefaction;
    out.floorReached = r.ended || p <= s.pressureFloor;
    out.star = {r.point.rho, s.u - sign * r.point.w, r.point.p, r.point.e};
    if (r.ended) out.star.p = std::max(0.0, r.point.p);
    out.cStar = r.point.c;
    out.head = s.u + sign * out.cOuter;
    out.tail = out.star.u + sign * out.cStar;
  }
}

FluidState ExactRiemannSolver::sampleFan(int side, double xi) const {
  const RiemannSide& s = in_[side];
  const double sign = side == 0 ? -1.0 : 1.0;
  // Left fan: u - c = xi with u = u_L + w; right fan: u + c = xi with u = u_R - w. The event
  // is negative at the head and grows monotonically into the fan.
  const auto r = Isentrope(*s.eos, s.rho, s.e).expandUntil([&](const IsentropePoint& q) {
    const double u = s.u - sign * q.w;
    return -sign * (u + sign * q.c - xi);
  });
  return {r.point.rho, s.u - sign * r.point.w, r.point.p, r.point.e};
}

FluidState ExactRiemannSolver::sample(double xi) const {
  // Without a cavity the two sides' star velocities agree to the root's tolerance; one contact
  // speed then separates them (ex1 has u* = -4.5e-13 and +4.5e-13 m/s).
  if (!cavity_ ? xi <= uStar() : xi <= left_.star.u) {
    const SideSolution& L = left_;
    if (xi <= L.head) return L.outer;
    if (xi >= L.tail) return L.star;
    return sampleFan(0, xi);
  }
  if (cavity_ && xi < right_.star.u) return {0.0, xi, 0.0, 0.0};  // cavity
  const SideSolution& R = right_;
  if (xi >= R.head) return R.outer;
  if (xi <= R.tail) return R.star;
  return sampleFan(1, xi);
}

std::string ExactRiemannSolver::describe() const {
  std::ostringstream s;
  s.precision(6);
  auto wave = [&](const SideSolution& side, const char* name) {
    s << "  " << name << ": ";
    if (side.wave == Wave::Shock) {
      s << "shock, speed " << side.head;
    } else {
      s << "rarefaction, head " << side.head << ", tail " << side.tail;
      if (side.floorReached) s << " (expanded to its lowest pressure)";
    }
    s << "\n    star: rho " << side.star.rho << "  u " << side.star.u << "  p " << side.star.p
      << "  e " << side.star.e << "  c " << side.cStar << "\n";
  };
  s << "wave pattern: " << (left_.wave == Wave::Shock ? "shock" : "rarefaction") << " | "
    << (cavity_ ? "cavity" : "contact") << " | "
    << (right_.wave == Wave::Shock ? "shock" : "rarefaction") << "\n";
  wave(left_, "left wave");
  if (cavity_) {
    s << "  cavity between free surfaces at " << left_.star.u << " and " << right_.star.u << "\n";
  } else {
    s << "  contact: speed " << uStar() << ", p* " << pStar() << "\n";
  }
  wave(right_, "right wave");
  return s.str();
}

}  // namespace pecm
