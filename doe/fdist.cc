#include "doe/fdist.h"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

#include "util/error.h"

namespace bpm::doe {
namespace {

// Boost reports bad arguments and failures as std exceptions; bpmcal has one error type.
template <class F>
double Guarded(const char* what, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw Error(ErrorCategory::kInternal, std::string(what) + ": " + e.what());
  }
}

}  // namespace

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0))
    throw Error(ErrorCategory::kInternal, "incomplete beta: needs a > 0, b > 0, 0 <= x <= 1");
  return Guarded("incomplete beta", [&] { return boost::math::ibeta(a, b, x); });
}

double FCdf(double f, double d1, double d2) {
  if (!(f > 0.0)) return 0.0;
  if (std::isinf(f)) return 1.0;
  return Guarded("F distribution", [&] {
    return boost::math::cdf(boost::math::fisher_f_distribution<double>(d1, d2), f);
  });
}

double FSurvival(double f, double d1, double d2) {
  if (!(f > 0.0)) return 1.0;
  if (std::isinf(f)) return 0.0;
  return Guarded("F distribution", [&] {
    return boost::math::cdf(
        boost::math::complement(boost::math::fisher_f_distribution<double>(d1, d2), f));
  });
}

double FCritical(double alpha, double d1, double d2) {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw Error(ErrorCategory::kInternal, "F critical value: alpha must lie in (0, 1)");
  return Guarded("F critical value", [&] {
    return boost::math::quantile(
        boost::math::complement(boost::math::fisher_f_distribution<double>(d1, d2), alpha));
  });
}

double TCritical(double alpha, double df) { return std::sqrt(FCritical(alpha, 1.0, df)); }

}  // namespace bpm::doe
