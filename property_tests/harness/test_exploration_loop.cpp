// The one exploration loop (harness/exploration_loop.h): what it records and when it ends, with a scripted
// source, policy and sink.

#include <gtest/gtest.h>

#include "omnitopo/harness/exploration_loop.h"
#include "property_tests/harness/scripted_loop.h"

using namespace omnitopo;
using namespace omnitopo::harness;
using namespace omnitopo::harness::test;

TEST(ExplorationLoop, runsUntilTheSourceEnds) {
  Frames src(5);
  Scripted policy;
  Sink sink;
  auto r = runExplorationLoop(src, policy, sink);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.value().finished);
  EXPECT_EQ(r.value().iterations, 5U);
  EXPECT_EQ(sink.sent, 5);
  ASSERT_EQ(r.value().timings.size(), 5U);
  EXPECT_EQ(r.value().timings[3].total_ms, 3.0);
  EXPECT_EQ(r.value().peak_memory.graph, 40U);
}

TEST(ExplorationLoop, theFinishingStepIsSentAndEndsTheLoop) {
  Frames src(10);
  Scripted policy;
  policy.finish_at = 3;
  Sink sink;
  auto r = runExplorationLoop(src, policy, sink);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.value().finished);
  EXPECT_EQ(r.value().iterations, 4U);
  EXPECT_EQ(sink.sent, 4);
}

TEST(ExplorationLoop, aSinkStopsItAndARejectedFrameIsNamed) {
  Frames src(10);
  Scripted policy;
  Sink sink;
  sink.stop_at = 2;
  auto r = runExplorationLoop(src, policy, sink);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().iterations, 3U);
  EXPECT_FALSE(r.value().finished);

  Frames src2(10);
  Scripted failing;
  failing.fail_at = 4;
  Sink sink2;
  auto e = runExplorationLoop(src2, failing, sink2);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().where, "frame 4: frame.T_W_B");
  EXPECT_EQ(sink2.sent, 4);
}

TEST(ExplorationLoop, aTeeSendsToBothAndStopsWhenEitherDoes) {
  Frames src(10);
  Scripted policy;
  Sink a, b;
  b.stop_at = 5;
  TeeSink tee(a, b);
  auto r = runExplorationLoop(src, policy, tee);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(a.sent, 6);
  EXPECT_EQ(b.sent, 6);
}
