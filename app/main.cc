// tsunamix: command line entry point (CONTRACT §2).
#include <CLI/CLI.hpp>
#include <mpi.h>

#include <iostream>

#include "common/version.h"
#include "app/driver.h"
#include "app/parameters.h"
#include "common/errors.h"

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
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
