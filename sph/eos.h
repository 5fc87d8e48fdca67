#pragma once
/**
 * @file eos.h
 * Tait equation of state, seed eq. (5):  P = (c0^2 rho0 / gamma) [ (rho/rho0)^gamma - 1 ].
 * gamma = 7 is evaluated by repeated multiplication (no pow in the hot loop).
 */
#include <cmath>

namespace tsunamix::sph
{
  class TaitEOS
  {
  public:
    TaitEOS(const double rho0, const double c0, const double gamma = 7.0)
      : rho0(rho0)
      , c0(c0)
      , gamma(gamma)
      , B(c0 * c0 * rho0 / gamma)
      , seven(gamma == 7.0)
    {}

    double pressure(const double rho) const
    {
      const double s = rho / rho0;
      if (seven)
        {
          const double s2 = s * s;
          const double s3 = s2 * s;
          return B * (s3 * s3 * s - 1.0);
        }
      return B * (std::pow(s, gamma) - 1.0);
    }

    /// Inverse of pressure(): rho for a given P (P > -B).
    double density(const double p) const
    {
      const double x = std::max(p / B + 1.0, 1e-12);
      return rho0 * std::pow(x, 1.0 / gamma);
    }

    /// Hydrostatic density at depth @p depth below the free surface.
    double hydrostatic_density(const double depth, const double g) const
    {
      return density(rho0 * g * depth);
    }

    const double rho0, c0, gamma, B;

  private:
    const bool seven;
  };
} // namespace tsunamix::sph
