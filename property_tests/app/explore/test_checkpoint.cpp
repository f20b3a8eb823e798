// Checkpoint and resume of an exploration run (spec/checkpoint.md): random interruptions on generated worlds end
// with the uninterrupted run's graph and report; damaged, cut or foreign checkpoints are refused by name.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "omnitopo/app/bench/method_run.h"
#include "omnitopo/app/explore/checkpoint_file.h"
#include "omnitopo/app/explore/run_report.h"

using namespace omnitopo;

namespace {

using Bytes = std::vector<std::uint8_t>;

// Small generated worlds and short runs: the interruptions test seconds of flight, not whole explorations.
struct Case {
  std::string world;
  double max_sim_time_s;
};
const Case kMaze{"gen:maze:seed=3,cells_x=3,cells_y=3,cell=2", 25.0};
const Case kRooms{"gen:rooms:seed=5,length=10,room_depth=2.5,room_width=3", 25.0};

explore::RunConfig configOf(const Case& c, std::uint64_t seed = 1,
                            planner::LocalMotion motion = planner::LocalMotion::Optimised) {
  explore::RunConfig rc = explore::defaultRunConfig();
  rc.explorer.local_motion = motion;
  rc.sim.max_sim_time_s = c.max_sim_time_s;
  rc.setSeed(seed);
  return rc;
}

struct Flown {
  explore::RunRecord rec;
  nlohmann::json report;  // without the wall-clock timings
  TopoGraph graph;
};

// One flight of the explorer in case c; with checkpoints when ckpt is given.
Result<Flown> fly(const Case& c, const explore::RunConfig& rc, const explore::Checkpointing* ckpt = nullptr) {
  auto scored = bench::buildScoredWorld(bench::WorldSpec{c.world}, rc.sensor.seed, rc);
  if (!scored.ok()) return scored.error();
  auto flight = bench::flyTopo(*scored.value(), rc, {}, ckpt);
  if (!flight.ok()) return flight.error();
  nlohmann::json report =
      explore::topoReport(scored.value()->world.name, rc.sensor.seed, flight.value().record, *flight.value().explorer);
  report.erase("timing_ms");
  return Flown{flight.value().record, report, flight.value().explorer->graph()};
}

// A checkpoint after every frame, keeping the payloads of the frames asked for (by their 1-based count).
explore::Checkpointing keepAt(std::set<std::size_t> frames, std::map<std::size_t, Bytes>& kept,
                              std::size_t stop_after = 0) {
  explore::Checkpointing ckpt;
  ckpt.every_s = 1e-3;  // below the sensor period: one checkpoint between every two frames
  ckpt.save = [frames, &kept, stop_after, n = std::size_t{0}](const Bytes& payload, double) mutable {
    ++n;
    if (frames.count(n)) kept[n] = payload;
    return n != stop_after;
  };
  return ckpt;
}

explore::Checkpointing resumeFrom(const Bytes& payload) {
  explore::Checkpointing ckpt;
  ckpt.resume = payload;
  return ckpt;
}

void expectSameRun(const Flown& a, const Flown& b, const std::string& what) {
  EXPECT_EQ(a.report, b.report) << what << "\nuninterrupted: " << a.report.dump() << "\nresumed: " << b.report.dump();
  EXPECT_TRUE(a.graph == b.graph) << what << ": the graphs differ";
  EXPECT_EQ(a.graph.idCount(), b.graph.idCount()) << what;
  EXPECT_EQ(a.rec.flown.size(), b.rec.flown.size()) << what;
  EXPECT_TRUE(a.rec.flown == b.rec.flown) << what << ": the flown paths differ";
  ASSERT_EQ(a.rec.progress.size(), b.rec.progress.size()) << what;
  for (std::size_t k = 0; k < a.rec.progress.size(); ++k) {
    EXPECT_EQ(a.rec.progress[k].coverage, b.rec.progress[k].coverage) << what << " row " << k;
    EXPECT_EQ(a.rec.progress[k].path_length_m, b.rec.progress[k].path_length_m) << what << " row " << k;
    EXPECT_EQ(a.rec.progress[k].frontiers, b.rec.progress[k].frontiers) << what << " row " << k;
  }
}

// Interruptions at random frames of one case, each resumed to the end and compared with the uninterrupted run.
void interruptAndResume(const Case& c, std::uint64_t seed, std::size_t count,
                        planner::LocalMotion motion = planner::LocalMotion::Optimised) {
  const explore::RunConfig rc = configOf(c, 1, motion);
  auto plain = fly(c, rc);
  ASSERT_TRUE(plain.ok()) << plain.error().describe();
  const std::size_t frames = plain.value().rec.iterations;
  ASSERT_GT(frames, 20u) << c.world;
  std::mt19937_64 rng(seed);
  std::set<std::size_t> at;
  while (at.size() < count) at.insert(1 + rng() % (frames - 1));
  // Taking a checkpoint between every two frames does not change the run.
  std::map<std::size_t, Bytes> none;
  const explore::Checkpointing every = keepAt({}, none);
  auto checkpointed = fly(c, rc, &every);
  ASSERT_TRUE(checkpointed.ok()) << checkpointed.error().describe();
  expectSameRun(plain.value(), checkpointed.value(), c.world + ": a run that takes checkpoints");
  std::size_t lost = 0, smallest = ~std::size_t{0}, largest = 0;
  for (const std::size_t frame : at) {
    // The run stops after this frame's checkpoint, as a crash would; a fresh process resumes from the bytes.
    std::map<std::size_t, Bytes> kept;
    const explore::Checkpointing stop = keepAt({frame}, kept, frame);
    auto interrupted = fly(c, rc, &stop);
    ASSERT_TRUE(interrupted.ok()) << interrupted.error().describe();
    ASSERT_TRUE(interrupted.value().rec.interrupted);
    ASSERT_EQ(interrupted.value().rec.iterations, frame);
    const Bytes& payload = kept.at(frame);
    smallest = std::min(smallest, payload.size());
    largest = std::max(largest, payload.size());
    const explore::Checkpointing resume = resumeFrom(payload);
    auto resumed = fly(c, rc, &resume);
    ASSERT_TRUE(resumed.ok()) << resumed.error().describe();
    expectSameRun(plain.value(), resumed.value(), c.world + " resumed after frame " + std::to_string(frame));
    // A node lost: one the uninterrupted run ends with that the resumed run does not hold.
    for (NodeId id : plain.value().graph.nodeIds())
      if (!resumed.value().graph.find(id)) ++lost;
  }
  std::printf("%s: %zu frames (%s), %zu interruptions resumed, %zu nodes lost, %zu-%zu bytes of state\n",
              c.world.c_str(), frames, plain.value().report["finished"].get<bool>() ? "finished" : "timed out", count,
              lost, smallest, largest);
  EXPECT_EQ(lost, 0u);
}

// A valid checkpoint file of a short maze run.
Bytes someCheckpointFile() {
  static const Bytes file = [] {
    std::map<std::size_t, Bytes> kept;
    const explore::Checkpointing ckpt = keepAt({15}, kept, 15);
    auto flown = fly(kMaze, configOf(kMaze), &ckpt);
    EXPECT_TRUE(flown.ok() && flown.value().rec.interrupted);
    return explore::encodeCheckpoint(kept.at(15));
  }();
  return file;
}

std::string decodeError(const Bytes& file) {
  auto payload = explore::decodeCheckpoint(file);
  return payload.ok() ? std::string("accepted") : payload.error().describe();
}

void setVersion(Bytes& file, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) file[8 + k] = static_cast<std::uint8_t>(v >> (8 * k));
  const std::uint32_t crc = crc32(file.data(), file.size() - 4);
  for (int k = 0; k < 4; ++k) file[file.size() - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
}

}  // namespace

