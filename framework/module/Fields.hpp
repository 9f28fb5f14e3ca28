#pragma once
// The per-particle fields that physics modules read and write: the scheduler orders modules by
// them, and the run allocates a derived field (a scalar per particle, real then ghost) only
// when some module writes it. The framework's own fields are the constants Field::Position ...
// Field::ExternalEnergy; a module or plugin registers more in its run's FieldRegistry (the
// catalog's, by name, once), up to kMaxFields in all:
//   const Field tracer = catalog.addField("tracer", "a passive scalar");   // at registration
//   setup.fields->at("tracer", where)                                      // in a module
// The state and rate fields (position ... energy-rate, external-energy) name the parts of the
// integrated state; every other field, VelocityDivergence and all registered ones, is derived.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace pecm {

class Field {
 public:
  constexpr Field() = default;
  constexpr explicit Field(int id) : id_(id) {}
  constexpr int id() const { return id_; }
  friend constexpr bool operator==(Field, Field) = default;

  static const Field Position, Velocity, Density, Energy, Pressure, SoundSpeed, VelocityDivergence,
      PositionRate, Acceleration, DensityRate, EnergyRate,
      // Energy that sources outside the particles add (a beam): one integrated scalar, so
      // that the energy budget E - E_external is checked by the conservation totals.
      ExternalEnergy;

 private:
  int id_ = 0;
};

inline constexpr Field Field::Position{0};
inline constexpr Field Field::Velocity{1};
inline constexpr Field Field::Density{2};
inline constexpr Field Field::Energy{3};
inline constexpr Field Field::Pressure{4};
inline constexpr Field Field::SoundSpeed{5};
inline constexpr Field Field::VelocityDivergence{6};
inline constexpr Field Field::PositionRate{7};
inline constexpr Field Field::Acceleration{8};
inline constexpr Field Field::DensityRate{9};
inline constexpr Field Field::EnergyRate{10};
inline constexpr Field Field::ExternalEnergy{11};
inline constexpr int kBuiltinFields = 12;
inline constexpr int kMaxFields = 64;

class FieldRegistry;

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
  // The fields' names, comma-separated, in id order.
  std::string describe(const FieldRegistry& names) const;

 private:
  static std::uint64_t bit(Field f) { return std::uint64_t{1} << f.id(); }
  std::uint64_t bits_ = 0;
};

// The fields of a run by name: the framework's own, then the registered ones.
class FieldRegistry {
 public:
  FieldRegistry();
  // A new derived field; a name registered before, or more than kMaxFields fields in all, is
  // an error (std::logic_error: a defect of the registering code, not of a scene).
  Field add(const std::string& name, const std::string& description);
  // The field called `name`; an unknown name is bad input (InputError, prefixed by `where`,
  // with the valid names).
  Field at(const std::string& name, const std::string& where) const;
  const std::string& name(Field f) const { return entries_.at(f.id()).name; }
  const std::string& description(Field f) const { return entries_.at(f.id()).description; }
  int count() const { return static_cast<int>(entries_.size()); }
  // VelocityDivergence and every registered field: a scalar per particle that the run keeps.
  static bool isDerived(Field f) {
    return f == Field::VelocityDivergence || f.id() >= kBuiltinFields;
  }

 private:
  struct Entry {
    std::string name, description;
  };
  std::vector<Entry> entries_;
};

}  // namespace pecm
