// Standard SPH on a periodic two-state problem (Sod's states in a periodic box): mass exact,
// momentum conserved to round-off, energy drift bounded, no NaN; the heat flux conducts from hot
// to cold; and a run writes the HDF5 layout of the contract.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>

#include "framework/run/Conservation.hpp"
#include "framework/run/Simulation.hpp"
#include "physics/PhysicsBuiltins.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;

namespace {

using test::kPeriodicSod;

using SceneSetup = test::TextScene;

}  // namespace

TEST(Sph, PeriodicSodConservesMassMomentumEnergy) {
  SceneSetup s(kPeriodicSod);
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.writeOutput = false;
  const RunSummary r = sim.run(options);
  EXPECT_EQ(r.particles, 200u);  // no buffers on a periodic axis
  EXPECT_GT(r.steps, 10);
  EXPECT_EQ(r.final.mass, r.initial.mass);
  EXPECT_GT(r.momentumScale, 0.05);  // the flow has started (sum m|v| = 0.089)
  EXPECT_LT(std::abs(r.final.momentum[0] - r.initial.momentum[0]), 1e-12 * r.momentumScale);
  // Semi-discrete energy conservation is exact; SSP-RK3 at cfl 0.5 drifts by 1e-6 here.
  EXPECT_LT(std::abs(r.final.total - r.initial.total), 1e-5 * r.initial.total);
  for (std::size_t i = 0; i < sim.cloud().state.size(); ++i) {
    ASSERT_TRUE(std::isfinite(sim.cloud().state[i]));
  }
}

TEST(Sph, DensitySummationIsTheKernelSumOfTheFinalPositions) {
  SceneSetup s(kPeriodicSod,
               {"discretization.density=\"summation\"", "discretization.smoothing=\"density\""});
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.writeOutput = false;
  const RunSummary r = sim.run(options);
  EXPECT_EQ(r.final.mass, r.initial.mass);
  EXPECT_LT(std::abs(r.final.momentum[0] - r.initial.momentum[0]), 1e-12 * r.momentumScale);
  EXPECT_LT(std::abs(r.final.total - r.initial.total), 1e-5 * r.initial.total);
  // The reported density is sum_j m_j W(r_ij, h_ij) over the periodic images, self included.
  const auto& c = sim.cloud();
  const std::size_t n = c.size();
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double rho = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      for (double shift : {-1.0, 0.0, 1.0}) {
        const double dist = std::abs(c.x()[i] - c.x()[j] - shift);
        rho += c.m[j] * kernelValue<CubicSplineKernel, 1>(dist, 0.5 * (c.h[i] + c.h[j]));
      }
    }
    worst = std::max(worst, std::abs(sim.density()[i] - rho) / rho);
  }
  EXPECT_LT(worst, 1e-13);
  // The smoothing lengths follow the summed density: h_i = 1.5 m_i / rho_i (from the last step).
  EXPECT_NE(c.h[0], c.h[n / 2]);
}

TEST(Sph, HeatFluxFlowsFromHotToCold) {
  // A static temperature step in pressure equilibrium: only the heat flux changes e.
  std::string text = kPeriodicSod;
  text.replace(text.find("rho = 0.125\np = 0.1"), 19, "rho = 0.5\np = 1.0");
  SceneSetup s(text, {"boundary.x=\"wall\""});
  Simulation<1> sim(s.scene, s.catalog);
  std::vector<double> rates(sim.cloud().state.size());
  sim.rhs(0.0, sim.cloud().state.data(), rates.data());
  const auto& L = sim.cloud().layout;
  const double* de = L.e(rates.data());
  const double* x = sim.cloud().x();
  bool sawCold = false, sawHot = false;
  double sum = 0.0;
  for (std::size_t i = 0; i < sim.cloud().size(); ++i) {
    sum += sim.cloud().m[i] * de[i];
    if (std::abs(x[i] - 0.5) < 0.004) {
      if (x[i] < 0.5) {
        EXPECT_GT(de[i], 0.0) << "cold side must warm";  // e = 2.5
        sawCold = true;
      } else {
        EXPECT_LT(de[i], 0.0) << "hot side must cool";  // e = 5
        sawHot = true;
      }
    }
  }
  EXPECT_TRUE(sawCold && sawHot);
  EXPECT_NEAR(sum, 0.0, 1e-12);  // the heat flux conserves energy
}

TEST(Sph, RunWritesTheContractLayout) {
  const auto dir = std::filesystem::temp_directory_path() / "pecm_sph_run";
  std::filesystem::remove_all(dir);
  SceneSetup s(kPeriodicSod);
  Simulation<1> sim(s.scene, s.catalog);
  RunOptions options;
  options.outDir = dir;
  const RunSummary r = sim.run(options);
  ASSERT_TRUE(std::filesystem::exists(dir / "test.h5"));
  ASSERT_TRUE(std::filesystem::exists(dir / "test.xdmf"));
  hid_t f = H5Fopen((dir / "test.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* name : {"/snapshots/000000/x", "/snapshots/000002/rho", "/snapshots/000002/id",
                           "/history/total", "/matters/left", "/matters/right"}) {
    EXPECT_GT(H5Lexists(f, name, H5P_DEFAULT), 0) << name;
  }
  EXPECT_EQ(H5Lexists(f, "/snapshots/000003", H5P_DEFAULT), 0);  // t = 0, 0.025, 0.05
  hid_t d = H5Dopen2(f, "/history/total", H5P_DEFAULT);
  hid_t space = H5Dget_space(d);
  hsize_t dims[1];
  H5Sget_simple_extent_dims(space, dims, nullptr);
  EXPECT_EQ(dims[0], 3u);
  std::vector<double> total(3);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, total.data());
  EXPECT_DOUBLE_EQ(total[0], r.initial.total);
  H5Sclose(space);
  H5Dclose(d);
  // /errors: the metrics of the run as attributes, the interface gap at every output.
  ASSERT_TRUE(r.report.haveExact);
  EXPECT_GT(H5Lexists(f, "/errors/gap", H5P_DEFAULT), 0);
  hid_t errors = H5Gopen2(f, "/errors", H5P_DEFAULT);
  for (const char* name : {"L1_rho", "L1_u", "L1_p", "L1_e", "L1n_rho", "gap_max", "overheat",
                           "dE_rel", "dP_rel", "exact_solution"}) {
    EXPECT_GT(H5Aexists(errors, name), 0) << name;
  }
  double l1rho = 0.0;
  hid_t a = H5Aopen(errors, "L1_rho", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &l1rho);
  H5Aclose(a);
  EXPECT_EQ(l1rho, r.report.errors.l1[0]);
  EXPECT_GT(l1rho, 0.0);
  H5Gclose(errors);
  H5Fclose(f);
}
