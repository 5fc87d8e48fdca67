#pragma once
/**
 * @file kernel.h
 * Wendland kernel of the seed paper, eqs. (1)-(2):
 *   W(r)      = alpha_D (1 - q/2)^4 (2 q + 1),        q = r / l, 0 <= r <= 2 l
 *   grad_i W  = alpha_G (q/2 - 1)^3 r_ij = F(r) r_ij
 * alpha_D = 7/(4 pi l^2) (2D), 21/(16 pi l^3) (3D); alpha_G = 5 alpha_D / l^2.
 * Pure functions, inlined into the pair loops.
 */
#include <cmath>

namespace tsunamix::sph
{
  template <int dim>
  class WendlandKernel
  {
  public:
    explicit WendlandKernel(const double smoothing_length)
      : l(smoothing_length)
      , inv_l(1.0 / smoothing_length)
      , alpha_d(dim == 2 ? 7.0 / (4.0 * M_PI * l * l) : 21.0 / (16.0 * M_PI * l * l * l))
      , alpha_g(5.0 * alpha_d / (l * l))
      , support(2.0 * l)
      , support_squared(4.0 * l * l)
    {}

    /// W(r), eq. (1).
    double value(const double r) const
    {
      const double q = r * inv_l;
      if (q >= 2.0)
        return 0.0;
      const double t  = 1.0 - 0.5 * q;
      const double t2 = t * t;
      return alpha_d * t2 * t2 * (2.0 * q + 1.0);
    }

    /// F(r) with grad_i W_ij = F(r) (r_i - r_j), eq. (2); F <= 0.
    double gradient_factor(const double r) const
    {
      const double q = r * inv_l;
      if (q >= 2.0)
        return 0.0;
      const double t = 0.5 * q - 1.0;
      return alpha_g * t * t * t;
    }

    const double l;       ///< smoothing length, m
    const double inv_l;
    const double alpha_d; ///< normalisation of W
    const double alpha_g; ///< normalisation of grad W
    const double support; ///< 2 l
    const double support_squared;
  };
} // namespace tsunamix::sph
