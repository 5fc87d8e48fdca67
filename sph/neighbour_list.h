#pragma once
/**
 * @file neighbour_list.h
 * Cell-linked list and cached Verlet pair list.
 *
 * build() sorts the particles by cell (x is the slowest cell index, so every
 * vertical column of cells is one contiguous range of particles), drops the
 * particles marked gone, and stores for every particle the indices of the
 * particles within the list radius 2 l + skin (CSR layout):
 *  - a fluid particle lists every fluid and wall particle,
 *  - a wall particle lists the fluid particles only (for the wall state).
 * The list stays valid while no particle moved more than skin/2 since the
 * build (needs_rebuild()). The pair loops themselves apply the exact
 * cut-off r < 2 l, so the pairs they see are exactly those of brute force.
 */
#include <cstdint>
#include <iosfwd>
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
    /// Sort @p particles by cell, compact away gone particles and build the lists.
    void build(ParticleSet<dim> &particles, double list_radius);

    /// True once some particle moved more than @p skin / 2 since the last build.
    bool needs_rebuild(const ParticleSet<dim> &particles, double skin) const;

    /// Particles [begin, end) that were, at build time, in cell columns
    /// overlapping x in [x_low, x_high] (widened by one cell for the drift).
    std::pair<std::size_t, std::size_t> x_range(double x_low, double x_high) const;

    void save(std::ostream &out) const;
    void load(std::istream &in);

    std::size_t n_pairs() const { return neighbours.size(); }
    unsigned    n_builds() const { return builds; }

    std::vector<std::uint64_t> offsets;    ///< CSR: neighbours of i are [offsets[i], offsets[i+1])
    std::vector<std::uint32_t> neighbours; ///< particle indices

  private:
    double                               cell_size = 0;
    Vec<dim>                             origin{};
    std::array<long, dim>                n_cells{};
    std::vector<std::uint32_t>           cell_start; ///< particles of cell c: [cell_start[c], cell_start[c+1])
    std::array<std::vector<double>, dim> x_at_build;
    unsigned                             builds = 0;
  };

  extern template class NeighbourList<2>;
  extern template class NeighbourList<3>;
} // namespace tsunamix::sph
