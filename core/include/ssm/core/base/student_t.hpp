#pragma once
// Student t distribution: CDF through the regularised incomplete beta function
// (Lentz continued fraction) and the quantile by bracketing and bisection.
// Used for one-sided confidence intervals of regression coefficients.
namespace ssm::core::inline base {

// Regularised incomplete beta I_x(a, b), a, b > 0, 0 <= x <= 1.
double incomplete_beta(double a, double b, double x);

// P(T <= t) for T ~ Student t with dof > 0 degrees of freedom.
double student_t_cdf(double t, double dof);

// t with P(T <= t) = p, 0 < p < 1.
double student_t_quantile(double p, double dof);

}  // namespace ssm::core::base
