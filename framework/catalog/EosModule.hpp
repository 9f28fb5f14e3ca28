#pragma once
// Module "eos": pressure and sound speed of every particle from its matter's EOS, one batched
// call per matter and stage; ghosts copy their sources. It is also the guard of the run: a
// non-finite or non-positive density, a non-finite energy or pressure, or an EOS without a
// real sound speed stops the run, naming the particle, its matter, the time and the quantity.
#include "framework/base/Parallel.hpp"
#include "framework/module/PhysicsModule.hpp"
#include "framework/module/RunSetup.hpp"

namespace pecm {

template <int D>
class EosModule final : public PhysicsModule<D> {
 public:
  explicit EosModule(const RunSetup<D>& setup) : matters_(setup.matters) {}
  static constexpr const char* kName = "eos";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Density, Field::Energy}; }
  FieldSet writes() const override { return {Field::Pressure, Field::SoundSpeed}; }
  void evaluate(StageContext<D>& s) override;
  // Every particle's p and c, from the state as it stands (predicted, for the inactive ones).
  bool evaluatesSubsets() const override { return true; }

 private:
  std::vector<const SubstantialMatter*> matters_;
};

// Module "kinematics": dx/dt = v.
template <int D>
class KinematicsModule final : public PhysicsModule<D> {
 public:
  explicit KinematicsModule(const RunSetup<D>&) {}
  static constexpr const char* kName = "kinematics";
  std::string name() const override { return kName; }
  FieldSet reads() const override { return {Field::Velocity}; }
  FieldSet writes() const override { return {Field::PositionRate}; }
  bool evaluatesSubsets() const override { return true; }  // every particle's, cheaply
  void evaluate(StageContext<D>& s) override {
    parallelBlocks(D * s.n, [&](std::size_t b, std::size_t end) {
      for (std::size_t k = b; k < end; ++k) s.dx[k] += s.v[k];
    });
  }
};

// Throws UnstableError if a real particle's state is not physical.
template <int D>
void checkPhysicalState(const StageContext<D>& s,
                        const std::vector<const SubstantialMatter*>& matters);

}  // namespace pecm
