#pragma once
/**
 * @file coastal.h
 * What a coastal run (Geometry = bathymetry, ../shared/CONTRACT.md §5)
 * shares between its solvers: the bed profile of Bathymetry/File, the
 * surface-elevation series of Waves/File, and the solitary wave of
 * Waves/Type = solitary (docs/swe.md §9). Plain C++, no deal.II.
 */
#include <array>
#include <string>
#include <vector>

#include "common/raster.h"
#include "common/run_parameters.h"

namespace tsunamix::coastal
{
  /**
   * A two-column CSV table with a fixed header (for example "x,z"): rows
   * in file order, the first column strictly increasing, every value
   * finite. Blank lines and lines starting with '#' are skipped.
   * Throws InputError naming @p parameter, the file, the line and what is
   * wrong (missing file, wrong header, a value that is not a number, NaN,
   * a first column that does not increase, fewer than two rows).
   */
  struct Table
  {
    std::vector<double> a, b; ///< first and second column

    static Table read(const std::string &file, const std::string &parameter,
                      const std::string &first, const std::string &second);

    /// b at @p s, linear between rows, held constant beyond the ends.
    double operator()(double s) const;
  };

  /// Bathymetry/File of a 1D domain: z(x), m, z up; the domain is [x_min, x_max].
  struct BedProfile
  {
    Table table;

    static BedProfile read(const std::string &file)
    {
      return {Table::read(file, "Bathymetry/File", "x", "z")};
    }
    double x_min() const { return table.a.front(); }
    double x_max() const { return table.a.back(); }
    double z(const double x) const { return table(x); }
  };

  /**
   * Bathymetry/File in the form the solver's plan dimension reads: a CSV
   * profile (1D) or a raster (2D); z(x, y) in metres, y ignored in 1D.
   */
  struct Bed
  {
    int        plan_dimension = 1;
    BedProfile profile;
    BedSurface surface;

    /// The file in @p plan_dimension: read and checked once per process
    /// (file, dimension, modification time and size), then copied from that read;
    /// the parameter checks, both solvers, the overlap and the recorder
    /// all ask for it.
    static Bed read(const std::string &file, int plan_dimension);
    double z(const double x, const double y = 0) const
    {
      return plan_dimension == 1 ? profile.z(x) : surface.z(x, y);
    }
    double x_min() const { return plan_dimension == 1 ? profile.x_min() : surface.x_min(); }
    double x_max() const { return plan_dimension == 1 ? profile.x_max() : surface.x_max(); }
    double y_min() const { return plan_dimension == 1 ? 0.0 : surface.y_min(); }
    double y_max() const { return plan_dimension == 1 ? 0.0 : surface.y_max(); }
    /// the centre line y (2D), where gauges and the solitary crest's depth are read
    double y_centre() const { return 0.5 * (y_min() + y_max()); }

    /// The plan dimension of a run's bed: the SWE's own dimension, the
    /// SPH's (and so a coupled run's SPH) less the vertical.
    static int plan_dimension_of(const RunParameters &p)
    {
      return p.mode == Mode::swe ? p.dimension : p.dimension - 1;
    }
    /// Bathymetry/File of the run @p p, in its plan dimension.
    static Bed read(const RunParameters &p) { return read(p.bathymetry.file, plan_dimension_of(p)); }
  };

  /**
   * A solitary wave of height H on still water of depth d, crest at x0 at
   * t = 0, travelling towards +x (docs/swe.md §9):
   *   eta = H sech^2(k (x - x0 - c t)),  k = sqrt(3 H / (4 d^3)),  c = sqrt(g (d + H)),
   * with the depth-mean velocity u = c eta / (d + eta), which makes the
   * discharge h u = c eta that of a wave of permanent form moving at c
   * (mass conservation in the wave's frame).
   */
  struct SolitaryWave
  {
    double height, depth, crest, gravity;

    double k() const;
    double celerity() const;
    /// eta(x, t), m above the still water level.
    double elevation(double x, double t = 0) const;
    /// u(x, t), m/s, depth mean, on a bed at depth @p local_depth below the level.
    double velocity(double x, double local_depth, double t = 0) const;
    /// The distance from the crest beyond which eta < 0.01 H: arccosh(10) / k.
    double half_length() const;
  };

  /**
   * The exterior state that makes a seaward boundary (outward normal -x)
   * generating and absorbing (docs/swe.md §9): depth d + eta_in and the
   * simple-wave velocity 2 (sqrt(g (d + eta_in)) - sqrt(g d)), so that the
   * incoming invariant u + 2 sqrt(g h) = 4 sqrt(g (d + eta_in)) - 2 sqrt(g d)
   * is that of the incoming wave alone and eta_in = 0 lets the outgoing
   * wave leave. Returns {h, u}.
   */
  std::array<double, 2> incoming_wave_state(double still_depth, double eta_in, double gravity);
} // namespace tsunamix::coastal
