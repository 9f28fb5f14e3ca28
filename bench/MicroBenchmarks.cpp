// Microbenchmarks (Google Benchmark; `make bench-micro`): the neighbour-list build and one
// right-hand-side evaluation of every method in 1D, 2D and 3D, on a periodic lattice holding a
// planar Sod state (rho 1 | 0.125, p 1 | 0.1), reported per particle and per listed
// particle-neighbour pair (counters time_per_particle, time_per_pair, in seconds with SI prefixes;
// docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "framework/neighbors/NeighborList.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"

using namespace pecm;

namespace {

// Particles per axis: 1D 10000, 2D 100^2, 3D 22^3 (about 1e4 in each).
constexpr int kPerAxis[4] = {0, 10000, 100, 22};

std::string sceneText(int D, const std::string& method) {
  const char* axes[3] = {"x", "y", "z"};
  std::string region, boundary;
  auto box = [&](double lo, double hi) {
    std::string r = "{ x = [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    for (int a = 1; a < D; ++a) r += std::string(", ") + axes[a] + " = [0.0, 1.0]";
    return r + " }";
  };
  for (int a = 0; a < D; ++a) boundary += std::string(axes[a]) + " = \"periodic\"\n";
  return "[run]\nt_end = 0.1\nmethod = \"" + method + "\"\ndimension = " + std::to_string(D) +
         "\n[discretization]\ndx = " + std::to_string(1.0 / kPerAxis[D]) +
         "\nh_over_dx = 1.5\n[boundary]\n" + boundary +
         "[[matter]]\nname = \"left\"\nclass = \"fluid\"\nregion = " + box(0.0, 0.5) +
         "\nrho = 1.0\np = 1.0\neos = { type = \"ideal-gas\", gamma = 1.4 }\n"
         "[[matter]]\nname = \"right\"\nclass = \"fluid\"\nregion = " +
         box(0.5, 1.0) + "\nrho = 0.125\np = 0.1\neos = { type = \"ideal-gas\", gamma = 1.4 }\n";
}

template <int D>
void rightHandSide(benchmark::State& state, const char* method) {
  Catalog catalog;
  registerBuiltins(catalog);
  const Scene scene = Scene::parse(SceneDocument::fromString(sceneText(D, method), "bench.toml"));
  Simulation<D> sim(scene, catalog);
  std::vector<double> y = sim.cloud().state, ydot(y.size());
  sim.rhs(0.0, y.data(), ydot.data());  // builds the neighbour lists
  for (auto _ : state) {
    sim.rhs(0.0, y.data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
  }
  const double n = static_cast<double>(sim.cloud().size());
  const double pairs = static_cast<double>(sim.neighbors().listedPairs());
  state.counters["particles"] = n;
  state.counters["pairs_per_particle"] = pairs / n;
  state.counters["time_per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["time_per_pair"] = benchmark::Counter(
      pairs, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <int D>
void neighborBuild(benchmark::State& state) {
  const int perAxis = kPerAxis[D];
  std::size_t n = 1;
  for (int a = 0; a < D; ++a) n *= static_cast<std::size_t>(perAxis);
  const double dx = 1.0 / perAxis;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
  std::vector<double> x(D * n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int a = 0; a < D; ++a) {
      x[D * i + a] = (static_cast<double>(rest % perAxis) + 0.5) * dx + jitter(rng);
      rest /= perAxis;
    }
  }
  NeighborList<D> list;
  const double range = 2.0 * 1.5 * dx;  // cubic spline support at h = 1.5 dx
  for (auto _ : state) {
    list.build(x, n, n, range, 0.25 * range);
    benchmark::DoNotOptimize(list.flat().data());
  }
  const double pairs = static_cast<double>(list.flat().size());
  state.counters["pairs_per_particle"] = pairs / static_cast<double>(n);
  state.counters["time_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("neighborBuild/1d", neighborBuild<1>)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("neighborBuild/2d", neighborBuild<2>)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("neighborBuild/3d", neighborBuild<3>)->Unit(benchmark::kMicrosecond);
  for (const char* method : {"sph", "rkpm", "cspm", "msph", "pecm", "crksph"}) {
    const std::string m = method;
    benchmark::RegisterBenchmark(("rhs/" + m + "/1d").c_str(), rightHandSide<1>, method)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("rhs/" + m + "/2d").c_str(), rightHandSide<2>, method)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("rhs/" + m + "/3d").c_str(), rightHandSide<3>, method)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
