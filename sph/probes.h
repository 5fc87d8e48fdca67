#pragma once
/**
 * @file probes.h
 * What the SPH run measures of its particles (docs/theory.md, "Probes"):
 * gauge depths, sections (depth and discharge), the front of the main body,
 * velocity profiles and the pressure on structure faces. Reads an SphSystem
 * and never changes it, so it works on any system of a run.
 */
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "common/run_parameters.h"
#include "sph/vec.h"

namespace tsunamix::sph
{
  template <int dim>
  class SphSystem;

  /// The run's numbers the probes need besides the particles.
  struct ProbeSettings
  {
    double particle_spacing = 0; ///< dx, m: the scan steps scale with it
    double channel_width    = 0; ///< m; 3D: the gauges stand on the centre line y = W/2
    double gravity          = 0; ///< m/s^2: the hydrostatic head of pressures()
    double front_when_dry   = 0; ///< front_position() with no water at all, m
    double y_min            = 0; ///< m, 3D: the channel spans y_min <= y <= y_min + channel_width
    /// Geometry = bathymetry: z of the bed under (x, y), m (depths and
    /// sections are measured from it); empty: the flat bed z = 0
    std::function<double(double, double)> bed;
    /// z of the bed under (x, y): bed() or 0
    double bed_z(const double x, const double y) const { return bed ? bed(x, y) : 0.0; }
    /// the centre line y of the gauges (3D)
    double y_centre() const { return y_min + 0.5 * channel_width; }

    /// From the SPH and DamBreak sections (front_when_dry: the reservoir's
    /// upstream wall, -reservoir_length).
    static ProbeSettings from(const RunParameters &prm);
  };

  /**
   * The probes on one SphSystem. Every probe is collective (all ranks of the
   * system's communicator call it) and gathers the particles it needs on
   * every rank in (x, id) order, so its value is the same on any number of
   * ranks and threads.
   *
   * Depth (gauges): the free surface above (x, y) is the highest z where the
   * kernel-interpolated colour function C(z) = sum_j V_j W(|r - r_j|),
   * summed over fluid and wall particles, reaches 1/2; found by scanning
   * down from above the highest nearby particle in steps of dx/8 and
   * interpolating linearly. On a lattice of n layers this gives n dx, the
   * lattice's own depth.
   *
   * Water for the probes: a fluid particle with at least
   * probe_min_neighbours fluid neighbours within 2l that belongs to the main
   * body (main_body()); isolated particles and drops ahead of the front
   * lift neither the gauges nor the front.
   */
  template <int dim>
  class Probes
  {
  public:
    /// Probes on @p system, which must outlive them.
    Probes(const SphSystem<dim> &system, const ProbeSettings &settings);

    /// Gauge depth at each x (centre line in 3D), m.
    std::vector<double> depths(const std::vector<double> &xs) const;
    /// Section means at every @p xs: {h, q}, in 3D averaged over lines
    /// across the width (spacing about l, none closer than l to a side
    /// wall).
    std::vector<std::array<double, 2>> sections(const std::vector<double> &xs) const;
    /// The discharges q of sections(), m^2/s.
    std::vector<double> discharges(const std::vector<double> &xs) const;
    /// The downstream end of the main body (main_body()): isolated particles
    /// and drops ahead of it do not count.
    double front_position() const;
    /// The landward end of the water on a beach (Geometry = bathymetry):
    /// as front_position(), but a fluid particle with at least
    /// shoreline_min_neighbours counts, so the thin swash tongue, one
    /// particle thick, is water; a lone drop is not. Collective.
    double shoreline_position() const;
    /// (z, u) at z = dx/2, 3 dx/2, ... below the depth at @p x (none if the
    /// depth is under dx); levels with too few particles are left out.
    std::vector<std::array<double, 2>> velocity_profile(double x) const;
    /// The unit normal of the structure face under each probe point
    /// (face_normals()), as (x, y, z); cached for pressures().
    std::vector<std::array<double, 3>>
    normals(const std::vector<std::array<double, 3>> &points) const;
    /// Shepard interpolation of the fluid pressure carried to the probe
    /// point x by the hydrostatic head, the wall particles' own extrapolation
    /// (Adami et al. 2012, eq. 27, static wall):
    /// p(x) = sum_f V_f W_f (p_f + rho_f g (z_f - z)) / sum_f V_f W_f over the
    /// fluid and buffer particles on the water's side of the probe's face
    /// only, n . (x_f - x) > 0 with n the face's normal (normals()): the
    /// support 2 l can be wider than the structure, whose other side must
    /// not be seen; 0 where sum_f V_f W_f < 0.1 (dry). docs/theory.md.
    std::vector<double> pressures(const std::vector<std::array<double, 3>> &points) const;

