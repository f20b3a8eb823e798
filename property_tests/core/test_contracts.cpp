// The contract macros themselves (GSL-style death tests) and Result's access contract.

#include <gtest/gtest.h>

#include "omnitopo/core/contract.h"
#include "omnitopo/core/descriptor.h"
#include "omnitopo/core/result.h"

using namespace omnitopo;

#ifndef OMNITOPO_CONTRACTS_REPORT
// spec: RESULT-1
TEST(ContractsDeathTest, valueOfAnErrorAborts) {
  const Result<int> r = Error{"boom", "here"};
  EXPECT_DEATH((void)r.value(), "precondition RESULT-1 violated");
}

// spec: DESC-1
TEST(ContractsDeathTest, outOfRangeSectorAborts) {
  const Descriptor D = Descriptor::fromRanges({1.0f, 2.0f}, 5.0f).value();
  EXPECT_DEATH((void)D[2], "precondition DESC-1 violated");
}
#endif

// spec: RESULT-1
TEST(Contracts, resultHoldsValueOrError) {
  const Result<int> ok = 3;
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.value(), 3);
  const Result<int> bad = Error{"boom", "here"};
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().describe(), "here: boom");
}
