#pragma once
// Names of the per-particle fields that physics modules read and write; the scheduler orders
// modules by them and allocates a derived field only when some module writes it.
#include <cstdint>
#include <initializer_list>
#include <string>

namespace pecm {

enum class Field : int {
  Position,
  Velocity,
  Density,
  Energy,
  Pressure,
  SoundSpeed,
  VelocityDivergence,
  PositionRate,
  Acceleration,
  DensityRate,
  EnergyRate,
  // Energy that sources outside the particles add (a beam): one integrated scalar, so that
  // the energy budget E - E_external is checked by the conservation totals.
  ExternalEnergy,
  Count
};

const char* fieldName(Field f);

// A set of fields as a bit mask.
class FieldSet {
 public:
  FieldSet() = default;
  FieldSet(std::initializer_list<Field> fields) {
    for (Field f : fields) add(f);
  }
  void add(Field f) { bits_ |= bit(f); }
  bool contains(Field f) const { return (bits_ & bit(f)) != 0; }
  bool intersects(const FieldSet& o) const { return (bits_ & o.bits_) != 0; }
  FieldSet operator|(const FieldSet& o) const {
    FieldSet s;
    s.bits_ = bits_ | o.bits_;
    return s;
  }
  std::string describe() const;

 private:
  static std::uint32_t bit(Field f) { return 1u << static_cast<int>(f); }
  std::uint32_t bits_ = 0;
};

}  // namespace pecm