    /// Wall-clock seconds spent in the probes on this rank, accumulated.
    double seconds() const { return seconds_; }

  private:
    /// Probe criterion (docs/theory.md, "Probes"): a fluid particle is
    /// water for the probes if it has at least this many fluid neighbours
    /// within 2l (a single particle has none, a drop of n particles n - 1; a
    /// one-layer sheet about 8, the free surface of a body about 25) ...
    static constexpr unsigned probe_min_neighbours = 5;
    /// ... and for the shoreline, where the swash thins to one particle:
    /// two fluid neighbours (a drop of two particles has one)
    static constexpr unsigned shoreline_min_neighbours = 2;

    /// ... and belongs to the main body: the x interval of the largest group
    /// (most particles) of such particles that follow one another along x
    /// with no gap wider than the kernel support 2l (particles further apart
    /// do not interact). Buffer particles always count.
    struct MainBody
    {
      bool   any  = false;
      double x_lo = 0, x_hi = 0; ///< m
      bool   contains(const double x) const { return any && x >= x_lo && x <= x_hi; }
    };

    /// What a probe needs of one particle near its vertical line.
    struct Near
    {
      std::uint64_t id;
      double        x[dim];
      double        volume; ///< m / rho
      double        u;      ///< horizontal velocity
      double        p;      ///< pressure, Pa
      double        rho;    ///< density, kg/m^3
      std::uint8_t  kind;
    };

    bool probe_candidate(std::size_t i, unsigned min_neighbours = probe_min_neighbours) const;
    /// The main body from bins of width 2l along x (from the least candidate
    /// x, found first): per bin the number of
    /// candidates and their least and largest x (integer sums and max
    /// reductions, so the same on any number of ranks). A gap wider than 2l
    /// can only lie between two occupied bins, and there it is the next bin's
    /// least x minus the previous one's largest. Collective.
    MainBody main_body(unsigned min_neighbours = probe_min_neighbours) const;
    /// Every rank's owned live particles within the kernel support of one
    /// of the vertical lines at @p xs (centre line in 3D), gathered on every
    /// rank and sorted by (x, id): the probes see the same particles in the
    /// same order on any number of ranks. Fluid particles that fail the probe
    /// criterion (probe_min_neighbours, main_body()) are left out. Collective.
    std::vector<Near> gather_near(std::vector<double> xs, bool fluid_only,
                                  bool all_y = false) const;
    /// The gathered particles within the support of the line at @p x.
    static std::pair<std::size_t, std::size_t> line_range(const std::vector<Near> &near,
                                                          double x, double supp);
    /// V_j W(|point - r_j|): the kernel weight of particle q at a probe point.
    double weight(const Vec<dim> &point, const Near &q) const;
    /// {sum V_j W u_j, sum V_j W} over @p near at @p point (Shepard numerator, denominator).
    std::pair<double, double> shepard_u(const Vec<dim> &point,
                                        const std::vector<const Near *> &near) const;
    /// Depth on the centre line at @p x from the gathered particles.
    double depth_at(double x, const std::vector<Near> &gathered) const;
    /// Depth at (x, y) (y unused in 2D) from the gathered particles.
    double depth_at(double x, double y, const std::vector<Near> &gathered) const;
    /// Depth h and discharge q = int_0^h u dz (Shepard-interpolated u over
    /// the fluid and buffer particles, midpoint rule in steps of dx/4) at
    /// (x, y) from the gathered particles.
    std::array<double, 2> section_at(double x, double y, const std::vector<Near> &gathered) const;
    /// The unit normal of the structure face under each probe point: that
    /// of the nearest structure wall particle of the surface layer whose
    /// face the point is on, n . (x - x_w) > dx/4 (the face lies dx/2 from
    /// the particle along n; a particle at an edge may carry the other
    /// face's normal, e.g. the bottom's of a box on the bed), the smallest
    /// (distance, id) over every rank, so the same on any rank count; 0 if
    /// there is none. Collective.
    std::vector<Vec<dim>> face_normals(const std::vector<std::array<double, 3>> &points) const;

    const SphSystem<dim> &system;
    ProbeSettings         settings;
    double                dx; ///< m, settings.particle_spacing
    mutable double        seconds_ = 0;
    mutable std::vector<Vec<dim>> normal_cache; ///< pressures(): the faces' normals
  };

  extern template class Probes<2>;
  extern template class Probes<3>;
} // namespace tsunamix::sph
