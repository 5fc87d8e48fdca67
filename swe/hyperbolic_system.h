#pragma once
/**
 * @file hyperbolic_system.h
 * The physics of the Saint-Venant (shallow-water) equations and nothing else:
 * states, fluxes, the hydrostatic-reconstruction star states of Audusse et
 * al. (2004) in the graph form of Azerad, Guermond & Popov (SINUM 2017),
 * the guaranteed upper bound on the maximum wave speed of the 1D Riemann
 * problem, the pair fluxes of the low-order (invariant-domain preserving)
 * and high-order (Galerkin, well-balanced) schemes, and the semi-implicit
 * Darcy-Weisbach friction update.
 *
 * Everything is a small inlined function of one state or one pair: no loops
 * over the mesh, no MPI, no deal.II. docs/swe.md gives the
 * equations; numbers in comments refer to its sections.
 *
 *   d_t h + div q = 0
 *   d_t q + div(q (x) v + g h^2/2 I) = -g h grad z - g h S_f,   v = q / h
 *   S_f = f v |v| / (8 g h)          (Darcy-Weisbach, f dimensionless)
 */
#include <algorithm>
#include <cmath>

namespace tsunamix::swe
{
  /// Small vector of @p dim doubles (a momentum, a velocity, a c_ij).
  template <int dim>
  struct Vec
  {
    double v[dim];
    double &operator[](int d) { return v[d]; }
    double operator[](int d) const { return v[d]; }
  };

  template <int dim>
  inline double dot(const Vec<dim> &a, const Vec<dim> &b)
  {
    double s = a[0] * b[0];
    for (int d = 1; d < dim; ++d)
      s += a[d] * b[d];
    return s;
  }

  /**
   * Velocity q/h with the regularised inverse 2h / (h^2 + max(h, h_eps)^2)
   * (Kurganov-Petrova style): exact for h >= h_eps, tends to 0 with h, never
   * divides by zero. h_eps is the documented wet/dry cutoff (SWE/Dry depth).
   */
  inline double inverse_depth(const double h, const double h_eps)
  {
    const double hm = std::max(h, h_eps);
    return 2.0 * h / (h * h + hm * hm);
  }

  /// Hydrostatic reconstruction, docs/swe.md §2.2: h*_ij = max(0, h_i + z_i - max(z_i, z_j)).
  inline double star_depth(const double h_i, const double z_i, const double z_j)
  {
    return std::max(0.0, h_i + z_i - std::max(z_i, z_j));
  }

