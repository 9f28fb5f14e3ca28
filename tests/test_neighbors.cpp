// Neighbour lists from the cell list against brute force on random clouds in 1D, 2D and 3D,
// before and after particles move within and beyond the Verlet skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "framework/neighbors/NeighborList.hpp"

using namespace pecm;

namespace {

template <int D>
std::set<std::pair<int, int>> bruteForce(const std::vector<double>& x, std::size_t n, double r) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += std::pow(x[D * i + d] - x[D * j + d], 2);
      if (r2 < r * r) pairs.insert({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  return pairs;
}

template <int D>
std::set<std::pair<int, int>> fromList(const NeighborList<D>& list, const std::vector<double>& x,
                                       std::size_t n, double r) {
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < n; ++i) {
    for (Index j : list.neighbors(i)) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += std::pow(x[D * i + d] - x[D * j + d], 2);
      if (r2 < r * r) pairs.insert({static_cast<int>(i), j});
    }
  }
  return pairs;
}

template <int D>
void checkCloud() {
  std::mt19937 rng(42 + D);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = D == 1 ? 300 : (D == 2 ? 600 : 1200);
  const double range = D == 1 ? 0.02 : (D == 2 ? 0.08 : 0.15);
  const double skin = 0.25 * range;
  std::vector<double> x(D * n);
  for (auto& xi : x) xi = u(rng);
  // A far-away particle must not blow up the grid.
  x[0] = 1e6;
  NeighborList<D> list;
  list.build(x, n, n, range, skin);
  const auto exact = bruteForce<D>(x, n, range);
  EXPECT_GT(exact.size(), n);
  EXPECT_EQ(fromList(list, x, n, range), exact);

  // Move every particle by less than skin / 2: no rebuild needed, lists still complete.
  std::uniform_real_distribution<double> small(-0.45 * skin / std::sqrt(D),
                                               0.45 * skin / std::sqrt(D));
  for (auto& xi : x) xi += small(rng);
  EXPECT_FALSE(list.needsRebuild(x, n, range));
  EXPECT_EQ(fromList(list, x, n, range), bruteForce<D>(x, n, range));

  // Move one particle beyond the skin: a rebuild is due and restores the exact lists.
  x[D * 5] += 1.0 * skin;
  EXPECT_TRUE(list.needsRebuild(x, n, range));
  list.build(x, n, n, range, skin);
  EXPECT_EQ(fromList(list, x, n, range), bruteForce<D>(x, n, range));
  // A range grown within the skin (smoothing lengths that grew) keeps the lists complete; one
  // grown beyond it needs a rebuild.
  EXPECT_FALSE(list.needsRebuild(x, n, 1.2 * range));
  EXPECT_EQ(fromList(list, x, n, 1.2 * range), bruteForce<D>(x, n, 1.2 * range));
  EXPECT_TRUE(list.needsRebuild(x, n, 1.3 * range));
  // Growth and motion together: complete while range' + 2 d_max <= range + skin.
  const double room = 0.5 * (range + skin - 1.1 * range);
  std::uniform_real_distribution<double> within(-0.95 * room / std::sqrt(D),
                                                0.95 * room / std::sqrt(D));
  for (auto& xi : x) xi += within(rng);
  EXPECT_FALSE(list.needsRebuild(x, n, 1.1 * range));
  EXPECT_EQ(fromList(list, x, n, 1.1 * range), bruteForce<D>(x, n, 1.1 * range));
  x[D * 7] += 2.0 * room;
  EXPECT_TRUE(list.needsRebuild(x, n, 1.1 * range));
}

}  // namespace

TEST(NeighborList, MatchesBruteForce1D) {
  checkCloud<1>();
}
TEST(NeighborList, MatchesBruteForce2D) {
  checkCloud<2>();
}
TEST(NeighborList, MatchesBruteForce3D) {
  checkCloud<3>();
}

TEST(NeighborList, GhostsAreNeighborsButNotOwners) {
  std::vector<double> x{0.0, 0.5, 1.0, -0.4};  // 3 owners and 1 ghost
  NeighborList<1> list;
  list.build(x, 3, 4, 0.6, 0.0);
  ASSERT_EQ(list.ownerCount(), 3u);
  EXPECT_EQ(std::vector<Index>(list.neighbors(0).begin(), list.neighbors(0).end()),
            (std::vector<Index>{1, 3}));
  EXPECT_EQ(list.neighbors(2).size(), 1u);
}

