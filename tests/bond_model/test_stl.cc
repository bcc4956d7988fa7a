// STL reading and writing: ASCII and binary round trips, the 'solid'-prefixed binary trap, units,
// and every input error with its location.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bond_model/geometry/mesh_tools.h"
#include "bond_model/geometry/stl.h"
#include "util/error.h"
#include "../support/file_text.h"

namespace bpm {
namespace {

namespace fs = std::filesystem;

fs::path TmpDir() {
  fs::path dir = fs::path(BPMCAL_TEST_TMP) / "stl_test";
  fs::create_directories(dir);
  return dir;
}

TriMesh Cube(double a) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(a * (i & 1), a * ((i >> 1) & 1), a * (i >> 2));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

using bpm::testing::ReadAll;

// The message of the bpm::Error kInput that parsing `bytes` throws ("" if none is thrown).
std::string InputError(const std::string& bytes, StlReadOptions options = {}) {
  try {
    ParseStl(bytes, "part.stl", options);
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error thrown";
  return "";
}

std::string BinaryCubeBytes(const std::string& header = "test") {
  const fs::path p = TmpDir() / "cube_bytes.stl";
  WriteStlBinary(p, Cube(1.0), {.scale = 1.0, .header = header});
  return ReadAll(p);
}

// Overwrites float `index` (0 = first normal component) of facet `t` in binary STL bytes.
void PutFloat(std::string* bytes, int t, int index, float value) {
  std::memcpy(bytes->data() + 84 + std::ptrdiff_t{50} * t + std::ptrdiff_t{4} * index, &value, 4);
}

const char* kAsciiTriangle =
    "solid one\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid one\n";

TEST(Stl, AsciiRoundTripInMillimetresGivesTheSameCubeInMetres) {
  const fs::path p = TmpDir() / "cube_ascii.stl";
  WriteStlAscii(p, Cube(0.02), {.scale = 1e3, .header = "cube mm"});
  EXPECT_EQ(ReadAll(p).rfind("solid cube_mm\n", 0), 0u);
  StlReadSummary summary;
  const TriMesh m = ReadStl(p, {.scale = 1e-3}, &summary);
  EXPECT_EQ(summary.format, StlFormat::kAscii);
  EXPECT_EQ(summary.header, "cube_mm");
  EXPECT_EQ(summary.triangles_read, 12);
  EXPECT_EQ(summary.vertices_before_weld, 36);
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_EQ(m.size(), 12u);
  EXPECT_NEAR(EnclosedVolume(m), 8e-6, 1e-15);
  EXPECT_TRUE(CheckWatertight(m).OutwardClosed());
}

TEST(Stl, BinaryRoundTripKeepsTrianglesOrientationAndSize) {
  const fs::path p = TmpDir() / "cube_binary.stl";
  WriteStlBinary(p, Cube(0.02), {.scale = 1e3, .header = "bpmcal cube, units mm"});
  EXPECT_EQ(fs::file_size(p), 84u + 50u * 12u);
  StlReadSummary summary;
  const TriMesh m = ReadStl(p, {.scale = 1e-3}, &summary);
  EXPECT_EQ(summary.format, StlFormat::kBinary);
  EXPECT_EQ(summary.header, "bpmcal cube, units mm");
  EXPECT_EQ(m.vertices.size(), 8u);
  EXPECT_NEAR(EnclosedVolume(m), 8e-6, 1e-12);
  EXPECT_NEAR(BoundingBox(m).max.x(), 0.02, 1e-9);
  EXPECT_TRUE(CheckWatertight(m).OutwardClosed());
  EXPECT_FALSE(fs::exists(p.string() + ".tmp." + std::to_string(::getpid())));
}

TEST(Stl, ReadStlScaleArgumentConvertsUnits) {
  const fs::path p = TmpDir() / "cube_scale.stl";
  WriteStlBinary(p, Cube(1.0), {.scale = 1000.0});
  EXPECT_NEAR(BoundingBox(ReadStl(p, 1e-3)).max.z(), 1.0, 1e-9);
  EXPECT_NEAR(BoundingBox(ReadStl(p)).max.z(), 1000.0, 1e-6);
}

TEST(Stl, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  std::string bytes = BinaryCubeBytes();
  std::memcpy(bytes.data(), "solid cube exported by CAD", 26);
  EXPECT_EQ(DetectStlFormat(bytes, "x.stl"), StlFormat::kBinary);
  StlReadSummary summary;
  const TriMesh m = ParseStl(bytes, "x.stl", {}, &summary);
  EXPECT_EQ(summary.format, StlFormat::kBinary);
  EXPECT_EQ(m.size(), 12u);
  EXPECT_TRUE(CheckWatertight(m).OutwardClosed());
}

TEST(Stl, WriterNeverStartsABinaryHeaderWithSolid) {
  const std::string bytes = BinaryCubeBytes("solid name");
  EXPECT_NE(bytes.rfind("solid", 0), 0u);
  EXPECT_EQ(bytes.substr(0, 21), "binary STL solid name");
}

TEST(Stl, AsciiKeywordsAreCaseInsensitiveAndSeveralSolidsAreRead) {
  std::string upper = kAsciiTriangle;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const std::string second =
      "solid two\n facet normal 0 0 1 outer loop vertex 0 0 1 "
      "vertex 1 0 1 vertex 0 1 1 endloop endfacet\nendsolid two\n";
  const TriMesh m = ParseStl(upper + second, "two.stl", {});
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 6u);
}

TEST(Stl, ErrorEmptyFile) {
  EXPECT_NE(InputError("").find("part.stl: empty file"), std::string::npos);
}

TEST(Stl, ErrorMissingFileNamesThePath) {
  try {
    ReadStl(TmpDir() / "no_such.stl", 1e-3);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kInput);
    EXPECT_NE(std::string(e.what()).find("no_such.stl: cannot open"), std::string::npos);
  }
}

TEST(Stl, ErrorTruncatedBinarySaysHowManyTrianglesWereAnnounced) {
  std::string bytes = BinaryCubeBytes();
  bytes.resize(bytes.size() - 30);
  const std::string msg = InputError(bytes);
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;
  EXPECT_NE(msg.find("announces 12 triangles"), std::string::npos) << msg;
  EXPECT_NE(msg.find("11 whole triangles"), std::string::npos) << msg;
}

TEST(Stl, ErrorTruncatedBinaryWithSolidHeaderIsStillReportedAsBinary) {
  std::string bytes = BinaryCubeBytes();
  std::memcpy(bytes.data(), "solid", 5);
  bytes.resize(bytes.size() - 50);
  EXPECT_NE(InputError(bytes).find("binary STL truncated"), std::string::npos);
}

TEST(Stl, ErrorBinaryWithTrailingBytes) {
  EXPECT_NE(InputError(BinaryCubeBytes() + "xyz").find("trailing bytes"), std::string::npos);
}

TEST(Stl, ErrorTooShortForEitherFormat) {
  EXPECT_NE(InputError("hello").find("too short"), std::string::npos);
}

TEST(Stl, ErrorBadAsciiTokenGivesTheLine) {
  std::string text = kAsciiTriangle;
  text.replace(text.find("vertex 1 0 0"), 12, "vertex 1 abc 0");
  const std::string msg = InputError(text);
  EXPECT_NE(msg.find("part.stl:5:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'abc' is not a number"), std::string::npos) << msg;
}

TEST(Stl, ErrorMisspelledAsciiKeywordGivesTheLine) {
  std::string text = kAsciiTriangle;
  text.replace(text.find("endloop"), 7, "endlop");
  const std::string msg = InputError(text);
  EXPECT_NE(msg.find("part.stl:7:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected 'endloop', found 'endlop'"), std::string::npos) << msg;
}

TEST(Stl, ErrorFacetWithFourVertices) {
  std::string text = kAsciiTriangle;
  text.insert(text.find("    endloop"), "      vertex 1 1 0\n");
  const std::string msg = InputError(text);
  EXPECT_NE(msg.find("part.stl:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("4 vertices"), std::string::npos) << msg;
}

TEST(Stl, ErrorAsciiEndsBeforeEndsolid) {
  std::string text = kAsciiTriangle;
  text.resize(text.find("endsolid"));
  EXPECT_NE(InputError(text).find("before 'endsolid'"), std::string::npos);
}

TEST(Stl, ErrorZeroTrianglesAscii) {
  EXPECT_NE(InputError("solid nothing\nendsolid nothing\n").find("zero triangles"),
            std::string::npos);
}

TEST(Stl, ErrorZeroTrianglesBinary) {
  std::string bytes(84, '\0');
  EXPECT_NE(InputError(bytes).find("zero triangles"), std::string::npos);
}

TEST(Stl, ErrorNanCoordinateAsciiGivesTheLine) {
  std::string text = kAsciiTriangle;
  text.replace(text.find("vertex 0 1 0"), 12, "vertex 0 nan 0");
  const std::string msg = InputError(text);
  EXPECT_NE(msg.find("part.stl:6:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
}

TEST(Stl, ErrorNanCoordinateBinaryGivesTheTriangle) {
  std::string bytes = BinaryCubeBytes();
  PutFloat(&bytes, 7, 4, std::nanf(""));  // triangle 7, corner 1, y
  const std::string msg = InputError(bytes);
  EXPECT_NE(msg.find("part.stl: triangle 7:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
}

TEST(Stl, ErrorDegenerateTriangleBinaryGivesTheTriangle) {
  std::string bytes = BinaryCubeBytes();
  // Triangle 5, corner 3 := corner 2: two corners weld together.
  for (int k = 0; k < 3; ++k) {
    float v;
    std::memcpy(&v, bytes.data() + 84 + std::ptrdiff_t{50} * 5 + std::ptrdiff_t{4} * (6 + k), 4);
    PutFloat(&bytes, 5, 9 + k, v);
  }
  const std::string msg = InputError(bytes);
  EXPECT_NE(msg.find("part.stl: triangle 5: degenerate"), std::string::npos) << msg;
}

TEST(Stl, ErrorCollinearAsciiTriangleGivesTheFacetLine) {
  std::string text = kAsciiTriangle;
  text.replace(text.find("vertex 0 1 0"), 12, "vertex 2 0 0");
  const std::string msg = InputError(text);
  EXPECT_NE(msg.find("part.stl:2: degenerate"), std::string::npos) << msg;
}

TEST(Stl, DegenerateTrianglesCanBeDroppedAndCounted) {
  std::string text = std::string(kAsciiTriangle);
  text.insert(text.find("endsolid"),
              "facet normal 0 0 0 outer loop vertex 0 0 0 vertex 1 0 0 vertex 3 0 0 "
              "endloop endfacet\n");
  StlReadSummary summary;
  const TriMesh m = ParseStl(text, "d.stl", {.reject_degenerate = false}, &summary);
  EXPECT_EQ(summary.triangles_read, 2);
  EXPECT_EQ(summary.degenerate_dropped, 1);
  EXPECT_EQ(m.size(), 1u);
}

TEST(Stl, WritingIntoAMissingFolderIsAnIoErrorAndLeavesNothing) {
  const fs::path p = TmpDir() / "no_such_folder" / "cube.stl";
  try {
    WriteStlBinary(p, Cube(1.0));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo) << e.what();
  }
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace bpm
