#include "framework/module/Fields.hpp"

namespace pecm {

const char* fieldName(Field f) {
  switch (f) {
    case Field::Position:
      return "position";
    case Field::Velocity:
      return "velocity";
    case Field::Density:
      return "density";
    case Field::Energy:
      return "energy";
    case Field::Pressure:
      return "pressure";
    case Field::SoundSpeed:
      return "sound-speed";
    case Field::VelocityDivergence:
      return "velocity-divergence";
    case Field::PositionRate:
      return "position-rate";
    case Field::Acceleration:
      return "acceleration";
    case Field::DensityRate:
      return "density-rate";
    case Field::EnergyRate:
      return "energy-rate";
    case Field::ExternalEnergy:
      return "external-energy";
    default:
      return "?";
  }
}

std::string FieldSet::describe() const {
  std::string out;
  for (int i = 0; i < static_cast<int>(Field::Count); ++i) {
    if (contains(static_cast<Field>(i))) {
      out += (out.empty() ? "" : ",") + std::string(fieldName(static_cast<Field>(i)));
    }
  }
  return out;
}

}  // namespace pecm
