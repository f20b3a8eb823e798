// Tests of sim/world_generator.h (SIM-9): determinism by seed, parameters as given, every place reachable by the
// body, doorways of their width, and errors that name the bad key.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "omnitopo/sim/coverage.h"
#include "omnitopo/sim/world_generator.h"
#include "omnitopo/sim/world_source.h"

namespace omnitopo::sim {
namespace {

bool sameBoxes(const World& a, const World& b) {
  if (a.boxes.size() != b.boxes.size() || a.cylinders.size() != b.cylinders.size()) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i)
    if (a.boxes[i].min != b.boxes[i].min || a.boxes[i].max != b.boxes[i].max) return false;
  for (std::size_t i = 0; i < a.cylinders.size(); ++i)
    if (a.cylinders[i].center != b.cylinders[i].center || a.cylinders[i].radius != b.cylinders[i].radius) return false;
  return a.bounds.min == b.bounds.min && a.bounds.max == b.bounds.max && a.start == b.start;
}

std::string nameOf(std::size_t kind) { return "gen:" + generatedKindNames()[kind]; }

// spec: SIM-9
RC_GTEST_PROP(SimWorldGenerator, sameNameAndSeedGiveTheSameValidWorld, (std::uint64_t seed)) {
  for (std::size_t k = 0; k < generatedKindNames().size(); ++k) {
    const Result<GeneratedWorld> made = generateWorld(nameOf(k), seed);
    if (!made.ok()) RC_FAIL(made.error().describe());
    const GeneratedWorld& a = made.value();
    const GeneratedWorld b = generateWorld(nameOf(k), seed).value();
    RC_ASSERT(sameBoxes(a.world, b.world));
    RC_ASSERT(a.world.name == nameOf(k) + ":seed=" + std::to_string(seed));
    RC_ASSERT(a.world.validate().ok());
    RC_ASSERT(checkStartClear(a.world, 0.15).ok());
    RC_ASSERT(!sameBoxes(a.world, generateWorld(nameOf(k), seed + 1).value().world));
    // The seed in the name wins over the run's.
    RC_ASSERT(sameBoxes(a.world, generateWorld(nameOf(k) + ":seed=" + std::to_string(seed), seed + 7).value().world));
  }
}

// spec: SIM-9
RC_GTEST_PROP(SimWorldGenerator, aGivenParameterIsUsedAndLeavesTheOthersAsDrawn, ()) {
  const auto k = *rc::gen::inRange<std::size_t>(0, generatedKindNames().size());
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
  const auto& params = generatorParams(static_cast<GeneratedKind>(k));
  const GeneratorParam& p = params[*rc::gen::inRange<std::size_t>(0, params.size())];
  const double v = p.integer
                       ? static_cast<double>(*rc::gen::inRange<int>(static_cast<int>(p.lo), static_cast<int>(p.hi) + 1))
                       : p.lo + (p.hi - p.lo) * *rc::gen::inRange(0, 1000) / 1000.0;
  const GeneratedWorld drawn = generateWorld(nameOf(k), seed).value();
  char text[64];
  std::snprintf(text, sizeof text, ":%s=%.17g", p.name, v);
  const Result<GeneratedWorld> given = generateWorld(nameOf(k) + text, seed);
  if (!given.ok()) {
    // Values that do not fit together are refused, naming a parameter of the kind.
    RC_ASSERT(std::any_of(params.begin(), params.end(), [&](const GeneratorParam& q) {
      return given.error().where.find(std::string(": ") + q.name) != std::string::npos;
    }));
    RC_DISCARD("the value does not fit the others");
  }
  for (const GeneratorParam& q : params)
    RC_ASSERT(given.value().params.at(q.name) == (q.name == p.name ? v : drawn.params.at(q.name)));
  // Giving every parameter its drawn value changes nothing.
  std::string all = nameOf(k) + ":seed=" + std::to_string(seed);
  for (const GeneratorParam& q : params) {
    std::snprintf(text, sizeof text, ",%s=%.17g", q.name, drawn.params.at(q.name));
    all += text;
  }
  RC_ASSERT(sameBoxes(generateWorld(all, 0).value().world, drawn.world));
}

// spec: SIM-9 SIM-6
TEST(SimWorldGenerator, everyPlaceIsReachableByTheBodyAndEveryDoorwayHasItsWidth) {
  for (std::size_t k = 0; k < generatedKindNames().size(); ++k)
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const GeneratedWorld g = generateWorld(nameOf(k), seed).value();
      SCOPED_TRACE(g.world.name);
      const GroundTruth gt = GroundTruth::build(g.world).value();
      const ReachableSet r = computeReachable(gt, g.world.start, 0.15).value();
      ASSERT_GE(g.places.size(), 4u);
      for (const Vec3& p : g.places) EXPECT_TRUE(r.centres.test(gt.index(gt.cellOf(p)))) << p.transpose();
      const auto& params = g.params;
      for (const Doorway& d : g.doors) {
        EXPECT_GE(d.width, params.at("door_min"));
        EXPECT_LE(d.width, params.at("door_max"));
        const Vec3 centre(d.centre.x(), d.centre.y(), g.world.start.z());
        EXPECT_NEAR(distanceToGeometry(g.world, centre), 0.5 * d.width, 1e-9);
      }
      if (k == static_cast<std::size_t>(GeneratedKind::Rooms) || k == static_cast<std::size_t>(GeneratedKind::Office)) {
        EXPECT_GE(g.doors.size(), 4u);
      }
    }
}