// spec: CKPT-3
TEST(Checkpoint, twentyRandomInterruptionsLoseNothingAndEndAsTheUninterruptedRun) {
  interruptAndResume(kMaze, 11, 10);
  interruptAndResume(kRooms, 12, 10);
}

// spec: CKPT-3
TEST(Checkpoint, theFollowerMotionResumesExactlyToo) {
  interruptAndResume(kMaze, 13, 5, planner::LocalMotion::Follower);
}

// spec: CKPT-1
TEST(Checkpoint, aTruncatedFileNamesTheByteItEndsAt) {
  const Bytes file = someCheckpointFile();
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = trial == 0 ? 0 : rng() % file.size();
    const std::string e = decodeError(Bytes(file.begin(), file.begin() + static_cast<long>(n)));
    EXPECT_NE(e.find("truncated at byte " + std::to_string(n)), std::string::npos) << n << ": " << e;
  }
}

// spec: CKPT-1
TEST(Checkpoint, aFlippedBitAnywhereIsRefusedByName) {
  const Bytes file = someCheckpointFile();
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 300; ++trial) {
    Bytes bad = file;
    const std::size_t at = trial < 24 ? static_cast<std::size_t>(trial) : rng() % file.size();
    bad[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    const std::string e = decodeError(bad);
    const char* expected = at < 8    ? "not an omnitopo checkpoint"
                           : at < 12 ? "format version"
                           : at < 20 ? ""  // the length: cut short or bytes left over, see below
                                     : "checksum mismatch";
    EXPECT_NE(e.find(expected), std::string::npos) << "bit flip in byte " << at << ": " << e;
    if (at >= 12 && at < 20) {
      EXPECT_TRUE(e.find("truncated at byte") != std::string::npos ||
                  e.find("follow the checksum") != std::string::npos)
          << "bit flip in byte " << at << ": " << e;
    }
  }
}

