// Numbers of an ANOVA as Design-Expert prints them, for every report of `doe analyze` (anova.md,
// report.html): NaN as an empty cell, F with two decimals (small ones to four significant
// digits), p to four decimals or "< 0.0001", and the significance stars (** p <= 0.01,
// * p <= 0.05).
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace bpm::doe {

inline std::string Fmt(const char* format, double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
inline std::string Sig(double v) { return Fmt("%.4g", v); }
inline std::string FText(double f) { return std::abs(f) >= 1.0 ? Fmt("%.2f", f) : Sig(f); }
inline std::string PText(double p) {
  return std::isnan(p) ? "" : p < 1e-4 ? "< 0.0001" : Fmt("%.4f", p);
}
inline std::string Stars(double p) {
  return std::isnan(p) ? "" : p <= 0.01 ? "**" : p <= 0.05 ? "*" : "";
}

}  // namespace bpm::doe
