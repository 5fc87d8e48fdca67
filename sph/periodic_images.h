#pragma once
/**
 * @file periodic_images.h
 * Periodic x (docs/theory.md, "Periodic x"): the wrap of the particles that
 * left [x0, x1) at every pair-list rebuild and the periodic images, copies
 * of the particles within the list radius 2 l + skin of either end, shifted
 * by the period, after the halo ghosts.
 *
 * Why the wrap waits for the rebuild: a particle's pair list holds the
 * neighbours it had where it was built. Moved by -L between rebuilds, it
 * would meet them L away. Until the rebuild a particle beyond x1 (at most
 * skin/2, the rebuild criterion) still pairs correctly with its old
 * neighbours and, through its image beyond x0, with the particles near x0;
 * after it, its build position and its lists are on the other side.
 */
#include <array>
#include <cstdint>
#include <vector>

#include "sph/particles.h"

namespace tsunamix::sph
{
  /// The period of periodic x: [x0, x1), on or off.
  struct PeriodicX
  {
    bool   on = false;
    double x0 = 0, x1 = 0; ///< m
    double length() const { return x1 - x0; }
  };

  /**
   * The periodic images of one particle set: which owned particle each image
   * copies and by how much it is shifted. SphSystem calls wrap() at every
   * rebuild, append() after the ghosts before the list build, refresh() with
   * halo exchange 1 and refresh_walls() after the wall pass. With the period
   * off every call does nothing.
   */
  template <int dim>
  class PeriodicImages
  {
  public:
    /// Set before the first rebuild.
    void set_period(const PeriodicX &period) { period_ = period; }
    const PeriodicX &period() const { return period_; }
    bool             on() const { return period_.on; }

    /// Throws InputError unless periodic x is possible: 1 MPI rank, a period
    /// at least twice the pair-list radius @p radius (2 l + skin), no open
    /// boundary or open channel end (@p open_ends).
    void check(int n_ranks, double radius, bool open_ends) const;
    /// A particle of [0, @p owned) beyond an end re-enters at the other (x
    /// and x_build shifted together).
    void wrap(ParticleSet<dim> &P, std::size_t owned) const;
    /// Appends the images of the owned particles whose build position is
    /// within @p radius of an end, after everything in @p P.
    void append(ParticleSet<dim> &P, std::size_t owned, double radius);
    /// Copies the sources' x, v, rho, nu_LES, distances and kind to the images.
    void refresh(ParticleSet<dim> &P) const;
    /// Copies p, rho, v of the wall sources to their images, and the
    /// wall-law @p traction where it is not null.
    void refresh_walls(ParticleSet<dim> &P, std::array<std::vector<double>, dim> *traction) const;
    /// The images' fluid-neighbour counts from their sources (the probes'
    /// water criterion reads them).
    void copy_neighbour_counts(ParticleSet<dim> &P) const;

    /// Image particles [begin(), P.size()) (none without periodic x).
    std::size_t begin() const { return images_begin; }

  private:
    PeriodicX                  period_;
    std::size_t                images_begin = 0;
    std::vector<std::uint32_t> image_source; ///< index of the particle each image copies
    std::vector<double>        image_shift;  ///< x(image) - x(source), m
    std::vector<std::uint32_t> wall_images;  ///< images of walls, offsets from images_begin
  };

  extern template class PeriodicImages<2>;
  extern template class PeriodicImages<3>;
} // namespace tsunamix::sph