// spec: CKPT-1
TEST(Checkpoint, anotherFormatVersionIsRefusedWithBothVersions) {
  Bytes file = someCheckpointFile();
  const std::uint32_t other = explore::kCheckpointVersion + 1;
  setVersion(file, other);
  EXPECT_NE(decodeError(file).find("format version " + std::to_string(other) + ", this build reads version " +
                                   std::to_string(explore::kCheckpointVersion)),
            std::string::npos)
      << decodeError(file);
  setVersion(file, explore::kCheckpointVersion);
  EXPECT_EQ(decodeError(file), "accepted");
}

// spec: CKPT-1
TEST(Checkpoint, aStateCutShortOrInconsistentIsRefusedNotFlown) {
  auto payload = explore::decodeCheckpoint(someCheckpointFile());
  ASSERT_TRUE(payload.ok());
  const Bytes& p = payload.value();
  // Cut short inside the state, behind a valid header and checksum.
  for (const std::size_t n : {p.size() / 4, p.size() / 2, p.size() - 1}) {
    const explore::Checkpointing resume = resumeFrom(Bytes(p.begin(), p.begin() + static_cast<long>(n)));
    auto r = fly(kMaze, configOf(kMaze), &resume);
    ASSERT_FALSE(r.ok()) << n;
    EXPECT_NE(r.error().describe().find("truncated at byte " + std::to_string(n)), std::string::npos)
        << r.error().describe();
  }
  // Trailing bytes.
  Bytes longer = p;
  longer.push_back(0);
  const explore::Checkpointing resume = resumeFrom(longer);
  auto r = fly(kMaze, configOf(kMaze), &resume);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().describe().find("1 bytes follow the state"), std::string::npos) << r.error().describe();
}

// spec: CKPT-4
TEST(Checkpoint, anotherWorldOrConfigIsRefusedByName) {
  auto payload = explore::decodeCheckpoint(someCheckpointFile());
  ASSERT_TRUE(payload.ok());
  const explore::Checkpointing resume = resumeFrom(payload.value());
  auto other_seed = fly(kMaze, configOf(kMaze, 2), &resume);
  ASSERT_FALSE(other_seed.ok());
  EXPECT_NE(other_seed.error().describe().find("checkpoint config: written with another run config: line"),
            std::string::npos)
      << other_seed.error().describe();
  auto other_world = fly(kRooms, configOf(kMaze), &resume);
  ASSERT_FALSE(other_world.ok());
  EXPECT_NE(other_world.error().describe().find("checkpoint world: written for world 'gen:maze"), std::string::npos)
      << other_world.error().describe();
  Case same_name_other_cells = kMaze;
  same_name_other_cells.world = "gen:maze:seed=4,cells_x=3,cells_y=3,cell=2";
  auto other_cells = fly(same_name_other_cells, configOf(kMaze), &resume);
  ASSERT_FALSE(other_cells.ok());
  EXPECT_NE(other_cells.error().describe().find("checkpoint world"), std::string::npos)
      << other_cells.error().describe();
}

// spec: CKPT-2
TEST(Checkpoint, aFailedWriteLeavesTheLastGoodCheckpoint) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("omnitopo_ckpt_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "run.ckpt").string();
  const Bytes good = {1, 2, 3, 4, 5};
  ASSERT_TRUE(explore::writeCheckpointFile(path, good).ok());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  // A crash mid-write leaves a partial temporary file: the checkpoint read is the last good one.
  { std::ofstream(path + ".tmp", std::ios::binary) << "OMNICKPT\x01\x00"; }
  auto read = explore::readCheckpointFile(path);
  ASSERT_TRUE(read.ok()) << read.error().describe();
  EXPECT_EQ(read.value(), good);
  // A write that cannot complete (the temporary path is taken by a folder) fails by name and keeps the old file.
  std::filesystem::remove(path + ".tmp");
  std::filesystem::create_directories(path + ".tmp");
  const Status failed = explore::writeCheckpointFile(path, Bytes(1000, 7));
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().describe().find(path + ".tmp"), std::string::npos) << failed.error().describe();
  read = explore::readCheckpointFile(path);
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read.value(), good);
  // A later good write replaces it.
  std::filesystem::remove(path + ".tmp");
  const Bytes newer(300, 9);
  ASSERT_TRUE(explore::writeCheckpointFile(path, newer).ok());
  EXPECT_EQ(explore::readCheckpointFile(path).value(), newer);
  std::filesystem::remove_all(dir);
}
