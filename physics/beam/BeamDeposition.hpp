#pragma once
// Module "beam-deposition": the energy a RayBeam (materials/RayBeam.hpp) deposits in the
// particles it crosses, Beer-Lambert along the beam,
//   dI/ds = -kappa_m rho I,   de_i/dt = (power absorbed in particle i) / m_i.
// Column integration. The cross-section is cut into square rays of width w = the scene's dx,
// perpendicular to the beam (one ray in 1D). A particle belongs to the rays around it with
// cloud-in-cell weights of its transverse position (two rays in 2D, four in 3D; on a lattice
// aligned with the beam each particle lies in one ray). Within a ray the particles are taken
// in order of depth s = x . n, and each one is a slab of column mass sigma = weight m_i / A
// (A = w^(D-1), the ray's area; in 1D sigma = m_i, the mass per area): it absorbs
//   P = A I_in (1 - exp(-kappa_i sigma)),   I_out = I_in exp(-kappa_i sigma).
// So each ray takes exactly I0 A (1 - exp(-tau)) of its incoming power, tau its optical depth,
// and the deposition tends to kappa rho I per unit volume as the spacing shrinks. The power
// added is the rate of the external-energy account (Field::ExternalEnergy).
// Particles without absorption (kappa = 0) let the beam pass. The beam covers the whole
// cross-section of the matter and enters on its upstream side.
#include <array>
#include <cstdint>
#include <vector>

#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

class RayBeam;

template <int D>
class BeamDeposition final : public PhysicsModule<D> {
 public:
  explicit BeamDeposition(const RunSetup<D>& setup);
  static constexpr const char* kName = "beam-deposition";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Position}; }
  FieldSet writes() const override { return {Field::EnergyRate, Field::ExternalEnergy}; }
  void evaluate(StageContext<D>& s) override;

 private:
  struct Slab {
    std::int64_t ray0, ray1;  // the ray's transverse indices (0 for unused axes)
    double depth;             // s = x . n
    std::int64_t particle;
    double weight;  // cloud-in-cell weight of the particle in this ray
  };
  const RayBeam* beam_;
  double width_;
  std::vector<double> kappa_;                          // per matter id
  std::array<std::array<double, 3>, 2> transverse_{};  // unit vectors across the beam
  std::array<double, 2> origin_{};                     // the first ray's lower edge
  std::vector<Slab> slabs_;
  std::vector<double> power_;
};

extern template class BeamDeposition<1>;
extern template class BeamDeposition<2>;
extern template class BeamDeposition<3>;

}  // namespace pecm
