// Example out-of-tree physics-module plugin: a uniform body force (gravity, a steady
// acceleration of the frame), on every particle of the substantial matters,
//   dv_i/dt += g,
// and the work it does, dE_external/dt += sum_i m_i g . v_i, into the run's external-energy
// account, so that E - E_external stays the run's conservation check. Built as a shared
// library and loaded from a scene's `plugins = ["pecm_body_force"]` (docs/plugins.md walks
// through writing it).
//
// Usage:  [[module]]
//         type = "body-force"
//         acceleration = [0.0, -9.81]   # m/s^2, D components
#include <string>
#include <vector>

#include "framework/catalog/PluginApi.hpp"
#include "framework/scene/SceneNode.hpp"

namespace {

template <int D>
class BodyForce final : public pecm::PhysicsModule<D> {
 public:
  explicit BodyForce(const pecm::RunSetup<D>& setup) {
    if (!setup.options)
      throw pecm::InputError("module 'body-force' is named in a [[module]] table");
    const pecm::SceneNode& node = *setup.options;
    const std::vector<double> g = node.numbers("acceleration");
    if (static_cast<int>(g.size()) != D) {
      node.fail("acceleration",
                "expected " + std::to_string(D) + " component(s), got " + std::to_string(g.size()));
    }
    for (int a = 0; a < D; ++a) g_[a] = g[a];
  }
  static constexpr const char* kName = "body-force";
  std::string name() const override { return kName; }
  pecm::FieldSet reads() const override { return {pecm::Field::Velocity}; }
  pecm::FieldSet writes() const override {
    return {pecm::Field::Acceleration, pecm::Field::ExternalEnergy};
  }
  void evaluate(pecm::StageContext<D>& s) override {
    double power = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
      double gv = 0.0;
      for (int a = 0; a < D; ++a) {
        s.dv[D * i + a] += g_[a];
        gv += g_[a] * s.v[D * i + a];
      }
      power += s.m[i] * gv;
    }
    if (s.dExternal) *s.dExternal += power;
  }

 private:
  double g_[D] = {};
};

}  // namespace

PECM_PLUGIN_ENTRY {
  if (api->abiVersion != pecm::kPluginAbiVersion) return 1;
  api->catalog->addModule<BodyForce>(
      "uniform body force dv/dt = g (plugin example: [[module]] type = \"body-force\", "
      "acceleration = [...])");
  return 0;
}
