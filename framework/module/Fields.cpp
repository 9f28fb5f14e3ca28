#include "framework/module/Fields.hpp"

#include <stdexcept>

#include "framework/base/Errors.hpp"

namespace pecm {

FieldRegistry::FieldRegistry()
    : entries_{{"position", "x (integrated)"},
               {"velocity", "v (integrated)"},
               {"density", "rho (integrated, or summed)"},
               {"energy", "specific internal energy e (integrated)"},
               {"pressure", "p from the EOS"},
               {"sound-speed", "c from the EOS"},
               {"velocity-divergence", "sum_j V_j (v_j - v_i) . grad_i W_ij"},
               {"position-rate", "dx/dt"},
               {"acceleration", "dv/dt"},
               {"density-rate", "drho/dt"},
               {"energy-rate", "de/dt"},
               {"external-energy", "energy added from outside the particles (W)"}} {}

Field FieldRegistry::add(const std::string& name, const std::string& description) {
  for (const Entry& e : entries_) {
    if (e.name == name) throw std::logic_error("field '" + name + "' is registered twice");
  }
  if (count() >= kMaxFields) {
    throw std::logic_error("field '" + name + "': a run has at most " + std::to_string(kMaxFields) +
                           " fields");
  }
  entries_.push_back({name, description});
  return Field(count() - 1);
}

Field FieldRegistry::at(const std::string& name, const std::string& where) const {
  std::string valid;
  for (int k = 0; k < count(); ++k) {
    if (entries_[k].name == name) return Field(k);
    valid += (valid.empty() ? "" : ", ") + entries_[k].name;
  }
  throw InputError(where + ": unknown field '" + name + "'. Valid fields: " + valid);
}

std::string FieldSet::describe(const FieldRegistry& names) const {
  std::string out;
  for (int i = 0; i < names.count(); ++i) {
    if (contains(Field(i))) out += (out.empty() ? "" : ",") + names.name(Field(i));
  }
  return out;
}

}  // namespace pecm
