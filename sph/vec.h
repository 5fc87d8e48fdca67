#pragma once
/// @file vec.h  A tiny fixed-size vector for local particle math (no allocation).
#include <array>
#include <cmath>

namespace tsunamix::sph
{
  template <int dim>
  using Vec = std::array<double, dim>;

  template <int dim>
  inline double dot(const Vec<dim> &a, const Vec<dim> &b)
  {
    double s = 0;
    for (int d = 0; d < dim; ++d)
      s += a[d] * b[d];
    return s;
  }

  template <int dim>
  inline double norm(const Vec<dim> &a)
  {
    return std::sqrt(dot<dim>(a, a));
  }
} // namespace tsunamix::sph
