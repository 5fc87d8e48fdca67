// SWE throughput: DoF-stage updates per second for the 1D and 2D dam break
// (the shallow-water performance anchor, docs/performance.md), with the error at that resolution.
//
//   mpirun -np 2 build/bench/bench_swe [1d|2d|channel] [cells]
//
//   1d       Ritter: [0,10] m (dam at 5 m, written here as [-5,5] with the
//            dam at 0), d0 = 0.005 m, dry downstream, t = 6 s, 6400 cells =
//            6401 Q1 DoFs, SSPRK(3,3), CFL 0.9.
//   2d       the same Ritter problem in a 10 m x 0.5 m plan-view channel,
//            cells of 1 cm (1000 x 50), t = 2 s.
//   channel  64 m channel (50 m reservoir, d0 = 0.4 m, 14 m channel with
//            h0 = 0.05 m, open end) at 1 cm cells for 40 s.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/analytic.h"
#include "swe/solver_impl.h"

using namespace tsunamix;

namespace
{
  template <int dim>
  void run(RunParameters p, const double T, const bool ritter, const char *label)
  {
    int rank = 0, n_ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
    swe::SweSolver<dim> s(p, MPI_COMM_WORLD);
    const auto          t0 = std::chrono::steady_clock::now();
    s.prepare();
    const auto t1 = std::chrono::steady_clock::now();
    while (s.time() < T - 1e-14)
      s.advance(std::min(s.stable_time_step(), T - s.time()));
    const auto   t2   = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(t2 - t1).count();
    const auto  &w    = s.work();
    double       err = 0, err_abs = 0;
    if (ritter)
      {
        analytic::Ritter r(p.dam_break.impoundment_depth);
        const auto       e = s.l1_error([&](double x) { return r.depth(x, T); });
        err                = e.first / e.second;
        err_abs            = e.first;
      }
    const auto m = s.mass_balance();
    if (rank == 0)
      std::printf("%-8s ranks %d  dofs %llu  cells %llu  steps %llu  setup %.3f s  run %.3f s  "
                  "DoF-stage updates/s %.4g  cell-updates/s %.4g  L1 rel %.4e  L1 abs %.4e "
                  "m^%d  mass imbalance %.2e\n",
                  label, n_ranks, (unsigned long long)s.graph().n_global_dofs,
                  (unsigned long long)s.graph().n_global_cells, w.steps,
                  std::chrono::duration<double>(t1 - t0).count(), wall,
                  w.dof_stage_updates / wall, w.cell_updates / wall, err, err_abs, dim + 1,
                  (m.current - m.initial - m.inflow + m.outflow) / m.initial);
  }
} // namespace

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  const std::string which = argc > 1 ? argv[1] : "1d";
  RunParameters     p;
  p.mode                        = Mode::swe;
  p.dam_break.reservoir_length  = 5;
  p.dam_break.channel_length    = 5;
  p.dam_break.impoundment_depth = 0.005;
  p.dam_break.still_water_depth = 0.0;
  p.dam_break.open_end          = false;
  p.swe.cfl_number              = 0.9;
  p.swe.dry_depth               = 1e-9;
  if (which == "1d")
    {
      p.dimension     = 1;
      p.swe.cell_size = 10.0 / (argc > 2 ? std::atof(argv[2]) : 6400);
      run<1>(p, 6.0, true, "1d");
    }
  else if (which == "2d")
    {
      p.dimension                 = 2;
      p.dam_break.channel_width   = 0.5;
      p.swe.cell_size             = 10.0 / (argc > 2 ? std::atof(argv[2]) : 1000);
      run<2>(p, 2.0, true, "2d");
    }
  else
    {
      p.dimension                   = 1;
      p.dam_break.reservoir_length  = 50;
      p.dam_break.channel_length    = 14;
      p.dam_break.impoundment_depth = 0.4;
      p.dam_break.still_water_depth = 0.05;
      p.dam_break.open_end          = true;
      p.swe.right_boundary          = "outflow";
      p.swe.dry_depth               = 1e-6;
      p.swe.cell_size               = argc > 2 ? std::atof(argv[2]) : 0.01;
      run<1>(p, 40.0, false, "channel");
    }
  MPI_Finalize();
  return 0;
}
