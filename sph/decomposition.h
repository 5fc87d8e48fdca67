#pragma once
/**
 * @file decomposition.h
 * Domain decomposition of the SPH particles over MPI ranks with Trilinos'
 * Zoltan (recursive coordinate bisection on weighted particle positions),
 * halo queries on the kept cuts, and particle migration.
 *
 * This is the load-balancing layer of MPI-parallel SPH (issue 5): a
 * partition that balances the weights, the boxes of the parts for halo
 * selection (which ranks must see a particle within a distance h), and the
 * exchange that moves every particle to its new owner. SphSystem does not
 * use it yet; see docs/performance.md ("MPI").
 */
#include <mpi.h>

#include <array>
#include <vector>

#include "sph/particles.h"

struct Zoltan_Struct;

namespace tsunamix::sph
{
  class Decomposition
  {
  public:
    /// @p imbalance_tolerance: max/mean of the part weights Zoltan aims at.
    Decomposition(MPI_Comm comm, int dim, double imbalance_tolerance = 1.05);
    ~Decomposition();
    Decomposition(const Decomposition &) = delete;
    Decomposition &operator=(const Decomposition &) = delete;

    /// New owner rank of each local particle (positions @p x as (x, y, z),
    /// unused coordinates 0; @p weight the work of each particle; @p id the
    /// globally unique particle ids). Collective.
    std::vector<int> partition(const std::vector<std::array<double, 3>> &x,
                               const std::vector<float> &weight,
                               const std::vector<std::uint64_t> &id);

    /// Ranks whose part intersects the box [lo, hi] (after partition()).
    std::vector<int> ranks_overlapping(const std::array<double, 3> &lo,
                                       const std::array<double, 3> &hi) const;

    /// Rank whose part contains @p x (after partition()).
    int owner(const std::array<double, 3> &x) const;

    int rank() const { return my_rank; }
    int n_ranks() const { return size; }

  private:
    MPI_Comm       comm;
    int            dim, my_rank = 0, size = 1;
    Zoltan_Struct *zz = nullptr;
  };

  /// Send every particle i to rank @p destination[i]; the particles that
  /// arrive are ordered by source rank, then by their order there. Collective.
  template <int dim>
  void migrate(ParticleSet<dim> &particles, const std::vector<int> &destination, MPI_Comm comm);

  /// max over ranks / mean of @p local_work. Collective.
  double imbalance(double local_work, MPI_Comm comm);
} // namespace tsunamix::sph
