#include "app/driver.h"

#include <deal.II/base/config.h>
#include <deal.II/base/revision.h>

#include <hdf5.h>
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/parameters.h"
#include "app/recorder.h"
#include "app/run_log.h"
#include "app/solver_factory.h"
#include "app/structure_report.h"
#include "app/summary.h"
#include "common/coastal.h"
#include "common/errors.h"
#include "common/solver.h"
#include "common/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tsunamix
{
  namespace
  {
    using app::Log;
    using app::Recorder;
    using app::wall_clock;

    volatile std::sig_atomic_t stop_requested = 0;
    void on_signal(int) { stop_requested = 1; }

    /// The parameters and the output directory of a run (new or resumed).
    struct RunSetup
    {
      RunParameters prm;
      fs::path      out_dir;
      bool          resuming = false;
    };

    /// Read the parameters; a new run must not overwrite results silently.
    RunSetup setup_run(const RunOptions &opt, const bool root)
    {
      RunSetup r;
      r.resuming = !opt.resume.empty();
      if (r.resuming)
        {
          fs::path ck = fs::path(opt.resume);
          if (ck.filename() != "checkpoint")
            ck /= "checkpoint";
          r.out_dir = ck.parent_path();
          if (r.out_dir.empty())
            r.out_dir = ".";
          if (!fs::is_regular_file(r.out_dir / "run.prm"))
            throw InputError("--resume " + opt.resume + ": " + (r.out_dir / "run.prm").string() +
                             " is missing (not a tsunamix output directory)");
          r.prm = read_parameters((r.out_dir / "run.prm").string(), opt.overrides);
          return r;
        }
      r.prm     = read_parameters(opt.case_file, opt.overrides);
      r.out_dir = opt.output_directory.empty() ? fs::path(r.prm.output.directory) :
                                                 fs::path(opt.output_directory);
      int refuse = 0;
      if (root && fs::exists(r.out_dir))
        {
          if (!fs::is_directory(r.out_dir))
            refuse = 2;
          else if (!fs::is_empty(r.out_dir))
            refuse = opt.overwrite ? 0 : 1;
        }
      MPI_Bcast(&refuse, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (refuse == 1)
        throw InputError("output directory '" + r.out_dir.string() +
                         "' exists and is not empty: nothing was written; choose another "
                         "with -o, or pass --overwrite to replace it");
      if (refuse == 2)
        throw InputError("output path '" + r.out_dir.string() + "' exists and is not a directory");
      return r;
    }

    /// Empty (with --overwrite) or create the output directory; write run.prm.
    void create_output_directory(const RunSetup &r, const RunOptions &opt, const bool root)
    {
      if (root)
        {
          if (opt.overwrite && fs::exists(r.out_dir))
            for (const auto &e : fs::directory_iterator(r.out_dir))
              fs::remove_all(e.path());
          fs::create_directories(r.out_dir / "fields");
          std::ofstream(r.out_dir / "run.prm") << r.prm.effective_prm;
        }
      MPI_Barrier(MPI_COMM_WORLD);
    }
    /// The progress line: time, share done, steps/s, dt, ETA.
    std::string progress_line(const double tn, const double end_time, const double rate,
                              const double dt, const double sim_rate)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(3) << "t = " << tn << " s  (" << std::setprecision(1)
        << 100.0 * tn / end_time << " %)  " << std::setprecision(0) << rate << " steps/s  dt "
        << std::scientific << std::setprecision(2) << dt << "  ETA "
        << app::format_seconds((end_time - tn) / std::max(sim_rate, 1e-30));
      return s.str();
    }

    /// The one time loop of every mode: steps to the next event (sample,
    /// snapshot, end), progress, periodic checkpoints, SIGTERM/SIGINT.
    /// Returns true if the run was interrupted (checkpoint written).
    bool time_loop(Solver &solver, Recorder &rec, const RunParameters &prm,
                   const RunOptions &opt, Log &log)
    {
      auto        &state      = rec.state;
      const double end_time   = prm.end_time;
      const double loop_start = wall_clock() - state.loop_wall_seconds;
      double       last_progress = 0, last_log = wall_clock(), last_checkpoint = wall_clock();
      const auto   work_at_start = solver.work();
      const double wall_at_start = wall_clock();
      const double eps           = 1e-12 * std::max(1.0, end_time);
      long         steps_this_run = 0;
      try
        {
          while (solver.time() < end_time - eps)
            {
              const double t  = solver.time();
              double       dt = solver.stable_time_step();
              if (!(dt > 1e-12) || !std::isfinite(dt))
                throw NumericalFailure("time step collapsed to " + std::to_string(dt) +
                                       " s (CFL collapse)");
              const double t_gauge = rec.next_gauge_time();
              const double t_vel   = rec.next_velocity_time();
              const double t_field = rec.next_field_time();
              const double t_event = std::min({t_gauge, t_vel, t_field, end_time});
              if (t + dt >= t_event - eps)
                dt = t_event - t;
              solver.advance(dt);
              ++state.steps;
              state.min_dt = std::min(state.min_dt, dt);
              state.max_dt = std::max(state.max_dt, dt);
              const double tn = solver.time();
              if (tn >= t_gauge - eps)
                rec.sample_gauges(tn);
              if (tn >= t_vel - eps)
                rec.sample_velocity(tn);
              if (tn >= t_field - eps)
                rec.sample_fields();

              const double now = wall_clock();
              state.loop_wall_seconds = now - loop_start;
              if (now - last_progress > 0.5 || tn >= end_time - eps)
                {
                  const double elapsed = now - wall_at_start;
                  const double rate =
                    (solver.work().steps - work_at_start.steps) / std::max(elapsed, 1e-9);
                  const double sim_rate = tn / std::max(state.loop_wall_seconds, 1e-9);
                  const bool to_file = now - last_log >= 10.0;
                  if (to_file)
                    last_log = now;
                  log.progress(progress_line(tn, end_time, rate, dt, sim_rate), to_file);
                  last_progress = now;
                }
              int stop = stop_requested;
              if (opt.stop_after_steps > 0 && ++steps_this_run >= opt.stop_after_steps)
                stop = 1;
              MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
              int want_ckpt = prm.output.checkpoint_interval > 0 &&
                              now - last_checkpoint >= prm.output.checkpoint_interval;
              MPI_Bcast(&want_ckpt, 1, MPI_INT, 0, MPI_COMM_WORLD);
              if (want_ckpt || stop)
                {
                  rec.checkpoint();
                  last_checkpoint = now;
                }
              if (stop)
                return true;
            }
        }
      catch (const NumericalFailure &e)
        {
          log.finish_progress();
          std::ostringstream s;
          s << e.what() << " at step " << state.steps + 1 << ", t = " << solver.time()
            << " s; the last checkpoint (if any) is kept in " << rec.checkpoint_dir().string();
          log.line("numerical failure: " + s.str());
          throw NumericalFailure(s.str());
        }
      return false;
    }

    /// The first lines of log.txt: versions, ranks, threads, the case.
    void log_header(Log &log, const RunOptions &opt, const RunParameters &prm,
                    const fs::path &out_dir, const bool resuming, const int n_ranks)
    {
      std::ostringstream s;
      s << "tsunamix " << TSUNAMIX_VERSION << " | deal.II " << DEAL_II_PACKAGE_VERSION
        << " | HDF5 " << H5_VERS_MAJOR << "." << H5_VERS_MINOR << "." << H5_VERS_RELEASE
        << " | MPI ranks " << n_ranks << " | threads per rank " << omp_get_max_threads()
        << " | OpenMP wait " << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "?");
      log.line(s.str());
      log.line(std::string(resuming ? "resuming " : "case ") +
               (resuming ? opt.resume : (opt.case_file.empty() ? "(defaults)" : opt.case_file)) +
               " | mode " + std::string(mode_name(prm.mode)) + " | dimension " + std::to_string(prm.dimension) +
               " | end time " + std::to_string(prm.end_time) + " s | output " + out_dir.string());
      if (prm.geometry == Geometry::bathymetry)
        {
          // a gauge off the bed's extent reads 0: say so (the seed's default
          // positions lie mostly outside a coastal domain)
          const auto bed = coastal::Bed::read(prm);
          for (std::size_t k = 0; k < prm.gauges.names.size(); ++k)
            {
              const double x = prm.gauges.positions[k];
              if (x < bed.x_min() || x > bed.x_max())
                log.line("warning: gauge " + prm.gauges.names[k] + " at x = " + number_text(x) +
                         " m lies outside the extent of Bathymetry/File [" +
                         number_text(bed.x_min()) + ", " + number_text(bed.x_max()) +
                         "] m: it reads 0 (set Gauges/Names and Positions for this domain)");
            }
        }
    }

    /// The structures' peaks and design checks, the pressure probes' faces
    /// and summary.json. Collective.
    json write_summary(Solver &solver, const Recorder &rec, const RunParameters &prm,
                       const fs::path &out_dir, const bool root, const int n_ranks,
                       const double setup_seconds, Log &log)
    {
      const auto &S          = prm.structures;
      json        structures = root && !S.names.empty() ?
                                 app::structure_peaks(out_dir / "forces.csv", S.peak_filter_window) :
                                 json::object();
      if (root && !S.names.empty())
        app::design_checks(out_dir, prm, solver.structure_boxes(), structures, log);
      json summary =
        app::make_summary(solver, prm, rec.state, n_ranks, setup_seconds, structures);
      if (!S.probe_names.empty())
        {
          // which face each probe reads (docs/theory.md, "Pressure probes")
          const auto &points  = rec.pressure_probe_points();
          const auto  normals = solver.probe_normals(points); // collective
          json        probes  = json::object();
          for (std::size_t k = 0; k < points.size() && k < normals.size(); ++k)
            probes[S.probe_names[k]] = {{"position", points[k]}, {"face_normal", normals[k]}};
          summary["pressure_probes"] = probes;
        }
      if (root)
        std::ofstream(out_dir / "summary.json") << summary.dump(2) << "\n";
      return summary;
    }

    /// The last lines of log.txt: ranks, threads, load balance (without its
    /// history: that stays in summary.json), time per stage, throughput and
    /// where the results are.
    void log_footer(Log &log, const json &summary, const Solver &solver, const Recorder &rec,
                    const RunParameters &prm, const fs::path &out_dir)
    {
      const json &st = summary.at("solver");
      for (const char *key : {"stage_seconds", "load_imbalance", "halo"})
        if (st.contains(key))
          {
            json v = st[key];
            if (v.contains("history_build_predicted_measured_repartitioned"))
              {
                log.file_only("load_imbalance history [build, predicted, measured, "
                              "repartitioned]: " +
                              v["history_build_predicted_measured_repartitioned"].dump());
                v.erase("history_build_predicted_measured_repartitioned");
              }
            log.line(std::string(key) + ": " + v.dump());
          }
      const auto        &w            = solver.work();
      const double       loop_seconds = rec.state.loop_wall_seconds;
      std::ostringstream s;
      s << std::setprecision(4) << "done: " << w.steps << " steps in " << loop_seconds << " s";
      if (w.particle_steps > 0)
        s << " | " << w.particle_steps / loop_seconds << " particle-steps/s | "
          << w.interactions / loop_seconds << " interactions/s";
      if (w.cell_updates > 0)
        s << " | " << w.cell_updates / loop_seconds << " cell-updates/s";
      log.line(s.str());
      log.line("results:   " + fs::absolute(out_dir).string() +
               " (gauges.csv, discharge.csv, mass.csv, front.csv, profile.csv, summary.json" +
               std::string(prm.structures.names.empty() ? "" : ", forces.csv, design_stations.csv") +
               (prm.structures.probe_names.empty() ? "" : ", pressures.csv") +
               (prm.geometry == Geometry::bathymetry ? ", runup.csv" : "") + ")");
      log.line("ParaView:  " + (fs::absolute(rec.fields()) / solver.field_index()).string());
      log.line("plots:     python3 scripts/plot_run.py " + out_dir.string());
    }
  } // namespace

  int run_case(const RunOptions &opt)
  {
    int rank = 0, n_ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
    const bool root = rank == 0;

    const RunSetup      setup   = setup_run(opt, root);
    const RunParameters &prm    = setup.prm;
    const fs::path      &out_dir = setup.out_dir;
    const bool           resuming = setup.resuming;
    // What the machine cannot hold is bad input, refused before anything is
    // allocated (a slip of the finger: Reservoir length = 1e6).
    const auto              overlap = app::run_overlap(prm);
    const app::SizeEstimate size    = app::estimate_size(prm, overlap);
    if (!(size.bytes_per_node < 1e18) ||
        (size.available > 0 && size.bytes_per_node > 0.9 * size.available))
      throw InputError("the run would need " + size.describe() +
                       ": refused (coarsen SPH/Particle spacing or SWE/Cell size, shorten the "
                       "domain, or run on more nodes)");
    // The solver first: an input error it finds (boundary type, mesh file, ...)
    // must leave no output directory behind.
    auto solver = app::make_solver(prm, n_ranks, overlap);
    if (!prm.structures.undisturbed_flow.empty() && !prm.structures.names.empty())
      app::undisturbed_stations(prm, solver->structure_boxes()); // its run and gauges exist
    if (!resuming)
      create_output_directory(setup, opt, root);

    Log log((out_dir / "log.txt").string(), root, resuming);
    log_header(log, opt, prm, out_dir, resuming, n_ranks);
    log.line("estimate: " + size.describe());
    if (prm.sph.threads > 0)
      omp_set_num_threads(prm.sph.threads);

    Recorder     rec(*solver, prm, out_dir, resuming, root);
    const double t_setup = wall_clock();
    if (resuming)
      {
        rec.read_checkpoint();
        // the sample counts in the checkpoint follow the intervals it was
        // written with: an interval edited in run.prm since would put the
        // next sample before the checkpoint's time, and the loop would step
        // back in time to reach it
        const double t = solver->time(), eps = 1e-12 * std::max(1.0, prm.end_time);
        const std::pair<double, const char *> next[] = {
          {rec.next_gauge_time(), "Gauges/Output interval"},
          {rec.next_velocity_time(), "Gauges/Velocity profile interval"},
          {rec.next_field_time(), "Output/Field interval"}};
        for (const auto &[when, name] : next)
          if (when < t - eps)
            throw InputError("--resume " + opt.resume + ": " + name + " in " +
                             (out_dir / "run.prm").string() + " differs from the run's that wrote "
                             "the checkpoint (its next sample would fall at t = " + number_text(when) +
                             " s, before the checkpoint's t = " + number_text(t) +
                             " s): restore the value the run started with");
      }
    else
      solver->prepare();
    const double setup_seconds = wall_clock() - t_setup;
    log.line("set-up " + std::to_string(setup_seconds) + " s | " + solver->sizes().dump());
    rec.open_files();
    if (!resuming)
      {
        const double t0 = solver->time();
        rec.sample_gauges(t0);
        rec.sample_velocity(t0);
        rec.sample_fields();
        rec.checkpoint(); // there is always a checkpoint to go back to
      }

    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    const bool interrupted = time_loop(*solver, rec, prm, opt, log);
    log.finish_progress();
    if (interrupted)
      {
        log.line("interrupted at t = " + std::to_string(solver->time()) +
                 " s; checkpoint written; continue with: tsunamix run --resume " +
                 rec.checkpoint_dir().string());
        return 130;
      }
    if (!rec.state.profile_written)
      rec.write_profile(solver->time());
    rec.checkpoint();

    const json summary =
      write_summary(*solver, rec, prm, out_dir, root, n_ranks, setup_seconds, log);
    log_footer(log, summary, *solver, rec, prm, out_dir);
    return 0;
  }
} // namespace tsunamix
