// Region shapes, lattices, velocity fields and hot spots (framework/core/Shape.hpp,
// framework/run/Lattice.hpp): what a 2D/3D scene is made of. Shapes against points whose
// answer is known; lattices by their neighbour counts and distances; scenes by the particles'
// total volume, velocities and energy against the closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "framework/base/Errors.hpp"
#include "framework/run/Lattice.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

using namespace pecm;

namespace {

struct TextScene {
  Catalog catalog;
  Scene scene;
  explicit TextScene(const std::string& text, std::vector<std::string> overrides = {})
      : scene(Scene::parse(SceneDocument::fromString(text, "shapes.toml", overrides))) {
    registerBuiltins(catalog);
  }
};

// A 2D scene of one gas matter with the given region (and extra matter keys).
std::string scene2d(const std::string& region, const std::string& extra = "",
                    const std::string& discretization = "dx = 0.02") {
  return "[run]\nt_end = 0.1\nmethod = \"sph\"\ndimension = 2\n[discretization]\n" +
         discretization +
         "\n[boundary]\nx = \"free\"\ny = \"free\"\n[[matter]]\nname = \"gas\"\n"
         "class = \"fluid\"\nregion = " +
         region + "\nrho = 2.0\np = 1.0\n" + extra +
         "eos = { type = \"ideal-gas\", gamma = 1.4 }\n";
}

std::string errorOf(const std::string& text) {
  try {
    TextScene s(text);
    Simulation<2> sim(s.scene, s.catalog);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <int D>
double totalVolume(const Simulation<D>& sim) {
  double v = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) v += sim.cloud().m[i] / sim.cloud().rho()[i];
  return v;
}

}  // namespace

TEST(Shapes, QuarterDiscHoldsItsArea) {
  // The quarter disc r < 1 of x, y > 0, as an intersection; its particles' volume is the area
  // pi / 4 to the lattice's resolution (cells cut by the arc: O(dx) relative).
  TextScene s(
      scene2d("{ shape = \"intersection\", of = [ { x = [0.0, 1.0], y = [0.0, 1.0] }, "
              "{ shape = \"disc\", center = [0.0, 0.0], radius = 1.0 } ] }"));
  Simulation<2> sim(s.scene, s.catalog);
  const double area = 0.25 * std::numbers::pi;
  EXPECT_NEAR(totalVolume(sim) / area, 1.0, 0.01);
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) {
    const double r = std::hypot(sim.cloud().x()[2 * i], sim.cloud().x()[2 * i + 1]);
    ASSERT_LE(r, 1.0);
  }
  EXPECT_FALSE(sim.matters()[0]->isBox());
}

TEST(Shapes, DifferenceAndUnionAndHalfSpace) {
  // A unit box minus a disc of radius 0.25 at its center: 1 - pi/16.
  TextScene d(
      scene2d("{ shape = \"difference\", of = [ { x = [0.0, 1.0], y = [0.0, 1.0] }, "
              "{ shape = \"disc\", center = [0.5, 0.5], radius = 0.25 } ] }",
              "", "dx = 0.01"));
  Simulation<2> diff(d.scene, d.catalog);
  EXPECT_NEAR(totalVolume(diff), 1.0 - std::numbers::pi / 16.0, 2e-3);
  // Two overlapping boxes: the union counts the overlap once (area 2 - 0.25 = 1.75).
  TextScene u(
      scene2d("{ shape = \"union\", of = [ { x = [0.0, 1.0], y = [0.0, 1.0] }, "
              "{ x = [0.5, 1.5], y = [0.5, 1.5] } ] }"));
  Simulation<2> uni(u.scene, u.catalog);
  EXPECT_NEAR(totalVolume(uni), 1.75, 1e-9);
  // A box cut by the half-space x + y <= 1: the triangle of area 1/2.
  TextScene h(
      scene2d("{ shape = \"intersection\", of = [ { x = [0.0, 1.0], y = [0.0, 1.0] }, "
              "{ shape = \"half-space\", point = [0.5, 0.5], normal = [1.0, 1.0] } ] }",
              "", "dx = 0.01"));
  Simulation<2> tri(h.scene, h.catalog);
  EXPECT_NEAR(totalVolume(tri), 0.5, 6e-3);
  for (std::size_t i = 0; i < tri.cloud().size(); ++i) {
    ASSERT_LE(tri.cloud().x()[2 * i] + tri.cloud().x()[2 * i + 1], 1.0);
  }
}

