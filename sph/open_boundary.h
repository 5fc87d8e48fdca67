#pragma once
/**
 * @file open_boundary.h
 * Open boundaries of the SPH domain at a plane x = const: an inlet buffer
 * behind the fluid (upstream end) or an outlet buffer after it (downstream
 * end), after Tafuni et al. (2018, CMAME 342) with the changes documented in
 * docs/theory.md ("Open boundaries"):
 *
 *  - The buffer is `layers` particle spacings deep, at least the kernel
 *    support 2 l plus the pair-list skin, so a particle born at its far end
 *    is out of every fluid particle's reach until the next list rebuild.
 *  - Its state is depth-averaged: depth h_b and depth-mean velocity U_b,
 *    from the 1D characteristics of the shallow-water equations. A
 *    subcritical boundary imposes the incoming Riemann invariant only and
 *    takes the outgoing one from the fluid, sampled at a section one kernel
 *    support plus two spacings inside the fluid; a supercritical inflow
 *    imposes both, a supercritical outflow extrapolates both.
 *  - Buffer particles carry the velocity profile u(z) (uniform, power 1/7 or
 *    log law with depth mean U_b), w = 0, and the hydrostatic density of the
 *    depth h_b - z. Inlet slots above h_b are dormant (no effect), so the
 *    buffer's free surface follows h_b to one spacing.
 *
 * Everything here is a pure function of its arguments (no loops over
 * particles, no MPI): SphSystem moves the particles, the solver samples the
 * sections.
 */
#include <cmath>
#include <string>
#include <vector>

namespace tsunamix::sph
{
  enum class VelocityProfile
  {
    uniform,
    power_one_seventh,
    log_law
  };

  /// Depth-averaged state of a section: depth h (m), depth-mean velocity U (m/s, +x).
  struct SectionState
  {
    double h = 0;
    double U = 0;
  };

  /// The state the buffer must carry, from the prescribed data and the
  /// sampled fluid state (SI units).
  struct Characteristics
  {
    /// Inlet imposing depth and velocity (Type = state): R+ = U + 2c from
    /// @p prescribed, R- = U - 2c from @p fluid; supercritical prescribed
    /// inflow (Fr >= 1) imposes both.
    static SectionState inlet_state(const SectionState &prescribed, const SectionState &fluid,
                                    double g);
    /// Inlet imposing the discharge q (m^2/s) (Type = discharge): subcritical,
    /// h from q / h - 2 sqrt(g h) = R- of the fluid; if that has no
    /// subcritical root or @p supercritical_depth gives Fr >= 1 for q, both
    /// are imposed with that depth.
    static SectionState inlet_discharge(double q, double supercritical_depth,
                                        const SectionState &fluid, double g);
    /// Outlet: R+ from the fluid, R- = U_ref - 2 c_ref of the reference
    /// (tailwater) state if the fluid is subcritical; supercritical fluid
    /// (U >= c): both extrapolated.
    static SectionState outlet_state(const SectionState &fluid, const SectionState &reference,
                                     double g);
  };

  /// u(z) for 0 < z < h with depth mean U (z0 the roughness length of the
  /// log law, m).
  double profile_velocity(VelocityProfile p, double z, double h, double U, double z0);

  /// One open boundary. Geometry and parameters; its state is set by the solver.
  struct OpenBoundary
  {
    enum Side
    {
      upstream,  ///< inlet: buffer x in [plane - depth, plane), fluid at x >= plane
      downstream ///< outlet: buffer x in (plane, plane + depth], fluid at x <= plane
    };
    Side            side  = upstream;
    double          plane = 0;  ///< m
    int             layers = 0; ///< buffer depth in particle spacings
    double          depth = 0;  ///< layers * dx, m
    /// z of the buffer's floor, m (the bed under a coastal inlet; 0 on the
    /// flat bed): every z of the buffer (h_b, u(z), the slots) is measured from it
    double          bed   = 0;
    VelocityProfile profile = VelocityProfile::uniform;
    double          z0 = 1e-5;  ///< log-law roughness length, m
    SectionState    state;      ///< current (h_b, U_b)
    bool            dry_fluid = false; ///< outlet: the sampled section is dry (keep velocities)
    // inlet births: the particle of slot s, generation g has id
    // id_base + s + n_slots g; when it becomes fluid its replacement is g + layers
    unsigned long long id_base = 0, n_slots = 0;

    bool in_buffer(const double x) const
    {
      return side == upstream ? x < plane : x > plane;
    }
    /// Beyond the far end of the buffer.
    bool beyond(const double x) const
    {
      return side == upstream ? x < plane - depth : x > plane + depth;
    }
    /// u(z) of a buffer particle: the profile, scaled so that its mean over
    /// the particle levels z_k = (k + 1/2) dx < h is exactly U.
    double u_at(const double z) const
    {
      return scale * profile_velocity(profile, z, state.h, U_buffer, z0);
    }
    /// Levels z_k = (k + 1/2) dx below h: the inlet buffer's depth is a
    /// whole number of spacings.
    static int levels_below(const double h, const double dx)
    {
      return h > 0.5 * dx ? static_cast<int>(std::ceil(h / dx - 0.5)) : 0;
    }
    /// @p s the boundary state; @p U_particles the depth-mean velocity the
    /// buffer particles get (default s.U): an inlet gives the velocity that
    /// keeps its imposed invariant or discharge on its whole-spacing depth.
    void set_state(const SectionState &s, const double dx, const double U_particles = NAN)
    {
      state    = s;
      U_buffer = std::isnan(U_particles) ? s.U : U_particles;
      scale    = 1.0;
      if (profile == VelocityProfile::uniform || !(s.h > 0))
        return;
      double sum = 0;
      int    n   = 0;
      for (double z = 0.5 * dx; z < s.h; z += dx, ++n)
        sum += profile_velocity(profile, z, s.h, 1.0, z0);
      // (the scale makes the mean over the levels exactly U_buffer)
      if (n > 0 && sum > 0)
        scale = n / sum;
    }
    double scale    = 1.0;
    double U_buffer = 0.0; ///< depth-mean velocity of the buffer particles, m/s
  };

  /// Prescribed inflow: constants or a hydrograph (linear in time).
  struct InflowData
  {
    enum Type
    {
      state,
      discharge
    } type = state;
    double depth = 0.2, velocity = 0, discharge_q = 0;
    std::vector<double> t, h, u, q; ///< hydrograph columns (empty: constant)

    /// Read a CSV with header "t" and any of depth, velocity, discharge.
    /// Throws InputError naming @p file and the fault.
    void read_hydrograph(const std::string &file);
    double depth_at(double time) const;
    double velocity_at(double time) const;
    double discharge_at(double time) const;
  };
} // namespace tsunamix::sph
