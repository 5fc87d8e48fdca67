#pragma once
/**
 * @file pair_physics.h
 * The SPH model of the seed paper as small inline functions of one particle
 * pair (i, j) or one particle: no loops, no MPI, no storage.
 * SphSystem's passes own the loops, the threading and the exchanges and call
 * these; docs/theory.md gives the equations. Every function keeps the exact
 * operation order of the formula it names, so the passes are bitwise the
 * same whatever loop calls them.
 */
#include <algorithm>
#include <cmath>

namespace tsunamix::sph::pair
{
  /// Wendland C2 kernel gradient, eq. (2): grad_i W_ij = F r_ij with
  /// F = alpha_g (q/2 - 1)^3 for q = r/l < 2, else 0.
  inline double gradient_factor(const double q, const double alpha_g)
  {
    const double t = std::min(0.5 * q - 1.0, 0.0);
    return alpha_g * t * t * t;
  }

  /// 1 inside the kernel support (q < 2), else 0.
  inline double in_support(const double q) { return 0.5 * q - 1.0 < 0.0 ? 1.0 : 0.0; }

  /// Eq. (3), pressure: a_i += fp r_ij with fp = -m_j (p_i/rho_i^2 + p_j/rho_j^2) F.
  /// @p pr_i, @p pr_j are p / rho^2.
  inline double pressure_factor(const double m_j, const double pr_i, const double pr_j,
                                const double F)
  {
    return -m_j * (pr_i + pr_j) * F;
  }

  /// Eq. (3), laminar + eddy viscosity (eq. 7): a_i += fv v_ij with
  /// fv = m_j (nu_i + nu_j) / (rho_i + rho_j) 2 F r^2 / (r^2 + eta^2);
  /// @p reg = r^2 / (r^2 + eta^2).
  inline double viscous_factor(const double m_j, const double nu_i, const double nu_j,
                               const double rho_i, const double rho_j, const double F,
                               const double reg)
  {
    return m_j * (nu_i + nu_j) / (rho_i + rho_j) * 2.0 * F * reg;
  }

  /// The mass with which neighbour j enters the viscous term: m_j, except
  /// across a log-law wall (f_j = 0), whose wall law is the whole wall shear
  /// stress (docs/theory.md, W4): 0 there. Fluid pass and structure loads alike.
  inline double viscous_mass(const double m_j, const double f_j, const bool log_law)
  {
    return log_law ? m_j * f_j : m_j;
  }

  /// The eddy viscosity a neighbour contributes: its own for fluid (f_j = 1),
  /// the fluid particle's for a wall (f_j = 0).
  inline double neighbour_viscosity(const double nu_i, const double nu_j, const double f_j)
  {
    return nu_i + f_j * (nu_j - nu_i);
  }

  /// Eq. (4) with delta-SPH (Fourtakas et al. 2019) between fluid particles:
  /// d rho_i/dt += m_j F (v_ij . r_ij) - f_j delta_term F V_j D_ij reg, where
  /// D_ij = rho_j - rho_i - rho0 g (z_i - z_j) / c0^2 has the hydrostatic part
  /// removed and delta_term = 2 delta l c0.
  inline double continuity(const double m_j, const double F, const double v_dot_r,
                           const double f_j, const double delta_term, const double V_j,
                           const double D_ij, const double reg)
  {
    return m_j * F * v_dot_r - f_j * delta_term * F * V_j * D_ij * reg;
  }

  /// Eq. (6): nu_LES = (Cs l)^2 |S|, |S| = sqrt(2 S:S), from
  /// ss = S:S of the resolved strain rate.
  inline double smagorinsky(const double cs_l2, const double ss)
  {
    return cs_l2 * std::sqrt(2.0 * ss);
  }

  /// Adami, Hu & Adams (2012), eq. (27), static wall: the wall pressure from
  /// the kernel sums of its fluid neighbours, sw = sum W, sp = sum p W,
  /// sr = sum rho (z_w - z_j) W; negative values are clipped to 0.
  inline double wall_pressure(const double sw, const double sp, const double sr, const double g)
  {
    return std::max(0.0, (sp - g * sr) / sw);
  }
} // namespace tsunamix::sph::pair
