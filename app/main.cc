// tsunamix: command line entry point (docs/user_guide.md, The executable).
#include <CLI/CLI.hpp>
#include <mpi.h>

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "common/version.h"
#include "app/driver.h"
#include "app/parameters.h"
#include "common/errors.h"

namespace
{
  /**
   * OpenMP threads that spin while they wait collapse when they share the
   * cores (oversubscribed ranks, a compile beside the run): unless the user
   * chose a wait policy, the executable runs itself again with
   * OMP_WAIT_POLICY=PASSIVE (libgomp reads it when it loads, before main).
   */
  void passive_wait_policy(char **argv)
  {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("TSUNAMIX_NO_REEXEC"))
      return;
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    setenv("TSUNAMIX_NO_REEXEC", "1", 1);
    execv("/proc/self/exe", argv); // returns only on failure: go on spinning
  }

  /**
   * Threads per rank: the cores of this node shared among its ranks (MPI
   * shared-memory split), unless OMP_NUM_THREADS says otherwise (SPH/Threads
   * overrides both later); a warning when ranks x threads exceed the cores.
   */
  void threads_per_rank(const int rank)
  {
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    int on_node = 1, node_rank = 0;
    MPI_Comm_size(node, &on_node);
    MPI_Comm_rank(node, &node_rank);
    MPI_Comm_free(&node);
    const int cores = std::max(1u, std::thread::hardware_concurrency());
    int       threads = omp_get_max_threads();
    if (!std::getenv("OMP_NUM_THREADS"))
      {
        threads = std::max(1, std::min(omp_get_num_procs(), cores / on_node));
        omp_set_num_threads(threads);
      }
    if (rank == 0 && node_rank == 0 && on_node * threads > cores)
      std::cerr << "tsunamix: warning: " << on_node << " MPI ranks x " << threads
                << " OpenMP threads on a node of " << cores
                << " cores: oversubscribed (set OMP_NUM_THREADS or SPH/Threads)\n";
  }
} // namespace

int main(int argc, char **argv)
{
  passive_wait_policy(argv);
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  threads_per_rank(rank);
  int code = 0;
  try
    {
      CLI::App app{"tsunamix: SPH + shallow-water dam-break and tsunami-like wave toolkit"};
      app.set_version_flag("--version", std::string(TSUNAMIX_VERSION));
      app.require_subcommand(1);

      tsunamix::RunOptions run;
      auto *run_cmd = app.add_subcommand("run", "Run a case (.prm file)");
      run_cmd->add_option("case", run.case_file, "Case parameter file (.prm)");
      run_cmd->add_option("-o,--output", run.output_directory,
                          "Output directory (default: Output/Directory of the case)");
      run_cmd->add_option("-s,--set", run.overrides,
                          "Override one parameter: \"Section/Sub/Name=value\" (repeatable)")
        ->take_all();
      run_cmd->add_flag("--overwrite", run.overwrite,
                        "Replace an existing non-empty output directory");
      run_cmd->add_option("--resume", run.resume,
                          "Continue the run that wrote DIR, from DIR/checkpoint");
      run_cmd->add_option("--stop-after", run.stop_after_steps,
                          "Testing aid: checkpoint and stop after N more steps, as on SIGTERM");

      std::string mode = "all";
      auto *params_cmd = app.add_subcommand("params", "Print every parameter with its default "
                                                      "and documentation (.prm syntax)");
      params_cmd->add_option("mode", mode, "sph | swe | coupled (default: all)")
        ->check(CLI::IsMember({"sph", "swe", "coupled", "all"}));

      try
        {
          app.parse(argc, argv);
        }
      catch (const CLI::ParseError &e)
        {
          const int c = app.exit(e);
          MPI_Finalize();
          return c == 0 ? 0 : tsunamix::exit_input_error;
        }

      if (*params_cmd)
        {
          if (rank == 0)
            std::cout << tsunamix::parameter_documentation(mode);
        }
      else if (*run_cmd)
        {
          if (run.case_file.empty() && run.resume.empty())
            throw tsunamix::InputError("run: give a case file (.prm) or --resume DIR/checkpoint");
          code = tsunamix::run_case(run);
        }
    }
  catch (const tsunamix::InputError &e)
    {
      if (rank == 0)
        std::cerr << "tsunamix: input error: " << e.what() << std::endl;
      code = tsunamix::exit_input_error;
    }
  catch (const tsunamix::NumericalFailure &e)
    {
      if (rank == 0)
        std::cerr << "tsunamix: numerical failure: " << e.what() << std::endl;
      code = tsunamix::exit_numerical_failure;
    }
  catch (const std::exception &e)
    {
      std::cerr << "tsunamix: error: " << e.what() << std::endl;
      code = 1;
    }
  MPI_Finalize();
  return code;
}
