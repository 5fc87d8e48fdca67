#pragma once
/**
 * @file particle_output.h
 * Particle snapshots for ParaView: one HDF5 file per snapshot
 * (fields/particles_NNNNNN.h5) and one XDMF 3 file (fields/particles.xmf)
 * holding the temporal collection of Polyvertex grids that point into them.
 * 2D runs are written in the x-z plane of 3D space (y = 0).
 */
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

    /// Write the live particles of @p P at @p time into @p directory.
    template <int dim>
    void write(const std::string &directory, double time, const ParticleSet<dim> &P);

    const std::vector<Entry> &entries() const { return series; }
    void set_entries(std::vector<Entry> e) { series = std::move(e); }

  private:
    void write_xdmf(const std::string &directory) const;
    std::vector<Entry> series;
  };
} // namespace tsunamix::sph
