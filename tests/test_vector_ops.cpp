// The integrator's parallel vector operations (framework/time/ParallelVectorOps.hpp) against
// SUNDIALS's serial ones on a vector of several blocks: element-wise operations bitwise equal
// (every special case of N_VLinearSum, aliased outputs, the fused linear combination against
// SUNDIALS's own fallback sequence), sums equal on 1 and 2 threads bit for bit and to the
// serial sums within round-off, maxima and minima exact.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstring>
#include <random>
#include <vector>

#include "framework/base/Parallel.hpp"
#include "framework/time/ParallelVectorOps.hpp"

using namespace pecm;

namespace {

constexpr sunindextype kLength = 3 * static_cast<sunindextype>(kBlock) + 17;

class VectorOps : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.5, 2.0);
    for (int k = 0; k < 4; ++k) {
      N_Vector s = N_VNew_Serial(kLength, context_);
      for (sunindextype i = 0; i < kLength; ++i) NV_Ith_S(s, i) = (i % 3 ? 1.0 : -1.0) * u(rng);
      serial_.push_back(s);
    }
    prototype_ = N_VNew_Serial(kLength, context_);
    installParallelVectorOps(prototype_);
    for (N_Vector s : serial_) {
      N_Vector p = N_VClone(prototype_);  // the clone carries the parallel operations
      std::memcpy(NV_DATA_S(p), NV_DATA_S(s), kLength * sizeof(double));
      parallel_.push_back(p);
    }
  }
  void TearDown() override {
    for (N_Vector v : serial_) N_VDestroy(v);
    for (N_Vector v : parallel_) N_VDestroy(v);
    N_VDestroy(prototype_);
    SUNContext_Free(&context_);
  }
  static bool same(N_Vector a, N_Vector b) {
    return std::memcmp(NV_DATA_S(a), NV_DATA_S(b), kLength * sizeof(double)) == 0;
  }
  // Runs op on the serial and on the parallel vectors (index k: vector k of each set).
  template <class Op>
  void both(Op op) {
    op(serial_);
    op(parallel_);
    for (std::size_t k = 0; k < serial_.size(); ++k) EXPECT_TRUE(same(serial_[k], parallel_[k]));
  }
  SUNContext context_ = nullptr;
  std::vector<N_Vector> serial_, parallel_;
  N_Vector prototype_ = nullptr;
};

}  // namespace

TEST_F(VectorOps, LinearSumMatchesTheSerialVectorBitForBitInEveryCase) {
  const double pairs[][2] = {{1, 1},    {1, -1},   {-1, 1},    {1, 2.5},    {2.5, 1},
                             {-1, 0.3}, {0.3, -1}, {0.7, 0.7}, {0.7, -0.7}, {0.3, 0.9}};
  for (const auto& ab : pairs) {
    SCOPED_TRACE(testing::Message() << "a = " << ab[0] << ", b = " << ab[1]);
    both([&](auto& v) { N_VLinearSum(ab[0], v[0], ab[1], v[1], v[2]); });
    both([&](auto& v) { N_VLinearSum(ab[0], v[0], ab[1], v[1], v[1]); });  // z = y
    both([&](auto& v) { N_VLinearSum(ab[0], v[2], ab[1], v[1], v[2]); });  // z = x
  }
}

TEST_F(VectorOps, ElementwiseOperationsMatchTheSerialVectorBitForBit) {
  for (double c : {1.0, -1.0, 0.37}) {
    both([&](auto& v) { N_VScale(c, v[0], v[3]); });
    both([&](auto& v) { N_VScale(c, v[3], v[3]); });
  }
  both([](auto& v) { N_VProd(v[0], v[1], v[2]); });
  both([](auto& v) { N_VDiv(v[0], v[1], v[2]); });
  both([](auto& v) { N_VAbs(v[0], v[2]); });
  both([](auto& v) { N_VInv(v[1], v[2]); });
  both([](auto& v) { N_VAddConst(v[0], 0.125, v[2]); });
  both([](auto& v) { N_VConst(3.5, v[2]); });
}

// SUNDIALS's N_VLinearCombination without a fused operation: N_VScale, then N_VLinearSum.
TEST_F(VectorOps, FusedLinearCombinationEqualsTheSerialFallbackSequence) {
  double c[] = {0.25, 1.0, -1.0, 0.6};
  for (int nvec = 1; nvec <= 4; ++nvec) {
    for (int aliased : {-1, 0, 2}) {
      if (aliased >= nvec) continue;
      SCOPED_TRACE(testing::Message() << nvec << " vectors, z = X_" << aliased);
      const int out = aliased < 0 ? 3 : aliased;
      N_VScale_Serial(c[0], serial_[0], serial_[out]);
      for (int k = 1; k < nvec; ++k)
        N_VLinearSum_Serial(c[k], serial_[k], 1.0, serial_[out], serial_[out]);
      ASSERT_EQ(N_VLinearCombination(nvec, c, parallel_.data(), parallel_[out]), 0);
      for (std::size_t k = 0; k < serial_.size(); ++k) EXPECT_TRUE(same(serial_[k], parallel_[k]));
    }
  }
}

TEST_F(VectorOps, SumsDoNotDependOnTheThreadCountAndMatchTheSerialSums) {
  N_VAbs(serial_[1], serial_[1]);
  N_VAbs(parallel_[1], parallel_[1]);
  double dot[2], wrms[2];
  for (int threads : {1, 2}) {
    const int saved = threadCount();
    setThreadCount(threads);
    dot[threads - 1] = N_VDotProd(parallel_[0], parallel_[1]);
    wrms[threads - 1] = N_VWrmsNorm(parallel_[0], parallel_[1]);
    setThreadCount(saved);
  }
  EXPECT_EQ(std::memcmp(&dot[0], &dot[1], sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&wrms[0], &wrms[1], sizeof(double)), 0);
  const double dotSerial = N_VDotProd(serial_[0], serial_[1]);
  EXPECT_NEAR(dot[0], dotSerial, 1e-13 * std::abs(dotSerial) + 1e-12);
  EXPECT_NEAR(wrms[0], N_VWrmsNorm(serial_[0], serial_[1]), 1e-14 * wrms[0]);
  EXPECT_EQ(N_VMaxNorm(parallel_[0]), N_VMaxNorm(serial_[0]));
  EXPECT_EQ(N_VMin(parallel_[0]), N_VMin(serial_[0]));
  EXPECT_LT(N_VMin(parallel_[0]), -0.5);
}
