#pragma once
/**
 * @file particle_output.h
 * Particle snapshots for ParaView: one HDF5 file per snapshot
 * (fields/particles_NNNNNN.h5), written collectively by all MPI ranks with
 * MPI-IO (every rank writes its owned particles as one hyperslab, in rank
 * order), and one XDMF 3 file (fields/particles.xmf, written by rank 0)
 * holding the temporal collection of Polyvertex grids that point into them.
 * 2D runs are written in the x-z plane of 3D space (y = 0).
 */
#include <mpi.h>

#include <string>
#include <vector>

#include "sph/particles.h"

namespace tsunamix::sph
{
  class ParticleFieldWriter
  {
  public:
    struct Entry
    {
      double      time;
      std::string file;
      std::size_t n;
    };

    /// Write the live particles among [0, @p n_owned) of @p P on every rank
    /// of @p comm at @p time into @p directory. Collective.
    template <int dim>
    void write(const std::string &directory, double time, const ParticleSet<dim> &P,
               std::size_t n_owned, MPI_Comm comm);

    const std::vector<Entry> &entries() const { return series; }
    void set_entries(std::vector<Entry> e) { series = std::move(e); }

  private:
    void write_xdmf(const std::string &directory) const;
    std::vector<Entry> series;
  };
} // namespace tsunamix::sph
