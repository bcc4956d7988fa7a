// A measured curve and the texture-analyser test it comes from. A joint calibration simulates
// every curve with its own test (uniaxial, punch or bend, texture_test.h), so one objective can
// hold curves that load the bonds differently. On the command line a curve is named as
// `--data FILE` (uniaxial) or `--data TEST:FILE` (ParseDataArgument).
#pragma once

#include <string>
#include <vector>

#include "calibration/compression/texture_test.h"
#include "calibration/instrument/force_curve.h"

namespace bpm {

struct TestCurve {
  ForceCurve curve;
  TextureTest test;
};

// One `--data` argument: "FILE" is uniaxial; "uniaxial:FILE", "punch:FILE", "bend:FILE" name the
// test. A prefix of letters before the first ':' is always read as a test name, so an unknown one
// ("twist:FILE") is an input error rather than a file that is then not found.
struct DataArgument {
  TextureTestKind kind = TextureTestKind::kUniaxial;
  std::string path;
};
DataArgument ParseDataArgument(const std::string& arg);

// Same kind and the same fixture sizes: the two curves are one simulation.
bool SameTest(const TextureTest& a, const TextureTest& b);

// "uniaxial", "punch (probe 4 mm)", "bend (span 12 mm)": the test and the size that matters.
std::string TestLabel(const TextureTest& test);

// The distinct tests of `curves`, in order of first appearance, and for each curve the index of
// its test in that list.
struct TestGroups {
  std::vector<TextureTest> tests;
  std::vector<int> of_curve;
};
TestGroups GroupByTest(const std::vector<TestCurve>& curves);

}  // namespace bpm
