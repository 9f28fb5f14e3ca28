// Thread independence (framework/base/Parallel.hpp): every particle loop owns its particle, so a
// run on 2 threads must equal the run on 1 bit for bit, for every method: the neighbour lists,
// and the whole state after a 2D run (a coarse Noh implosion on a jittered lattice, and the
// Sedov blast with density summation). Without OpenMP the two runs are trivially the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "framework/base/Parallel.hpp"
#include "tests/SourceScene.hpp"

using namespace pecm;
using pecm::test::SourceScene;

namespace {

struct ThreadCount {
  explicit ThreadCount(int n) : saved(threadCount()) { setThreadCount(n); }
  ~ThreadCount() { setThreadCount(saved); }
  int saved;
};

std::vector<double> finalState(const std::string& scene, std::vector<std::string> set,
                               int threads) {
  ThreadCount count(threads);
  SourceScene s(scene, std::move(set));
  Simulation<2> sim(s.scene, s.catalog);
  const RunSummary r = pecm::test::runWithoutOutput(sim);
  EXPECT_GT(r.steps, 10);
  return sim.cloud().state;
}

bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(Threads, NeighbourListsDoNotDependOnTheThreadCount) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(2 * 20000);
  for (double& c : x) c = u(rng);
  NeighborList<2> one, two;
  {
    ThreadCount count(1);
    one.build(x, 20000, 20000, 0.02, 0.005);
  }
  {
    ThreadCount count(2);
    two.build(x, 20000, 20000, 0.02, 0.005);
  }
  for (std::size_t i = 0; i < 20000; ++i) {
    const auto a = one.neighbors(i), b = two.neighbors(i);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "owner " << i;
  }
  EXPECT_GT(one.listedPairs(), 20000u * 5);
}

class ThreadsPerMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(ThreadsPerMethod, TwoThreadsEqualOne) {
  const std::vector<std::string> set = {std::string("run.method=\"") + GetParam() + "\"",
                                        "run.t_end=0.1", "discretization.dx=0.05",
                                        "discretization.jitter=0.2", "output.every=0.1"};
  const auto a = finalState("scenes/2d/noh.toml", set, 1);
  const auto b = finalState("scenes/2d/noh.toml", set, 2);
  EXPECT_TRUE(bitwiseEqual(a, b));
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ThreadsPerMethod,
                         ::testing::Values("sph", "rkpm", "cspm", "msph", "pecm", "pecm-consistent",
                                           "crksph"));

TEST(Threads, SummationRunEqualsOnOneAndTwoThreads) {
  const std::vector<std::string> set = {"discretization.dx=0.04", "run.t_end=0.05",
                                        "matter.gas.hot_spot.radius=0.05", "output.every=0.05"};
  EXPECT_TRUE(bitwiseEqual(finalState("scenes/2d/sedov.toml", set, 1),
                           finalState("scenes/2d/sedov.toml", set, 2)));
}
