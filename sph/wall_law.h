#pragma once
/**
 * @file wall_law.h
 * Equilibrium wall law with Nikuradse sand roughness, smooth to rough, for
 * the log-law wall condition (docs/theory.md, "Wall model"):
 *
 *   u / u_tau = U+(y) = min( y+ , (1/kappa) ln(y / y0) ),
 *   y+ = y u_tau / nu,   y0 = nu / (9 u_tau) + k_s / 30,   kappa = 0.40.
 *
 * y0 is the sum of the smooth-wall (nu / (9 u_tau), additive constant
 * ln(9)/kappa = 5.49) and the fully rough (k_s / 30, constant
 * ln(30)/kappa = 8.50) roughness lengths, so the law passes smoothly through
 * the transitional regime, as Colebrook's formula does. kappa = 0.40 makes
 * both constants Nikuradse's (5.5 and 8.5), from whose pipe data
 * Colebrook-White is built (its coefficient 2.0 corresponds to kappa = 0.407); with
 * 0.41 this y0 gives 5.36 and 8.30 instead (docs/theory.md). Below y+ ~ 11 the
 * viscous sublayer u+ = y+ gives the smaller u+ and is taken. Pure
 * functions; no loops over particles.
 */
#include <algorithm>
#include <cmath>

namespace tsunamix::sph::wall_law
{
  constexpr double kappa = 0.40;

  /// y0 = nu / (9 u_tau) + k_s / 30, m.
  inline double roughness_length(const double u_tau, const double nu, const double ks)
  {
    return nu / (9.0 * u_tau) + ks / 30.0;
  }

  /// The logarithmic u+ at height @p y, floored at 1/kappa (y0 <= y / e):
  /// a sampling height inside the roughness elements keeps a finite stress.
  inline double log_u_plus(const double y, const double u_tau, const double nu, const double ks)
  {
    return std::max(std::log(y / roughness_length(u_tau, nu, ks)), 1.0) / kappa;
  }

  /// u(y) / u_tau of the law.
  inline double u_plus(const double y, const double u_tau, const double nu, const double ks)
  {
    return std::min(y * u_tau / nu, log_u_plus(y, u_tau, nu, ks));
  }

  /// The friction velocity u_tau >= 0 for which the law gives the speed
  /// @p u at the height @p y above the wall. u(u_tau) = u_tau U+ is
  /// increasing in u_tau along both branches and the law takes the smaller
  /// U+, so u_tau is the larger of the two branch solutions: the viscous one
  /// sqrt(nu u / y) and the logarithmic one (Newton on
  /// G(s) = s ln(y / y0(s)) - kappa u, from a fixed-point start).
  inline double friction_velocity(const double u, const double y, const double nu,
                                  const double ks)
  {
    if (!(u > 0.0) || !(y > 0.0))
      return 0.0;
    const double viscous = std::sqrt(nu * u / y);
    const double a = nu / 9.0, b = ks / 30.0;
    // a start on the logarithmic branch: a few fixed-point sweeps
    double s = std::max(viscous, u / 30.0);
    for (int it = 0; it < 3; ++it)
      s = kappa * u / std::max(std::log(y / (a / s + b)), 1.0);
    for (int it = 0; it < 30; ++it)
      {
        const double y0 = a / s + b;
        const double L  = std::log(y / y0);
        if (L <= 1.0)
          {
            // floored branch: u_tau = kappa u exactly where y0(s) >= y / e
            const double s_floor = kappa * u;
            if (std::log(y / (a / s_floor + b)) <= 1.0)
              {
                s = s_floor;
                break;
              }
          }
        const double G  = s * L - kappa * u;
        const double dG = L + a / (s * y0);
        const double s1 = std::max(s - G / dG, 0.5 * s);
        const bool   done = std::abs(s1 - s) <= 1e-13 * s;
        s                 = s1;
        if (done)
          break;
      }
    return std::max(viscous, s);
  }

  /// Depth-mean velocity / u_tau of a uniform layer of depth @p h whose
  /// profile follows the law (the logarithmic branch integrated from y0 to
  /// h, the viscous sublayer neglected): (1/kappa) (ln(h / y0) - 1 + y0/h).
  inline double depth_mean_u_plus(const double h, const double u_tau, const double nu,
                                  const double ks)
  {
    const double y0 = roughness_length(u_tau, nu, ks);
    return (std::log(h / y0) - 1.0 + y0 / h) / kappa;
  }

  /// Darcy friction factor f = 8 (u_tau / U)^2 the law gives a wide uniform
  /// open channel of depth @p h and depth-mean velocity @p U (hydraulic
  /// radius h): u_tau from U = u_tau depth_mean_u_plus by fixed point.
  inline double darcy_friction_factor(const double U, const double h, const double nu,
                                      const double ks)
  {
    double s = U / 25.0;
    for (int it = 0; it < 200; ++it)
      {
        const double s1 = U / depth_mean_u_plus(h, s, nu, ks);
        if (std::abs(s1 - s) <= 1e-14 * s)
          {
            s = s1;
            break;
          }
        s = s1;
      }
    return 8.0 * (s / U) * (s / U);
  }

  /// Colebrook-White in its open-channel form (Henderson 1966, Yen 2002),
  /// hydraulic radius @p R:
  /// 1/sqrt(f) = -2 log10(k_s / (12 R) + 2.5 / (Re sqrt(f))), Re = 4 R U / nu.
  inline double colebrook_friction_factor(const double U, const double R, const double nu,
                                          const double ks)
  {
    const double Re = 4.0 * R * U / nu;
    double       x  = 8.0; // 1 / sqrt(f)
    for (int it = 0; it < 200; ++it)
      {
        const double x1 = -2.0 * std::log10(ks / (12.0 * R) + 2.5 * x / Re);
        if (std::abs(x1 - x) <= 1e-14 * x)
          {
            x = x1;
            break;
          }
        x = x1;
      }
    return 1.0 / (x * x);
  }
} // namespace tsunamix::sph::wall_law