// spec: SIM-9
TEST(SimWorldGenerator, badNamesAreErrorsThatNameTheKey) {
  auto where = [](const std::string& name) {
    const auto r = makeWorld(name, 1);
    return r.ok() ? std::string("ok") : r.error().describe();
  };
  EXPECT_NE(where("gen:castle").find("unknown kind 'castle' (known: rooms, maze, forest, office, warehouse)"),
            std::string::npos);
  EXPECT_NE(where("gen:maze:cellz=3").find("cellz: unknown key for maze (known: seed, cells_x"), std::string::npos);
  EXPECT_NE(where("gen:maze:cells_x=3.5").find("cells_x: must be an integer in [2, 12]"), std::string::npos);
  EXPECT_NE(where("gen:maze:cell=9").find("cell: must be in [1.5, 5]"), std::string::npos);
  EXPECT_NE(where("gen:maze:cell=abc").find("cell: 'abc' is not a finite number"), std::string::npos);
  EXPECT_NE(where("gen:maze:cell").find("expected key=value, got 'cell'"), std::string::npos);
  EXPECT_NE(where("gen:maze:seed=1,seed=2").find("seed: given twice"), std::string::npos);
  EXPECT_NE(where("gen:maze:seed=-1").find("seed: must be a non-negative integer"), std::string::npos);
  EXPECT_NE(where("gen:maze:seed=18446744073709551616").find("seed: must be a non-negative integer"),
            std::string::npos);
  EXPECT_EQ(makeWorld("gen:maze:seed=18446744073709551615", 1).value().name, "gen:maze:seed=18446744073709551615");
  EXPECT_NE(where("gen:warehouse:size_y=10,aisle=4,rack_depth=2.5")
                .find("gen:warehouse:seed=1,aisle=4,rack_depth=2.5,size_y=10: size_y: must hold one rack row"),
            std::string::npos);
  EXPECT_NE(where("gen:rooms:door_min=1.2,door_max=0.9").find("door_max: must be at least door_min"),
            std::string::npos);
  EXPECT_NE(where("gen:office:room_width=2.5,door_max=2").find("room_width: must leave a room"), std::string::npos);
  EXPECT_EQ(where("gen:maze:seed=4,cells_x=5,cells_y=4,cell=2.5"), "ok");
  EXPECT_EQ(makeWorld("gen:maze:seed=4,cells_x=5", 9).value().name, "gen:maze:seed=4,cells_x=5");
}

}  // namespace
}  // namespace omnitopo::sim
