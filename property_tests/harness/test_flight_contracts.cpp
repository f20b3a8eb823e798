// The report contract policy of flight builds (OMNITOPO_CONTRACTS=report): this program links the report
// policy's contract failure path (omnitopo_contract_report) in place of the abort policy the rest of the build
// uses, so a contract that fails throws, and the exploration loop turns it into an Error naming the clause.

#include <gtest/gtest.h>

#include "omnitopo/core/contract.h"
#include "omnitopo/harness/exploration_loop.h"
#include "property_tests/harness/scripted_loop.h"

using namespace omnitopo;
using namespace omnitopo::harness;
using namespace omnitopo::harness::test;

TEST(FlightContracts, aFailedContractThrowsItsClauseAndText) {
  const Result<int> bad = Error{"boom", "here"};
  try {
    (void)bad.value();
    FAIL() << "the value of an Error did not throw: the abort policy is linked, not the report policy";
  } catch (const ContractViolation& v) {
    EXPECT_EQ(v.clause(), "RESULT-1");
    EXPECT_EQ(v.kind(), ContractKind::Precondition);
    EXPECT_NE(std::string(v.what()).find("precondition RESULT-1 violated"), std::string::npos) << v.what();
  }
}

// spec: HARN-4
TEST(FlightContracts, aViolationInThePolicyIsALoopErrorNamingFrameAndClause) {
  for (int at : {0, 1, 4}) {
    Frames src(10);
    Scripted policy;
    policy.violate_at = at;
    Sink sink;
    auto r = runExplorationLoop(src, policy, sink);
    ASSERT_FALSE(r.ok()) << "violation at frame " << at;
    EXPECT_EQ(r.error().where, "frame " + std::to_string(at) + ": contract RESULT-1");
    EXPECT_NE(r.error().message.find("precondition RESULT-1 violated"), std::string::npos) << r.error().message;
    EXPECT_EQ(sink.sent, at);      // nothing of the failing frame reached the sink
    EXPECT_EQ(src.given, at + 1);  // and no frame after it was taken
  }
}
