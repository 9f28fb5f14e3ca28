#pragma once
// Test helper: every field of two snapshots equal bit for bit (restarts, recorded scenes).
#include <gtest/gtest.h>

#include <string>

#include "framework/io/Hdf5Reader.hpp"

namespace pecm::test {

inline void expectSameFields(const io::SnapshotData& a, const io::SnapshotData& b,
                             const std::string& what) {
  EXPECT_EQ(a.time, b.time) << what;
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.x, b.x) << what << ": x";
  EXPECT_EQ(a.v, b.v) << what << ": v";
  EXPECT_EQ(a.rho, b.rho) << what << ": rho";
  EXPECT_EQ(a.e, b.e) << what << ": e";
  EXPECT_EQ(a.p, b.p) << what << ": p";
  EXPECT_EQ(a.h, b.h) << what << ": h";
  EXPECT_EQ(a.id, b.id) << what << ": id";
  EXPECT_EQ(a.matter, b.matter) << what << ": matter";
}

}  // namespace pecm::test