TEST(Shapes, BadShapesAreNamed) {
  EXPECT_NE(errorOf(scene2d("{ shape = \"half-space\", point = [0.0, 0.0], normal = [1.0, 1.0] }"))
                .find("unbounded"),
            std::string::npos);
  EXPECT_NE(errorOf(scene2d("{ shape = \"sphere\", center = [0.0, 0.0], radius = 1.0 }"))
                .find("write \"ball\""),
            std::string::npos);
  EXPECT_NE(errorOf(scene2d("{ shape = \"union\", of = [ { x = [0.0, 1.0], y = [0.0, 1.0] } ] }"))
                .find("at least two shapes"),
            std::string::npos);
  EXPECT_NE(errorOf(scene2d("{ shape = \"disc\", center = [0.0], radius = 1.0 }"))
                .find("expected 2 coordinate(s)"),
            std::string::npos);
  EXPECT_NE(errorOf(scene2d("{ shape = \"intersection\", of = [ { x = [0.0, 1.0], y = [0.0, "
                            "1.0] }, { x = [2.0, 3.0], y = [0.0, 1.0] } ] }"))
                .find("empty along x"),
            std::string::npos);
  EXPECT_NE(errorOf(scene2d("{ shape = \"difference\", of = [ { x = [0.0, 0.1], y = [0.0, "
                            "0.1] }, { shape = \"disc\", center = [0.0, 0.0], radius = 1.0 } ] }"))
                .find("holds no lattice point"),
            std::string::npos);
  // Two matters whose discs overlap: named by a particle in both.
  const std::string two =
      scene2d("{ shape = \"disc\", center = [0.0, 0.0], radius = 0.5 }") +
      "[[matter]]\nname = \"other\"\nclass = \"fluid\"\nregion = { shape = \"disc\", center = "
      "[0.6, 0.0], radius = 0.5 }\nrho = 1.0\np = 1.0\neos = { type = \"ideal-gas\", gamma = 1.4 "
      "}\n";
  EXPECT_NE(errorOf(two).find("overlaps the region of matter 'gas'"), std::string::npos)
      << errorOf(two);
}

TEST(Lattice, HexagonalHasSixNeighboursAtTheSameVolume) {
  // A box of whole periods (20 a by 10 sqrt(3) a): the lattice is exact, every distance a.
  const double dx = 0.1;
  const double a = dx * std::sqrt(2.0 / std::sqrt(3.0));
  Region box;
  box.dimension = 2;
  box.hi = {20.0 * a, 10.0 * std::sqrt(3.0) * a, 0.0};
  const Lattice<2> hex(box, dx, LatticeKind::Hexagonal);
  EXPECT_NEAR(hex.pointVolume(), dx * dx, 1e-14);
  std::vector<std::array<double, 3>> pts;
  std::array<double, 3> x{};
  std::array<long, 3> index{};
  for (long q = 0; q < hex.cells(); ++q) {
    if (hex.point(q, x, index)) pts.push_back(x);
  }
  EXPECT_NEAR(static_cast<double>(pts.size()) * hex.pointVolume(), box.hi[0] * box.hi[1], 1e-12);
  // Interior points: six neighbours within 1.2 a, all at a = dx (2/sqrt 3)^(1/2).
  for (const auto& p : pts) {
    if (p[0] < 3 * a || p[0] > 17 * a || p[1] < 3 * a || p[1] > box.hi[1] - 3 * a) continue;
    int near = 0;
    for (const auto& o : pts) {
      const double d = std::hypot(p[0] - o[0], p[1] - o[1]);
      if (d > 0.0 && d < 1.2 * a) {
        ++near;
        EXPECT_NEAR(d / a, 1.0, 1e-12);
      }
    }
    EXPECT_EQ(near, 6);
  }
}

