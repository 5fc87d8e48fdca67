#pragma once
/**
 * @file neighbour_list.h
 * Cell-linked list and cached Verlet pair list, for one MPI rank's owned
 * particles [0, n_owned) and the ghost (halo) particles appended after them.
 *
 * sort() orders the owned particles by cell (x is the slowest cell index, so
 * every vertical column of cells is one contiguous range, used by x_range())
 * and may drop the particles marked gone. build() bins owned and ghost
 * particles and stores for every owned particle the particles within the
 * list radius 2 l + skin (CSR layout):
 *  - a fluid particle lists every other particle,
 *  - a wall particle lists the non-wall particles only (for the wall state).
 * Both work on the build positions x_build, so a list is a function of the
 * particles' build positions alone. The cells belong to one global lattice
 * and every list is ordered by (cell, global particle id), so the order of
 * the sums in the pair loops, and therefore every bit of the result, is
 * independent of how the particles are stored or distributed over ranks and
 * threads. The list stays valid while no particle moved more
 * than skin/2 from its build position; the pair loops apply the exact
 * cut-off r < 2 l, so the pairs they see are exactly those of brute force.
 */
#include <cstdint>
#include <utility>
#include <vector>

#include "sph/particles.h"
#include "sph/vec.h"

namespace tsunamix::sph
{
  template <int dim>
  class NeighbourList
  {
  public:
    /// Sort all particles of @p P (owned only, no ghosts) by the cell of
    /// x_build; with @p compact, drop the gone ones.
    void sort(ParticleSet<dim> &P, double cell_size, bool compact);

    /// Lists of particles [0, n_owned) against all of @p P, from x_build.
    void build(const ParticleSet<dim> &P, std::size_t n_owned, double list_radius);

    /// True if some owned fluid or buffer particle moved more than @p skin / 2 from x_build.
    bool moved_beyond(const ParticleSet<dim> &P, std::size_t n_owned, double skin) const;

    /// Owned particles [begin, end) that were, at sort time, in cell columns
    /// overlapping x in [x_low, x_high] (widened by one cell for the drift).
    std::pair<std::size_t, std::size_t> x_range(double x_low, double x_high) const;

    std::size_t n_pairs() const { return neighbours.size(); }
    unsigned    n_builds() const { return builds; }
    void        set_builds(unsigned n) { builds = n; }

    std::vector<std::uint64_t> offsets;    ///< CSR: neighbours of i are [offsets[i], offsets[i+1])
    std::vector<std::uint32_t> neighbours; ///< particle indices

  private:
    // column structure of the owned particles at sort time (x_range)
    double                     column_width = 0;
    long                       column_k0    = 0;
    std::vector<std::uint32_t> column_start;
    unsigned                   builds = 0;
  };

  extern template class NeighbourList<2>;
  extern template class NeighbourList<3>;
} // namespace tsunamix::sph
