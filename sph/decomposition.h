#pragma once
/**
 * @file decomposition.h
 * Domain decomposition of the SPH particles over MPI ranks with Trilinos'
 * Zoltan (recursive coordinate bisection on weighted particle positions),
 * halo queries on the kept cuts, and particle migration.
 *
 * This is the load-balancing layer of MPI-parallel SPH (docs/theory.md, Parallel SPH): a
 * partition that balances the weights, the boxes of the parts for halo
 * selection (which ranks must see a particle within a distance h), and the
 * exchange that moves every particle to its new owner, and the halo: which
 * owned particles each rank sends as ghosts, refreshed every step.
 * Used by SphSystem; see docs/performance.md ("MPI").
 */
#include <mpi.h>

#include <array>
#include <cstdint>
#include <utility>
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

    /// Fraction of the total weight each rank's part should get (sums to 1),
    /// used by the next partition(); default: equal.
    void set_part_sizes(const std::vector<float> &fractions);

    /// Rank whose part contains @p x (after partition()).
    int owner(const std::array<double, 3> &x) const;

    /// Box [lo, hi] of the part of rank @p r (after partition(); unbounded
    /// sides are +-DBL_MAX).
    std::pair<std::array<double, 3>, std::array<double, 3>> box(int r) const;

    int rank() const { return my_rank; }
    int n_ranks() const { return size; }

  private:
    MPI_Comm       comm;
    int            dim, my_rank = 0, size = 1;
    Zoltan_Struct *zz = nullptr;
  };

  /// Send every particle i to rank @p destination[i]; the particles that
  /// arrive are ordered by source rank, then by their order there. Collective;
  /// with @p neighbours, every destination must be one of them (and the
  /// relation symmetric): point-to-point with those ranks only.
  template <int dim>
  void migrate(ParticleSet<dim> &particles, const std::vector<int> &destination, MPI_Comm comm,
               const std::vector<int> *neighbours = nullptr);

  /**
   * Ghost (halo) exchange plan: the owned particles every rank sends to each
   * other rank, and where the copies it receives are stored (appended after
   * its owned particles, in source-rank order). Built at every pair-list
   * rebuild; update() then refreshes chosen fields of the same ghosts every
   * step with point-to-point messages between neighbouring ranks only.
   */
  class Halo
  {
  public:
    /// @p send[r]: local indices to send to rank r (r = own rank: empty).
    /// @p neighbours: the ranks that may send to or receive from this one (a
    /// symmetric relation; every non-empty send[r] among them), so that the
    /// ghost send is point-to-point; nullptr (on every rank): any rank, by
    /// MPI_Alltoallv.
    void setup(std::vector<std::vector<std::uint32_t>> send, MPI_Comm comm,
               const std::vector<int> *neighbours = nullptr);

    /// Send the full state of the listed particles and append what arrives
    /// to @p P (one MPI_Alltoallv of whole records). Collective.
    template <int dim>
    void append_ghosts(ParticleSet<dim> &P);

    /// Copy @p fields[f][i] of every sent particle into its ghosts. Collective
    /// among neighbouring ranks.
    void update(const std::vector<double *> &fields);

    /// The same plan restricted to the sent/received particles whose kind
    /// satisfies @p keep (both sides see the same kinds). Not collective.
    template <typename Keep>
    Halo subset(const std::vector<std::uint8_t> &kind, Keep &&keep) const
    {
      Halo h;
      h.comm = comm;
      h.send.resize(send.size());
      h.recv.resize(recv.size());
      for (std::size_t r = 0; r < send.size(); ++r)
        {
          for (const auto i : send[r])
            if (keep(kind[i]))
              h.send[r].push_back(i);
          for (const auto i : recv[r])
            if (keep(kind[i]))
              h.recv[r].push_back(i);
        }
      return h;
    }

    int         n_neighbours() const; ///< ranks this rank sends to or receives from
    double      bytes_sent = 0;       ///< cumulative, by update() and append_ghosts()

  private:
    MPI_Comm                                comm = MPI_COMM_NULL;
    bool                                    sparse = false;
    std::vector<int>                        neighbours;
    std::vector<std::vector<std::uint32_t>> send, recv;
    std::vector<double>                     send_buffer, recv_buffer;
  };

  /// max over ranks / mean of @p local_work. Collective.
  double imbalance(double local_work, MPI_Comm comm);
} // namespace tsunamix::sph
