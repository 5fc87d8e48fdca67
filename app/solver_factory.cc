#include "app/solver_factory.h"

#include <mpi.h>

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "common/errors.h"
#include "geometry/structure_geometry.h"
#include "sph/size_estimate.h"
#include "sph/sph_solver.h"

#if defined(TSUNAMIX_HAVE_SWE) && __has_include("swe/swe_solver.h")
#  include "coupling/coupled_solver.h"
#  include "swe/swe_solver.h"
#  define TSUNAMIX_SWE_AVAILABLE 1
#endif

namespace tsunamix::app
{
  namespace
  {
    double available_memory()
    {
      std::ifstream in("/proc/meminfo");
      std::string   key;
      double        kb = 0;
      while (in >> key >> kb)
        {
          if (key == "MemAvailable:")
            return kb * 1024.0;
          in.ignore(256, '\n');
        }
      return 0; // unknown: no check
    }

    int ranks_on_this_node()
    {
      MPI_Comm node;
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
      int on_node = 1;
      MPI_Comm_size(node, &on_node);
      MPI_Comm_free(&node);
      return on_node;
    }

    /// The SWE's cells over [-L, Channel length] (coupled: over the whole
    /// channel too, in one dimension less): the SWE may be absent from the
    /// build, so its estimate lives here.
    double swe_cells(const RunParameters &prm)
    {
      const auto  &db      = prm.dam_break;
      const double h       = prm.swe.cell_size;
      const int    swe_dim = prm.mode == Mode::coupled ? prm.dimension - 1 : prm.dimension;
      return (db.reservoir_length + db.channel_length) / h *
             (swe_dim == 2 ? std::max(1.0, db.channel_width / h) : 1.0);
    }
  } // namespace

  std::string SizeEstimate::describe() const
  {
    std::ostringstream s;
    s << std::setprecision(3);
    if (particles > 0)
      s << particles << " particles";
    if (cells > 0)
      s << (particles > 0 ? ", " : "") << cells << " cells";
    s << ", about " << bytes_per_node / 1048576.0 << " MiB on this node";
    if (available > 0)
      s << " of " << available / 1048576.0 << " MiB available";
    return s.str();
  }

  std::optional<coupling::Overlap> run_overlap(const RunParameters &prm)
  {
#ifdef TSUNAMIX_SWE_AVAILABLE
    if (prm.mode == Mode::coupled)
      return coupling::Overlap::from(prm);
#endif
    (void)prm;
    return std::nullopt;
  }

  SizeEstimate estimate_size(const RunParameters &prm,
                             const std::optional<coupling::Overlap> &overlap)
  {
    SizeEstimate  e;
    RunParameters prm_sph = prm;
#ifdef TSUNAMIX_SWE_AVAILABLE
    if (prm.mode == Mode::coupled)
      {
        // the SPH covers [x_i, Channel length] only, the SWE [-L, x_R]
        const auto p_sph = coupling::sph_parameters(prm, *overlap);
        prm_sph.dam_break.reservoir_length = std::max(0.0, p_sph.dam_break.reservoir_length);
      }
#endif
    const int on_node = ranks_on_this_node();
    if (prm.mode != Mode::swe)
      {
        const sph::SizeEstimate s = sph::estimate_size(prm_sph, on_node);
        e.particles               = s.particles;
        e.bytes_per_node          = s.bytes_per_node;
      }
    if (prm.mode != Mode::sph)
      {
        e.cells = swe_cells(prm);
        e.bytes_per_node += e.cells * 3000.0;
      }
    e.available = available_memory();
    return e;
  }

  std::unique_ptr<Solver> make_solver(const RunParameters &prm, const int n_ranks,
                                      const std::optional<coupling::Overlap> &overlap)
  {
    if (prm.periodic_channel.enabled && n_ranks > 1)
      throw InputError(prm.case_file + ": Periodic channel/Enabled = true: periodic x needs "
                       "1 MPI rank (this run has " + std::to_string(n_ranks) +
                       "); run without mpirun, with threads (SPH/Threads)");
    if (prm.mode == Mode::sph)
      return sph::make_solver(prm, MPI_COMM_WORLD, geometry::make_structure_sites(prm)); // any ranks
    if (prm.mode == Mode::swe)
      {
#ifdef TSUNAMIX_SWE_AVAILABLE
        return swe::make_solver(prm, MPI_COMM_WORLD, geometry::make_structure_footprint(prm));
#else
        throw InputError("Mode = swe: this build has no shallow-water solver yet");
#endif
      }
#ifdef TSUNAMIX_SWE_AVAILABLE
    return coupling::make_solver(prm, MPI_COMM_WORLD, *overlap, geometry::make_structure_sites);
#else
    throw InputError("Mode = coupled: this build has no shallow-water solver "
                     "(configure with TSUNAMIX_WITH_SWE=ON)");
#endif
  }
} // namespace tsunamix::app