// Per-point radii (a density jump): pairs interact when closer than max(R_i, R_j). The lists
// stay complete while R_k + d_k + d_max <= E_k for every k, so points that have not moved let
// the others move by their whole skin, not half of it; a point that moves by as much is caught.
TEST(NeighborList, PointsAtRestLetTheOthersUseTheirWholeSkin) {
  constexpr std::size_t n = 400;
  const double skin = 0.25;  // relative
  std::vector<double> x(n), radius(n);
  for (std::size_t i = 0; i < n; ++i) {
    // 300 points at spacing 0.01 (radius 0.02), then 100 at 0.08 (radius 0.16).
    x[i] = i < 300 ? 0.01 * static_cast<double>(i) : 3.0 + 0.08 * static_cast<double>(i - 300);
    radius[i] = i < 300 ? 0.02 : 0.16;
  }
  auto exact = [&](const std::vector<double>& y) {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) {
        if (i != j && std::abs(y[i] - y[j]) < std::max(radius[i], radius[j])) {
          pairs.insert({static_cast<int>(i), static_cast<int>(j)});
        }
      }
    }
    return pairs;
  };
  auto listed = [&](const NeighborList<1>& list, const std::vector<double>& y) {
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < n; ++i) {
      for (Index j : list.neighbors(i)) {
        if (std::abs(y[i] - y[static_cast<std::size_t>(j)]) <
            std::max(radius[i], radius[static_cast<std::size_t>(j)])) {
          pairs.insert({static_cast<int>(i), j});
        }
      }
    }
    return pairs;
  };
  NeighborList<1> list;
  list.build(x, n, radius, skin);
  // The small points' skin is 0.005. The large ones move by 0.004 (left and right alternately,
  // so that pairs among them close by 0.008): more than half the small skin, within the whole.
  std::vector<double> y = x;
  for (std::size_t i = 300; i < n; ++i) y[i] += (i % 2 == 0 ? 0.004 : -0.004);
  EXPECT_FALSE(list.needsRebuild(y, n, radius));
  EXPECT_EQ(listed(list, y), exact(y));
  // Beyond the small points' skin (0.006 > 0.005: a small point's pair with a large one may
  // have closed by that much) is caught.
  for (std::size_t i = 300; i < n; ++i) y[i] = x[i] + (i % 2 == 0 ? 0.006 : -0.006);
  EXPECT_TRUE(list.needsRebuild(y, n, radius));
  // A small point that moves by 0.003 next to the large ones' 0.004: 0.02 + 0.003 + 0.004 > 0.025.
  y = x;
  for (std::size_t i = 300; i < n; ++i) y[i] += 0.004;
  y[299] += 0.003;
  EXPECT_TRUE(list.needsRebuild(y, n, radius));
  // A reserve for growth: radii that may grow by 20 % leave no room for 0.004 (0.024 + 0.004 >
  // 0.025).
  y = x;
  for (std::size_t i = 300; i < n; ++i) y[i] += 0.004;
  EXPECT_FALSE(list.needsRebuild(y, n, radius, 0.0));
  EXPECT_TRUE(list.needsRebuild(y, n, radius, 0.2));
}

// Radii that differ by up to 12x (a hot core whose h grew, as in 3D Sedov): the cells are sized
// by the typical radius, the few wide points add themselves to the lists of the owners they
// reach beyond those owners' windows. The lists must be exactly the brute-force lists
// (r < max(E_i, E_j), ghosts included as neighbours), sorted, without duplicates.
template <int D>
void checkWideRadii() {
  std::mt19937 rng(7 + D);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t nOwners = D == 1 ? 400 : (D == 2 ? 1500 : 3000), nAll = nOwners + 60;
  const double base = D == 1 ? 0.01 : (D == 2 ? 0.05 : 0.1);
  std::vector<double> x(D * nAll), radius(nAll);
  for (auto& xi : x) xi = u(rng);
  for (std::size_t k = 0; k < nAll; ++k) {
    radius[k] = base * (1.0 + 0.3 * u(rng));
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += std::pow(x[D * k + d] - 0.5, 2);
    if (r2 < 0.01) radius[k] = base * (4.0 + 8.0 * u(rng));  // the hot core, ghosts too
  }
  const double skin = 0.2;
  NeighborList<D> list;
  list.build(x, nOwners, radius, skin);
  std::size_t pairs = 0, fromAfar = 0;  // pairs farther than 3 of the owner's own E_i
  for (std::size_t i = 0; i < nOwners; ++i) {
    std::vector<Index> exact;
    for (std::size_t j = 0; j < nAll; ++j) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += std::pow(x[D * i + d] - x[D * j + d], 2);
      const double e = (1.0 + skin) * std::max(radius[i], radius[j]);
      if (j != i && r2 < e * e) exact.push_back(static_cast<Index>(j));
      if (j != i && r2 < e * e && r2 > std::pow(3.0 * (1.0 + skin) * radius[i], 2)) ++fromAfar;
    }
    const auto got = list.neighbors(i);
    ASSERT_EQ(std::vector<Index>(got.begin(), got.end()), exact) << "owner " << i;
    pairs += exact.size();
  }
  EXPECT_GT(pairs, 10 * nOwners);
  EXPECT_GT(fromAfar, nOwners / 20);

  // Gathered on demand (individual time steps): a third of the owners in reverse order, with
  // repeats, then one, then the rest; each list is the full build's, and only the asked ones
  // are gathered.
  NeighborList<D> onDemand;
  onDemand.setOnDemand(true);
  onDemand.build(x, nOwners, radius, skin);
  EXPECT_EQ(onDemand.listedPairs(), 0u);
  std::vector<Index> some;
  for (std::size_t i = nOwners; i-- > 0;) {
    if (i % 3 == 1) some.push_back(static_cast<Index>(i));
  }
  some.push_back(some.front());
  onDemand.gather(some);
  const Index single = 3;
  onDemand.gather({&single, 1});
  std::size_t gathered = 0;
  for (std::size_t i = 0; i < nOwners; ++i) {
    ASSERT_EQ(onDemand.gathered(i), i % 3 == 1 || i == 3) << "owner " << i;
    gathered += onDemand.gathered(i) ? 1 : 0;
  }
  EXPECT_EQ(onDemand.gatheredLists(), static_cast<long>(gathered));
  onDemand.gatherAll();
  EXPECT_EQ(onDemand.gatheredLists(), static_cast<long>(nOwners));
  EXPECT_EQ(onDemand.listedPairs(), list.listedPairs());
  for (std::size_t i = 0; i < nOwners; ++i) {
    const auto a = onDemand.neighbors(i), b = list.neighbors(i);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "owner " << i;
  }
}

TEST(NeighborList, WidePointsReachOwnersBeyondTheirCells1D) {
  checkWideRadii<1>();
}
TEST(NeighborList, WidePointsReachOwnersBeyondTheirCells2D) {
  checkWideRadii<2>();
}
TEST(NeighborList, WidePointsReachOwnersBeyondTheirCells3D) {
  checkWideRadii<3>();
}
