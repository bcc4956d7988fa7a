// The F and Student t distributions for ANOVA p-values and confidence intervals, from Boost.Math
// (boost::math::ibeta and fisher_f_distribution: the regularised incomplete beta function of
// DLMF 8.17, the F distribution of Abramowitz & Stegun 26.6.2, P(F <= f) = I_{d1 f/(d1 f + d2)}
// (d1/2, d2/2)). Boost evaluates the tail that is asked for directly, so small p-values keep
// their digits.
#pragma once

namespace bpm::doe {

// I_x(a, b) for a, b > 0 and 0 <= x <= 1, to about 1e-15 relative. Throws kInternal on bad
// arguments (NaN, a or b <= 0, x outside [0, 1]).
double RegularizedIncompleteBeta(double a, double b, double x);

// P(F <= f) for F ~ F(d1, d2).
double FCdf(double f, double d1, double d2);

// P(F > f): the p-value of an observed F ratio (the upper tail itself, not 1 - cdf).
double FSurvival(double f, double d1, double d2);

// The upper critical value: the f with P(F > f) = alpha (0 < alpha < 1).
double FCritical(double alpha, double d1, double d2);

// Two-sided Student t critical value t(alpha/2; df) = sqrt(F(alpha; 1, df)).
double TCritical(double alpha, double df);

}  // namespace bpm::doe
