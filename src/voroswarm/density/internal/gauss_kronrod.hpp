#pragma once
// Globally adaptive 15-point Gauss–Kronrod quadrature of a vector-valued integrand, without heap
// allocation: the interval with the largest error estimate |K15 − G7| is bisected until the summed
// estimate falls below rel_tol times the L1 norm of the result.
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <Eigen/Core>
#include <array>

namespace voroswarm::density::internal {

template <int Dim, class Integrand>
Eigen::Matrix<double, Dim, 1> integrate_gauss_kronrod(Integrand&& f, double a, double b, double rel_tol) {
  using Vec = Eigen::Matrix<double, Dim, 1>;
  static const auto& kronrod_x = boost::math::quadrature::gauss_kronrod<double, 15>::abscissa();
  static const auto& kronrod_w = boost::math::quadrature::gauss_kronrod<double, 15>::weights();
  static const auto& gauss_w = boost::math::quadrature::gauss<double, 7>::weights();
  struct Interval {
    double a, b;
    Vec value;
    double error;
  };
  auto evaluate = [&](double lo, double hi) {
    const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const Vec f0 = f(centre);
    Vec kronrod = kronrod_w[0] * f0, gauss = gauss_w[0] * f0;
    for (std::size_t j = 1; j < 8; ++j) {
      const Vec pair = f(centre - half * kronrod_x[j]) + f(centre + half * kronrod_x[j]);
      kronrod += kronrod_w[j] * pair;
      if (j % 2 == 0) gauss += gauss_w[j / 2] * pair;  // G7 nodes are the even K15 nodes
    }
    return Interval{lo, hi, half * kronrod, half * (kronrod - gauss).template lpNorm<1>()};
  };

  constexpr std::size_t kMaxIntervals = 64;
  std::array<Interval, kMaxIntervals> intervals;
  intervals[0] = evaluate(a, b);
  std::size_t count = 1;
  for (;;) {
    Vec total = Vec::Zero();
    double error = 0.0;
    std::size_t worst = 0;
    for (std::size_t k = 0; k < count; ++k) {
      total += intervals[k].value;
      error += intervals[k].error;
      if (intervals[k].error > intervals[worst].error) worst = k;
    }
    if (error <= rel_tol * total.template lpNorm<1>() + 1e-300 || count == kMaxIntervals) return total;
    const Interval split = intervals[worst];
    const double middle = 0.5 * (split.a + split.b);
    intervals[worst] = evaluate(split.a, middle);
    intervals[count++] = evaluate(middle, split.b);
  }
}

}  // namespace voroswarm::density::internal
