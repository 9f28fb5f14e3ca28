#include "framework/run/Scheduler.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace pecm {

template <int D>
Scheduler<D>::Scheduler(std::vector<std::unique_ptr<PhysicsModule<D>>> modules) {
  // Kahn's algorithm, always taking the earliest ready module so that the method's order is
  // kept wherever the data flow allows it.
  const std::size_t n = modules.size();
  std::vector<std::vector<std::size_t>> after(n);
  std::vector<int> pending(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (a != b && modules[a]->writes().intersects(modules[b]->reads()) &&
          !(modules[b]->writes().intersects(modules[a]->reads()) && b < a)) {
        after[a].push_back(b);
        ++pending[b];
      }
    }
  }
  std::vector<bool> done(n, false);
  for (std::size_t placed = 0; placed < n; ++placed) {
    std::size_t pick = n;
    for (std::size_t k = 0; k < n && pick == n; ++k) {
      if (!done[k] && pending[k] == 0) pick = k;
    }
    if (pick == n) {
      std::string names;
      for (std::size_t k = 0; k < n; ++k) {
        if (!done[k]) names += " " + modules[k]->name();
      }
      throw std::logic_error("physics modules depend on each other in a cycle:" + names);
    }
    done[pick] = true;
    for (std::size_t b : after[pick]) --pending[b];
    modules_.push_back(std::move(modules[pick]));
  }
}

template <int D>
StepLimit Scheduler<D>::stableTimeStep() const {
  StepLimit limit;
  for (const auto& m : modules_) limit.offer(m->stableTimeStep());
  return limit;
}

template <int D>
bool Scheduler<D>::transferMatter(double t, const std::int64_t* id, std::int32_t* matter,
                                  std::size_t n) const {
  bool moved = false;
  for (const auto& m : modules_) moved |= m->transferMatter(t, id, matter, n);
  return moved;
}

template <int D>
bool Scheduler<D>::transfersMatter() const {
  for (const auto& m : modules_) {
    if (!m->transfer().empty()) return true;
  }
  return false;
}

template <int D>
FieldSet Scheduler<D>::written() const {
  FieldSet s;
  for (const auto& m : modules_) s = s | m->writes();
  return s;
}

template <int D>
bool Scheduler<D>::hasImplicit() const {
  for (const auto& m : modules_) {
    if (m->timePart() == TimePart::Implicit) return true;
  }
  return false;
}

template <int D>
std::vector<std::string> Scheduler<D>::withoutSubsets() const {
  std::vector<std::string> names;
  for (const auto& m : modules_) {
    if (!m->evaluatesSubsets()) names.push_back(m->name());
  }
  return names;
}

template <int D>
std::string Scheduler<D>::explain(const FieldRegistry& fields) const {
  std::ostringstream s;
  s << "  " << std::left << std::setw(4) << "#" << std::setw(22) << "module" << std::setw(10)
    << "part"
    << "reads -> writes\n";
  for (std::size_t k = 0; k < modules_.size(); ++k) {
    const auto& m = *modules_[k];
    std::string after;
    for (std::size_t j = 0; j < k; ++j) {
      if (modules_[j]->writes().intersects(m.reads())) {
        after += (after.empty() ? "" : ", ") + modules_[j]->name();
      }
    }
    s << "  " << std::setw(4) << k + 1 << std::setw(22) << m.name() << std::setw(10)
      << (m.timePart() == TimePart::Implicit ? "implicit" : "explicit")
      << m.reads().describe(fields) << " -> " << m.writes().describe(fields);
    if (!after.empty()) s << "  (after " << after << ")";
    s << "\n";
    if (!m.transfer().empty()) s << "      mass transfer at step ends: " << m.transfer() << "\n";
  }
  return s.str();
}

template <int D>
std::vector<std::string> Scheduler<D>::moduleNames() const {
  std::vector<std::string> names;
  for (const auto& m : modules_) names.push_back(m->name());
  return names;
}

template <int D>
std::vector<std::string> Scheduler<D>::reports() const {
  std::vector<std::string> lines;
  for (const auto& m : modules_) {
    const std::string r = m->report();
    if (!r.empty()) lines.push_back(m->name() + ": " + r);
  }
  return lines;
}

template class Scheduler<1>;
template class Scheduler<2>;
template class Scheduler<3>;

}  // namespace pecm
