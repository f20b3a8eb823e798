// The TSPLIB reader: the shipped files, every explicit format, and errors that name the line and field.
#include <gtest/gtest.h>

#include <string>

#include "omnitopo/app/tsplib/tsplib.h"

namespace omnitopo::tsplib {
namespace {

std::string instance(const std::string& name) { return std::string(OMNITOPO_DATA_DIR) + "/tsplib/" + name + ".atsp"; }

// spec: TSP-1 TSP-2
TEST(Tsplib, theShippedFilesLoadWithTheirDimension) {
  const std::pair<const char*, std::size_t> files[] = {{"br17", 17}, {"ftv33", 34}, {"ftv38", 39}, {"ftv47", 48},
                                                       {"ft53", 53}, {"ftv55", 56}, {"ftv64", 65}, {"kro124p", 100}};
  for (const auto& [name, n] : files) {
    const auto r = load(instance(name));
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r.value().dimension, n) << name;
    EXPECT_EQ(r.value().matrix.size(), n) << name;
    EXPECT_EQ(r.value().name, name);
    EXPECT_EQ(r.value().type, "ATSP");
  }
  const auto br17 = load(instance("br17"));
  EXPECT_EQ(br17.value().matrix(0, 1), 3);  // first row of br17: 9999 3 5 48 ...
  EXPECT_EQ(br17.value().matrix(0, 0), 0);  // the 9999 sentinel is ignored
}

const char* kHeader3 = "NAME: t\nTYPE: ATSP\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\n";

// spec: TSP-2
TEST(Tsplib, everyExplicitFormatFillsTheSameSymmetricMatrix) {
  // c(0,1)=1 c(0,2)=2 c(1,2)=3
  const std::pair<const char*, const char*> forms[] = {{"FULL_MATRIX", "0 1 2\n1 0 3\n2 3 0"},
                                                       {"UPPER_ROW", "1 2\n3"},
                                                       {"LOWER_ROW", "1\n2 3"},
                                                       {"UPPER_DIAG_ROW", "0 1 2\n0 3\n0"},
                                                       {"LOWER_DIAG_ROW", "0\n1 0\n2 3 0"},
                                                       {"UPPER_COL", "1\n2 3"},
                                                       {"LOWER_COL", "1 2\n3"},
                                                       {"UPPER_DIAG_COL", "0\n1 0\n2 3 0"},
                                                       {"LOWER_DIAG_COL", "0 1 2\n0 3\n0"}};
  for (const auto& [format, body] : forms) {
    const std::string text =
        std::string(kHeader3) + "EDGE_WEIGHT_FORMAT: " + format + "\nEDGE_WEIGHT_SECTION\n" + body + "\nEOF\n";
    const auto r = parse(text, "f.atsp");
    ASSERT_TRUE(r.ok()) << format << ": " << r.error().describe();
    const auto& m = r.value().matrix;
    EXPECT_EQ(m(0, 1), 1) << format;
    EXPECT_EQ(m(1, 0), 1) << format;
    EXPECT_EQ(m(0, 2), 2) << format;
    EXPECT_EQ(m(2, 1), 3) << format;
  }
}

void expectError(const std::string& text, const std::string& where, const std::string& field) {
  const auto r = parse(text, "bad.atsp");
  ASSERT_FALSE(r.ok()) << text;
  EXPECT_EQ(r.error().where, where) << r.error().describe();
  EXPECT_NE(r.error().message.find(field), std::string::npos) << r.error().describe();
}

// spec: TSP-1 TSP-2
TEST(Tsplib, malformedFilesGiveErrorsWithFileLineAndField) {
  const std::string fm = "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  // too few numbers for DIMENSION 3 (wrong dimension)
  expectError(std::string(kHeader3) + fm + "0 1 2\n1 0 3\n", "bad.atsp:8", "needs 9 numbers, found 6");
  // too many: the error points at the first extra number
  expectError(std::string(kHeader3) + fm + "0 1 2\n1 0 3\n2 3 0\n7\n", "bad.atsp:10", "first extra");
  // non-numeric entry
  expectError(std::string(kHeader3) + fm + "0 1 2\n1 x 3\n2 3 0\n", "bad.atsp:8", "non-numeric entry 'x'");
  expectError(std::string(kHeader3) + fm + "0 1 2.5\n1 0 3\n2 3 0\n", "bad.atsp:7", "non-numeric entry '2.5'");
  // negative weight
  expectError(std::string(kHeader3) + fm + "0 -1 2\n1 0 3\n2 3 0\n", "bad.atsp:7", "EDGE_WEIGHT_SECTION");
  // missing section
  expectError(std::string(kHeader3) + "EDGE_WEIGHT_FORMAT: FULL_MATRIX\nEOF\n", "bad.atsp:6",
              "EDGE_WEIGHT_SECTION: missing");
  // missing / bad DIMENSION
  expectError("NAME: t\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_SECTION\n0\n", "bad.atsp:3", "DIMENSION");
  expectError("NAME: t\nDIMENSION: -4\n", "bad.atsp:2", "DIMENSION");
  expectError("NAME: t\nDIMENSION: three\n", "bad.atsp:2", "DIMENSION");
  // unsupported things are named
  expectError("NAME: t\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\n", "bad.atsp:3", "EDGE_WEIGHT_TYPE");
  expectError(std::string(kHeader3) + "EDGE_WEIGHT_FORMAT: FUNCTION\n", "bad.atsp:5", "EDGE_WEIGHT_FORMAT");
  expectError(std::string(kHeader3) + "NODE_COORD_SECTION\n1 0 0\n", "bad.atsp:5", "NODE_COORD_SECTION");
  expectError("FOO: 1\n", "bad.atsp:1", "unknown keyword 'FOO'");
}

TEST(Tsplib, unreadableFileIsAnErrorNamingThePath) {
  const auto r = load("/nonexistent/x.atsp");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "/nonexistent/x.atsp");
}

}  // namespace
}  // namespace omnitopo::tsplib
