// The halo of a distributed run (framework/run/HaloExchange.hpp), checked on the ranks that
// run this program (mpirun -n R test_halo): every particle within interaction range of a
// rank's particle, directly or through a periodic face, is on that rank, its own or a remote
// ghost, compared with a brute-force search over every rank's particles; at the start and
// after the particles have moved. The reverse exchange returns each ghost's value to its owner.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <vector>

#include "framework/base/Communicator.hpp"
#include "tests/SourceScene.hpp"

namespace {

using pecm::Communicator;
using pecm::Simulation;
using pecm::test::SourceScene;

// Particles of this rank in range of another rank's but missing here; the halo's size.
template <int D>
std::pair<long, std::size_t> missingNeighbours(Simulation<D>& sim, double period) {
  auto& cloud = sim.cloud();
  const std::size_t n = cloud.size();
  // Prepare a stage: the lists and the halo of the current state.
  std::vector<double> rates(cloud.state.size());
  sim.rhs(0.0, cloud.state.data(), rates.data());
  // Every rank's (id, x, h).
  std::vector<double> mine;
  for (std::size_t i = 0; i < n; ++i) {
    mine.push_back(static_cast<double>(cloud.id[i]));
    for (int d = 0; d < D; ++d) mine.push_back(cloud.x()[D * i + d]);
    mine.push_back(cloud.h[i]);
  }
  const int ranks = Communicator::world().size();
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(ranks)), offsets(counts.size(), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (std::size_t q = 1; q < counts.size(); ++q) offsets[q] = offsets[q - 1] + counts[q - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  std::set<std::int64_t> here(cloud.id.begin(), cloud.id.begin() + static_cast<std::ptrdiff_t>(n));
  const auto& remote = sim.halo().remoteIds();
  here.insert(remote.begin(), remote.end());
  constexpr double kSupport = 2.0;  // the cubic spline's, in h
  constexpr std::size_t kRow = D + 2;
  long missing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < all.size() / kRow; ++k) {
      const double* r = all.data() + kRow * k;
      double r2 = 0.0;
      for (int d = 0; d < D; ++d) {
        double dx = std::abs(cloud.x()[D * i + d] - r[1 + d]);
        if (period > 0.0 && d == D - 1) {  // periodic along the last axis: the nearest image
          dx = std::fmod(dx, period);
          dx = std::min(dx, period - dx);
        }
        r2 += dx * dx;
      }
      const double reach = kSupport * std::max(cloud.h[i], r[1 + D]);
      if (r2 < reach * reach && !here.count(static_cast<std::int64_t>(r[0]))) ++missing;
    }
  }
  return {missing, remote.size()};
}

TEST(Halo, HoldsEveryNeighbourWithWalls) {
  SourceScene s("scenes/2d/sedov.toml", {"discretization.dx=0.02", "run.t_end=0.05"});
  Simulation<2> sim(s.scene, s.catalog);
  const auto [missingAtStart, haloAtStart] = missingNeighbours(sim, 0.0);
  EXPECT_EQ(missingAtStart, 0);
  if (Communicator::world().distributed()) {
    EXPECT_GT(haloAtStart, 0u);
  }
  EXPECT_LT(haloAtStart, sim.particles());
  pecm::test::runWithoutOutput(sim);  // the blast moves the particles across the ranks' parts
  EXPECT_EQ(missingNeighbours(sim, 0.0).first, 0);
}

TEST(Halo, HoldsEveryNeighbourAcrossAPeriodicFace) {
  // Periodic along y over 0.025, ten spacings: images of images of one particle.
  SourceScene s("scenes/2d/sod-planar.toml", {"run.t_end=0.02"});
  Simulation<2> sim(s.scene, s.catalog);
  EXPECT_EQ(missingNeighbours(sim, 0.025).first, 0);
  pecm::test::runWithoutOutput(sim);
  EXPECT_EQ(missingNeighbours(sim, 0.025).first, 0);
}

// The reverse of the fill (HaloExchange::returnToOwners, the wake-up of individual time steps):
// each remote ghost's value reaches its owner, aligned with what the owner sends. Each rank
// returns id * 8 + its rank for each of its remote ghosts; every value an owner receives names
// the particle it sent there and another rank, and the counts add up over the ranks.
TEST(Halo, ReturnsEachGhostsValueToItsOwner) {
  SourceScene s("scenes/2d/sedov.toml", {"discretization.dx=0.02", "run.t_end=0.05"});
  Simulation<2> sim(s.scene, s.catalog);
  auto& cloud = sim.cloud();
  std::vector<double> rates(cloud.state.size());
  sim.rhs(0.0, cloud.state.data(), rates.data());
  const pecm::HaloExchange& halo = sim.halo();
  const std::size_t n = cloud.size();
  const int rank = Communicator::world().rank();
  std::vector<std::int64_t> values(n + halo.count(), -1);
  for (std::size_t r = 0; r < halo.count(); ++r) values[n + r] = halo.remoteIds()[r] * 8 + rank;
  std::vector<char> received;
  halo.returnToOwners(values.data(), sizeof(std::int64_t), n, received);
  const auto& sent = halo.sentIndex();
  ASSERT_EQ(received.size(), sent.size() * sizeof(std::int64_t));
  long wrong = 0;
  for (std::size_t k = 0; k < sent.size(); ++k) {
    std::int64_t v = 0;
    std::memcpy(&v, received.data() + k * sizeof(std::int64_t), sizeof v);
    if (v / 8 != cloud.id[sent[k]] || v % 8 == rank) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
  const std::int64_t returned = Communicator::world().sum(static_cast<std::int64_t>(sent.size()));
  const std::int64_t ghosts = Communicator::world().sum(static_cast<std::int64_t>(halo.count()));
  EXPECT_EQ(returned, ghosts);
  if (Communicator::world().distributed()) {
    EXPECT_GT(ghosts, 0);
  }
}

// docs/distributed.md, "The halo and the messages, a model": on a uniform lattice a rank
// receives the w = floor(E / dx) lattice planes beyond each face it shares with another rank's
// part, E = (1 + skin) 2 h = 3.75 dx at h = 1.5 dx. On two ranks RCB cuts the cube once.
TEST(Halo, IsTheModelsOnAUniformLattice) {
  const int ranks = Communicator::world().size();
  if (ranks > 2) GTEST_SKIP() << "the model's count here is for one cut (two ranks)";
  SourceScene s("scenes/3d/sedov.toml", {"discretization.dx=0.05"});
  Simulation<3> sim(s.scene, s.catalog);
  std::vector<double> rates(sim.cloud().state.size());
  sim.rhs(0.0, sim.cloud().state.data(), rates.data());
  const long halo = static_cast<long>(sim.halo().count());
  long total = halo;
  MPI_Allreduce(&halo, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  const long side = 20, w = 3;                              // 1 / 0.05 planes; floor(3.75)
  const long model = ranks == 1 ? 0 : 2 * w * side * side;  // one rank: no halo
  EXPECT_NEAR(static_cast<double>(total), static_cast<double>(model), 0.2 * model);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
