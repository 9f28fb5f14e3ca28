// Fields beyond the framework's own: the registry (names, ids past the built-ins, a duplicate
// and an unknown name refused, the limit), and a run whose two [[module]] tables pass a
// registered field from a writer to a reader named before it: the scheduler puts the writer
// first, the run allocates the field, and the reader sees what the writer wrote.
#include <gtest/gtest.h>

#include <stdexcept>

#include "framework/base/Errors.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

using namespace pecm;

TEST(Fields, RegistryNamesTheBuiltinsAndAddsNewOnes) {
  FieldRegistry r;
  EXPECT_EQ(r.count(), kBuiltinFields);
  EXPECT_EQ(r.name(Field::VelocityDivergence), "velocity-divergence");
  EXPECT_EQ(r.at("sound-speed", "here"), Field::SoundSpeed);
  const Field tracer = r.add("tracer", "a passive scalar");
  EXPECT_EQ(tracer.id(), kBuiltinFields);
  EXPECT_EQ(r.at("tracer", "here"), tracer);
  EXPECT_TRUE(FieldRegistry::isDerived(tracer));
  EXPECT_TRUE(FieldRegistry::isDerived(Field::VelocityDivergence));
  EXPECT_FALSE(FieldRegistry::isDerived(Field::Pressure));
  EXPECT_THROW(r.add("tracer", "again"), std::logic_error);
  try {
    r.at("tracr", "scene.toml:3:1: module.field");
    FAIL() << "no error for an unknown field";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.toml:3:1: module.field: unknown field 'tracr'"), std::string::npos)
        << what;
    EXPECT_NE(what.find("tracer"), std::string::npos) << what;
  }
  for (int k = r.count(); k < kMaxFields; ++k) r.add("f" + std::to_string(k), "");
  EXPECT_THROW(r.add("one-too-many", ""), std::logic_error);
  // A set holds ids past 32.
  FieldSet s{Field::Density, Field(kMaxFields - 1)};
  EXPECT_TRUE(s.contains(Field(kMaxFields - 1)));
  EXPECT_FALSE(s.contains(Field(kMaxFields - 2)));
  EXPECT_EQ(s.describe(r), "density,f63");
}

namespace {

// Writes tracer_i = 2 x_i, or reads it and adds it to de/dt.
template <int D>
class TracerModule final : public PhysicsModule<D> {
 public:
  TracerModule(const RunSetup<D>& setup, bool writer)
      : writer_(writer), tracer_(setup.fields->at("tracer", "test")) {}
  std::string name() const override { return writer_ ? "tracer-writer" : "tracer-reader"; }
  FieldSet reads() const override {
    return writer_ ? FieldSet{Field::Position} : FieldSet{tracer_};
  }
  FieldSet writes() const override {
    return writer_ ? FieldSet{tracer_} : FieldSet{Field::EnergyRate};
  }
  void evaluate(StageContext<D>& s) override {
    double* tracer = s.field(tracer_);
    ASSERT_NE(tracer, nullptr);
    for (std::size_t i = 0; i < s.n; ++i) {
      if (writer_)
        tracer[i] = 2.0 * s.x[D * i];
      else
        s.de[i] += tracer[i];
    }
  }

 private:
  bool writer_;
  Field tracer_;
};

}  // namespace

TEST(Fields, ARegisteredFieldPassesFromItsWriterToItsReader) {
  Catalog catalog;
  registerBuiltins(catalog);
  catalog.addField("tracer", "twice the position");
  ModuleFactory reader{
      [](const RunSetup<1>& s) { return std::make_unique<TracerModule<1>>(s, false); }, {}, {}};
  ModuleFactory writer{
      [](const RunSetup<1>& s) { return std::make_unique<TracerModule<1>>(s, true); }, {}, {}};
  catalog.addModule("tracer-reader", "reads the tracer", reader);
  catalog.addModule("tracer-writer", "writes the tracer", writer);
  const std::string text =
      "[run]\nt_end = 1e-3\nmethod = \"sph\"\ndimension = 1\n[discretization]\ndx = 0.1\n"
      "[[matter]]\nname = \"gas\"\nclass = \"fluid\"\nregion = { x = [0.0, 1.0] }\nrho = 1.0\n"
      "p = 1.0\neos = { type = \"ideal-gas\", gamma = 1.4 }\n"
      "[[module]]\ntype = \"tracer-reader\"\n[[module]]\ntype = \"tracer-writer\"\n";
  const Scene scene = Scene::parse(SceneDocument::fromString(text, "tracer.toml"));
  Simulation<1> sim(scene, catalog);
  const auto names = sim.explain();
  EXPECT_LT(names.find("tracer-writer"), names.find("tracer-reader")) << names;
  EXPECT_NE(names.find("-> tracer"), std::string::npos) << names;
  std::vector<double> y = sim.cloud().state, withTracer(y.size()), without(y.size());
  sim.rhs(0.0, y.data(), withTracer.data());
  // The same rates without the modules: de/dt differs by exactly 2 x_i.
  Catalog plain;
  registerBuiltins(plain);
  const std::string base = text.substr(0, text.find("[[module]]"));
  const Scene plainScene = Scene::parse(SceneDocument::fromString(base, "plain.toml"));
  Simulation<1> reference(plainScene, plain);
  reference.rhs(0.0, y.data(), without.data());
  const auto& L = sim.cloud().layout;
  const std::size_t n = sim.cloud().size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_DOUBLE_EQ(L.e(withTracer.data())[i] - L.e(without.data())[i], 2.0 * L.x(y.data())[i])
        << i;
  }
}