  /**
   * Guaranteed upper bound on the largest wave speed of the 1D Riemann
   * problem with left state (h_L, u_L) and right state (h_R, u_R) (normal
   * velocities), docs/swe.md §2.3.
   *
   * The speeds are those of the 1-shock/rarefaction and 2-shock/rarefaction
   * evaluated at an upper bound of the intermediate depth h*:
   *   lambda_1^- = u_L - c_L sqrt((1 + (h*-h_L)_+/(2 h_L)) (1 + (h*-h_L)_+/h_L))
   *   lambda_2^+ = u_R + c_R sqrt((1 + (h*-h_R)_+/(2 h_R)) (1 + (h*-h_R)_+/h_R))
   * which are increasing in h*, so any h_bound >= h* gives a bound. Two
   * bounds are combined:
   *  - two-rarefaction: h_rr = (u_L - u_R + 2 (c_L + c_R))_+^2 / (16 g);
   *  - thin-side bound: with Z the shallower side, the depth function obeys
   *    phi(h) >= 2 (sqrt(g h) - c_O) + (h - h_Z) sqrt(g / (2 h_Z)) + u_R - u_L
   *    for h >= h_Z (shock branch >= its chord, rarefaction branch <= shock
   *    branch), whose root bounds h* from above. It stays finite as h_Z -> 0
   *    (it tends to the dry-front speed u_O + 2 c_O), where h_rr makes the
   *    shock-speed formula blow up like 1/sqrt(h_Z).
   * A side below @p h_eps is dry: the exact fan to dry bed is used. @p gravity
   * is g, m/s^2 (the run's, RunParameters::gravity()).
   */
  inline double max_wave_speed(const double h_L, const double u_L, const double h_R,
                               const double u_R, const double h_eps, const double gravity)
  {
    const bool dry_L = !(h_L > h_eps);
    const bool dry_R = !(h_R > h_eps);
    if (dry_L && dry_R)
      return 0.0;
    const double c_L = std::sqrt(gravity * std::max(h_L, 0.0));
    const double c_R = std::sqrt(gravity * std::max(h_R, 0.0));
    if (dry_L) // rarefaction onto a dry bed on the left: u_R - 2 c_R .. u_R + c_R
      return std::max(std::max(-(u_R - 2.0 * c_R), 0.0), std::max(u_R + c_R, 0.0));
    if (dry_R)
      return std::max(std::max(-(u_L - c_L), 0.0), std::max(u_L + 2.0 * c_L, 0.0));

    const double du = u_L - u_R;
    const double tmp = std::max(du + 2.0 * (c_L + c_R), 0.0);
    double h_bound = tmp * tmp * (1.0 / (16.0 * gravity));
    if (h_bound <= std::min(h_L, h_R)) // two rarefactions: the speeds are exact
      return std::max(std::max(-(u_L - c_L), 0.0), std::max(u_R + c_R, 0.0));

    // thin-side bound (Z = shallower side, O = the other one); it only pays
    // (and is only needed) when h_rr is far above the shallower depth
    const bool left_thin = h_L <= h_R;
    const double h_Z = left_thin ? h_L : h_R;
    if (h_bound > 4.0 * h_Z)
      {
        const double c_O = left_thin ? c_R : c_L;
        const double a   = std::sqrt(gravity / (2.0 * h_Z));
        const double rhs = a * h_Z + 2.0 * c_O + du; // a s^2 + 2 sqrt(g) s = rhs, s = sqrt(h)
        if (rhs > 0.0)
          {
            const double sg = std::sqrt(gravity);
            const double s  = (std::sqrt(gravity + a * rhs) - sg) / a;
            h_bound         = std::min(h_bound, s * s);
          }
        else
          h_bound = 0.0; // phi(0) >= 0 region: both waves are rarefactions
      }

    const double x_L = std::max(h_bound - h_L, 0.0) / h_L;
    const double x_R = std::max(h_bound - h_R, 0.0) / h_R;
    const double lambda_1 = u_L - c_L * std::sqrt((1.0 + 0.5 * x_L) * (1.0 + x_L));
    const double lambda_2 = u_R + c_R * std::sqrt((1.0 + 0.5 * x_R) * (1.0 + x_R));
    return std::max(std::max(-lambda_1, 0.0), std::max(lambda_2, 0.0));
  }

  /**
   * Exact intermediate depth h* of the 1D Riemann problem (Newton on the
   * depth function, for tests and the exact-solution checks only); g = @p gravity.
   */
  inline double exact_star_depth(const double h_L, const double u_L, const double h_R,
                                 const double u_R, const double gravity)
  {
    auto f = [gravity](const double h, const double hz) {
      if (h <= hz)
        return 2.0 * (std::sqrt(gravity * h) - std::sqrt(gravity * hz));
      return (h - hz) * std::sqrt(0.5 * gravity * (h + hz) / (h * hz));
    };
    auto phi = [&](const double h) { return f(h, h_L) + f(h, h_R) + u_R - u_L; };
    if (phi(0.0) >= 0.0)
      return 0.0; // vacuum forms
    double lo = 0.0, hi = std::max(h_L, h_R);
    while (phi(hi) < 0.0)
      hi *= 2.0;
    for (int it = 0; it < 200; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (phi(mid) < 0.0 ? lo : hi) = mid;
      }
    return 0.5 * (lo + hi);
  }

  /**
   * Semi-implicit Darcy-Weisbach friction, docs/swe.md §2.6: the source
   * -g h S_f = -(f/8) |v| q / h is integrated with |v| and 1/h frozen and q
   * implicit,   q_new = q / (1 + tau (f/8) |v| / h),
   * which is unconditionally stable, never reverses the flow and drives q to
   * zero in thin layers instead of blowing up.
   */
  template <int dim>
  inline double friction_factor(const Vec<dim> &q, const double h, const double tau,
                                const double f, const double h_eps)
  {
    const double h_inv = inverse_depth(h, h_eps);
    const double speed = std::sqrt(dot(q, q)) * h_inv;
    return 1.0 / (1.0 + tau * 0.125 * f * speed * h_inv);
  }
} // namespace tsunamix::swe
