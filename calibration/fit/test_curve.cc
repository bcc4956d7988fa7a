#include "calibration/fit/test_curve.h"

#include <cctype>
#include <cstdio>

#include "util/error.h"

namespace bpm {

DataArgument ParseDataArgument(const std::string& arg) {
  DataArgument d;
  d.path = arg;
  const auto colon = arg.find(':');
  if (colon == std::string::npos || colon == 0) return d;
  for (std::size_t k = 0; k < colon; ++k)
    if (!std::isalpha(static_cast<unsigned char>(arg[k]))) return d;  // a path with a colon
  const std::string name = arg.substr(0, colon);
  if (!TextureTestFromName(name, &d.kind))
    ThrowInput("--data " + arg + ": unknown test '" + name +
               "' (expected FILE for a uniaxial curve, or uniaxial:FILE, punch:FILE, bend:FILE)");
  d.path = arg.substr(colon + 1);
  if (d.path.empty()) ThrowInput("--data " + arg + ": no file after '" + name + ":'");
  return d;
}

bool SameTest(const TextureTest& a, const TextureTest& b) {
  return a.kind == b.kind && a.probe_diameter == b.probe_diameter &&
         a.probe_length == b.probe_length && a.span == b.span &&
         a.knife_radius == b.knife_radius && a.knife_height == b.knife_height &&
         a.support_radius == b.support_radius && a.settle_time == b.settle_time &&
         a.segments == b.segments;
}

std::string TestLabel(const TextureTest& t) {
  char s[80];
  switch (t.kind) {
    case TextureTestKind::kPunch:
      std::snprintf(s, sizeof s, "punch (probe %.4g mm)", 1e3 * t.probe_diameter);
      return s;
    case TextureTestKind::kBend:
      std::snprintf(s, sizeof s, "bend (span %.4g mm)", 1e3 * t.span);
      return s;
    default: return "uniaxial";
  }
}

TestGroups GroupByTest(const std::vector<TestCurve>& curves) {
  TestGroups g;
  for (const TestCurve& c : curves) {
    int found = -1;
    for (std::size_t k = 0; k < g.tests.size() && found < 0; ++k)
      if (SameTest(g.tests[k], c.test)) found = static_cast<int>(k);
    if (found < 0) {
      found = static_cast<int>(g.tests.size());
      g.tests.push_back(c.test);
    }
    g.of_curve.push_back(found);
  }
  return g;
}

}  // namespace bpm