TEST(Lattice, FaceCentredCubicHasTwelveNeighbours) {
  // A box of 20 grid steps s = dx / 2^(1/3) per axis: nearest distance a = s sqrt(2).
  const double dx = 0.1;
  const double L = 20.0 * dx / std::cbrt(2.0);
  Region box;
  box.dimension = 3;
  box.hi = {L, L, L};
  const Lattice<3> fcc(box, dx, LatticeKind::Hexagonal);
  std::vector<std::array<double, 3>> pts;
  std::array<double, 3> x{};
  std::array<long, 3> index{};
  for (long q = 0; q < fcc.cells(); ++q) {
    if (fcc.point(q, x, index)) pts.push_back(x);
  }
  EXPECT_NEAR(static_cast<double>(pts.size()) * fcc.pointVolume(), L * L * L, 1e-12);
  EXPECT_NEAR(fcc.pointVolume(), dx * dx * dx, 1e-15);
  const double a = std::pow(2.0, 1.0 / 6.0) * dx;
  for (const auto& p : pts) {
    const auto inner = [&](double c) { return c > 0.3 * L && c < 0.7 * L; };
    if (!inner(p[0]) || !inner(p[1]) || !inner(p[2])) continue;
    int near = 0;
    for (const auto& o : pts) {
      const double d = std::hypot(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
      if (d > 0.0 && d < 1.2 * a) {
        ++near;
        EXPECT_NEAR(d / a, 1.0, 1e-12);
      }
    }
    EXPECT_EQ(near, 12);
  }
}

TEST(Lattice, HexagonalSceneKeepsTheVolumeAndIsRefusedIn1D) {
  TextScene s(
      scene2d("{ x = [0.0, 1.0], y = [0.0, 0.5] }", "", "dx = 0.02\nlattice = \"hexagonal\""));
  Simulation<2> sim(s.scene, s.catalog);
  EXPECT_NEAR(totalVolume(sim), 0.5, 1e-12);
  TextScene one(
      "[run]\nt_end = 0.1\nmethod = \"sph\"\n[discretization]\ndx = 0.01\nlattice = "
      "\"hexagonal\"\n[[matter]]\nname = \"g\"\nclass = \"fluid\"\nregion = { x = "
      "[0.0, 1.0] }\nrho = 1.0\np = 1.0\neos = { type = \"ideal-gas\", gamma = 1.4 }\n");
  try {
    Simulation<1> sim1(one.scene, one.catalog);
    FAIL() << "a hexagonal lattice in 1D was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 2D or 3D"), std::string::npos) << e.what();
  }
}

TEST(InitialState, RadialVelocityAndHotSpot) {
  TextScene s(scene2d("{ x = [0.0, 1.0], y = [0.0, 1.0] }",
                      "v = { radial = -2.0, center = [0.5, 0.5] }\n"
                      "hot_spot = { energy = 0.3, radius = 0.1, center = [0.5, 0.5] }\n"));
  Simulation<2> sim(s.scene, s.catalog);
  const auto& c = sim.cloud();
  const double e0 = sim.matters()[0]->initialEnergy();
  double added = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double dx = c.x()[2 * i] - 0.5, dy = c.x()[2 * i + 1] - 0.5;
    const double r = std::hypot(dx, dy);
    EXPECT_NEAR(c.v()[2 * i], -2.0 * dx / r, 1e-14);
    EXPECT_NEAR(c.v()[2 * i + 1], -2.0 * dy / r, 1e-14);
    added += c.m[i] * (c.e()[i] - e0);
    if (r > 0.1) {
      EXPECT_EQ(c.e()[i], e0);
    }
  }
  EXPECT_NEAR(added, 0.3, 1e-12);
  EXPECT_NE(errorOf(scene2d("{ x = [0.0, 1.0], y = [0.0, 1.0] }",
                            "hot_spot = { energy = 0.3, radius = 0.001, center = [0.5, 0.5] }\n"))
                .find("holds no particle"),
            std::string::npos);
}
