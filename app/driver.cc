#include "common/version.h"
#include "app/driver.h"

#include <deal.II/base/revision.h>
#include <deal.II/base/config.h>

#include <hdf5.h>
#include <mpi.h>
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/parameters.h"
#include "common/binary_io.h"
#include "common/errors.h"
#include "common/solver.h"
#include "coupling/overlap.h"
#include "geometry/structure_geometry.h"
#include "sph/sph_solver.h"

#if defined(TSUNAMIX_HAVE_SWE) && __has_include("swe/swe_solver.h")
#  include "coupling/coupled_solver.h"
#  include "swe/swe_solver.h"
#  define TSUNAMIX_SWE_AVAILABLE 1
#endif

namespace fs = std::filesystem;
using nlohmann::json;

namespace tsunamix
{
  namespace
  {
    /// A plan-view run (Mode = swe, Dimension = 2): structures are holes with 3D
    /// surfaces, their loads whole (N, N m) with the 3D columns
    bool plan_view(const RunParameters &prm) { return prm.mode == "swe" && prm.dimension == 2; }

    volatile std::sig_atomic_t stop_requested = 0;
    void on_signal(int) { stop_requested = 1; }

    double wall_clock()
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
    }

    /// Is the user's screen at the other end of stdout? Under mpirun the
    /// ranks' stdout is whatever Open MPI made of it (a pseudo-terminal even
    /// when mpirun's own output goes to a file), so ask about the stdout of
    /// the launcher (the parent process) instead; a singleton run asks its own.
    bool stdout_is_terminal()
    {
      const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") ||
                            std::getenv("PMIX_RANK");
      if (!launched)
        return isatty(STDOUT_FILENO);
      char        link[512];
      const auto  fd = "/proc/" + std::to_string(getppid()) + "/fd/1";
      const auto  n  = readlink(fd.c_str(), link, sizeof(link) - 1);
      if (n <= 0)
        return false;
      link[n] = '\0';
      const std::string target(link);
      return target.rfind("/dev/pts/", 0) == 0 || target.rfind("/dev/tty", 0) == 0;
    }

    /// Everything printed goes to stdout (rank 0) and to log.txt. The
    /// progress line is rewritten in place on a terminal; elsewhere (a file,
    /// a pipe) it is printed as a line every 10 s.
    class Log
    {
    public:
      Log(const std::string &path, const bool root, const bool append)
        : root(root)
        , terminal(root && stdout_is_terminal())
      {
        if (root)
          file.open(path, append ? std::ios::app : std::ios::trunc);
      }
      void line(const std::string &s)
      {
        if (!root)
          return;
        if (progress_shown)
          {
            std::cout << "\n";
            progress_shown = false;
          }
        std::cout << s << std::endl;
        file << s << std::endl;
      }
      void progress(const std::string &s, const bool to_file)
      {
        if (!root)
          return;
        if (terminal)
          {
            std::cout << "\r" << s << "\033[K" << std::flush;
            progress_shown = true;
          }
        else if (to_file)
          std::cout << s << std::endl;
        if (to_file)
          file << s << std::endl;
      }
      /// To log.txt only (details the terminal does not need).
      void file_only(const std::string &s)
      {
        if (root)
          file << s << std::endl;
      }
      void finish_progress()
      {
        if (root && progress_shown)
          std::cout << "\n";
        progress_shown = false;
      }

    private:
      bool          root, terminal;
      bool          progress_shown = false;
      std::ofstream file;
    };

    std::string format_seconds(double s)
    {
      if (!std::isfinite(s) || s < 0)
        return "?";
      std::ostringstream o;
      const long        n = std::lround(s);
      if (n >= 3600)
        o << n / 3600 << "h" << std::setw(2) << std::setfill('0') << (n % 3600) / 60 << "m";
      else if (n >= 60)
        o << n / 60 << "m" << std::setw(2) << std::setfill('0') << n % 60 << "s";
      else
        o << n << "s";
      return o.str();
    }

    /// A CSV file that rank 0 appends to; its byte size is checkpointed so a
    /// resumed run truncates it back and ends exactly as an uninterrupted one.
    class CsvFile
    {
    public:
      void open(const std::string &p, const std::string &header, const bool root,
                const std::int64_t resume_size)
      {
        path = p;
        if (!root)
          return;
        if (resume_size >= 0)
          {
            if (fs::exists(path))
              fs::resize_file(path, static_cast<std::uintmax_t>(resume_size));
            out.open(path, std::ios::app);
          }
        else
          {
            out.open(path, std::ios::trunc);
            out << header << "\n";
          }
        out << std::setprecision(10);
        active = true;
      }
      std::ofstream &stream() { return out; }
      std::int64_t size()
      {
        if (!active)
          return -1;
        out.flush();
        return static_cast<std::int64_t>(fs::file_size(path));
      }
      bool is_open() const { return active; }

    private:
      std::string   path;
      std::ofstream out;
      bool          active = false;
    };

    /// The depth must stay above h0 + threshold this long after a crossing
    /// for a sustained arrival (s): about one sample of the seed's 12.5 Hz
    /// sensors, as in scripts/validation/measure.py (sustained_arrivals).
    constexpr double sustained_arrival_hold = 0.1;

    struct GaugeState
    {
      bool   arrived = false;
      double arrival = std::numeric_limits<double>::quiet_NaN(); ///< first crossing (CONTRACT)
      double h_prev  = 0, t_prev = 0;
      /// the current run of samples above the threshold: its interpolated
      /// start and its length in samples (0: below)
      double        run_start = 0;
      std::uint64_t n_above   = 0;
      double        sustained = std::numeric_limits<double>::quiet_NaN(); ///< first run that held
    };

    /// Driver state saved with the solver in checkpoint/state.bin.
    struct DriverState
    {
      std::uint64_t           steps = 0;
      std::uint64_t           n_gauge_samples = 0, n_velocity_samples = 0, n_field_samples = 0;
      std::vector<GaugeState> gauges;
      bool                    profile_written = false;
      double                  profile_time    = std::numeric_limits<double>::quiet_NaN();
      double                  loop_wall_seconds = 0;
      std::map<std::string, std::int64_t> file_sizes;
      double                  min_dt = std::numeric_limits<double>::max(), max_dt = 0;

      json to_json() const
      {
        json g = json::array();
        for (const auto &s : gauges)
          g.push_back({s.arrived, s.arrived ? s.arrival : 0.0, s.h_prev, s.t_prev, s.run_start,
                       s.n_above, std::isnan(s.sustained) ? -1.0 : s.sustained});
        return {{"steps", steps},
                {"n_gauge_samples", n_gauge_samples},
                {"n_velocity_samples", n_velocity_samples},
                {"n_field_samples", n_field_samples},
                {"gauges", g},
                {"profile_written", profile_written},
                {"profile_time", profile_written ? profile_time : 0.0},
                {"loop_wall_seconds", loop_wall_seconds},
                {"file_sizes", file_sizes},
                {"min_dt", min_dt},
                {"max_dt", max_dt}};
      }
      void from_json(const json &j)
      {
        steps              = j.at("steps");
        n_gauge_samples    = j.at("n_gauge_samples");
        n_velocity_samples = j.at("n_velocity_samples");
        n_field_samples    = j.at("n_field_samples");
        gauges.clear();
        for (const auto &g : j.at("gauges"))
          {
            GaugeState s;
            s.arrived = g[0];
            s.arrival = s.arrived ? g[1].get<double>() : std::numeric_limits<double>::quiet_NaN();
            s.h_prev  = g[2];
            s.t_prev  = g[3];
            if (g.size() > 4) // checkpoints before the sustained arrival have 4 entries
              {
                s.run_start = g[4];
                s.n_above   = g[5];
                const double v = g[6];
                s.sustained = v < 0 ? std::numeric_limits<double>::quiet_NaN() : v;
              }
            gauges.push_back(s);
          }
        profile_written   = j.at("profile_written");
        profile_time      = profile_written ? j.at("profile_time").get<double>() :
                                              std::numeric_limits<double>::quiet_NaN();
        loop_wall_seconds = j.at("loop_wall_seconds");
        file_sizes        = j.at("file_sizes").get<std::map<std::string, std::int64_t>>();
        min_dt            = j.at("min_dt");
        max_dt            = j.at("max_dt");
      }
    };

    std::uint64_t fnv1a(const std::string &s)
    {
      std::uint64_t h = 1469598103934665603ull;
      for (const unsigned char c : s)
        {
          h ^= c;
          h *= 1099511628211ull;
        }
      return h;
    }

    constexpr std::uint64_t checkpoint_magic = 0x5453554e414d4958ull; // "TSUNAMIX"

    /// Atomic checkpoint: write state.bin.tmp, flush, rename over state.bin.
    /// Collective: every rank serialises (a distributed solver may gather its
    /// state to rank 0 inside save_checkpoint); rank 0 writes the file.
    void write_checkpoint(const fs::path &dir, const DriverState &state, const Solver &solver,
                          const bool root)
    {
      std::ostringstream payload;
      const std::string  header = state.to_json().dump();
      binary::put(payload, std::uint64_t(header.size()));
      payload << header;
      solver.save_checkpoint(payload);
      if (!root)
        return;
      fs::create_directories(dir);
      const std::string data = payload.str();
      const fs::path    tmp  = dir / "state.bin.tmp";
      {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        binary::put(out, checkpoint_magic);
        binary::put(out, std::uint64_t(data.size()));
        binary::put(out, fnv1a(data));
        out << data;
        out.flush();
        if (!out)
          throw std::runtime_error("cannot write checkpoint " + tmp.string());
      }
      fs::rename(tmp, dir / "state.bin");
    }

    void read_checkpoint(const fs::path &dir, DriverState &state, Solver &solver)
    {
      const fs::path file = dir / "state.bin";
      if (!fs::is_regular_file(file))
        throw InputError("--resume " + dir.string() + ": no checkpoint there (missing " +
                         file.string() + ")");
      std::ifstream in(file, std::ios::binary);
      std::uint64_t magic = 0, size = 0, hash = 0;
      binary::get(in, magic);
      binary::get(in, size);
      binary::get(in, hash);
      if (magic != checkpoint_magic)
        throw InputError("--resume: " + file.string() + " is not a tsunamix checkpoint");
      std::string data(size, '\0');
      in.read(data.data(), static_cast<std::streamsize>(size));
      if (!in || fnv1a(data) != hash)
        throw InputError("--resume: checkpoint " + file.string() +
                         " is corrupt (truncated or checksum mismatch)");
      std::istringstream payload(data);
      std::uint64_t      header_size = 0;
      binary::get(payload, header_size);
      std::string header(header_size, '\0');
      payload.read(header.data(), static_cast<std::streamsize>(header_size));
      try
        {
          state.from_json(json::parse(header));
        }
      catch (const json::exception &e)
        {
          throw InputError("--resume: corrupt checkpoint header: " + std::string(e.what()));
        }
      solver.load_checkpoint(payload);
    }

    /// Coupled mode: the overlap, read and checked once per run (the size
    /// estimate and the solver take it); empty in the other modes.
    std::optional<coupling::Overlap> run_overlap(const RunParameters &prm)
    {
#ifdef TSUNAMIX_SWE_AVAILABLE
      if (prm.mode == "coupled")
        return coupling::Overlap::from(prm);
#endif
      return std::nullopt;
    }

    std::unique_ptr<Solver> make_solver(const RunParameters &prm, const int n_ranks,
                                        const std::optional<coupling::Overlap> &overlap)
    {
      if (prm.periodic_channel.enabled && n_ranks > 1)
        throw InputError(prm.case_file + ": Periodic channel/Enabled = true: periodic x needs "
                         "1 MPI rank (this run has " + std::to_string(n_ranks) +
                         "); run without mpirun, with threads (SPH/Threads)");
      if (prm.mode == "sph")
        return sph::make_solver(prm, MPI_COMM_WORLD, geometry::make_structure_sites(prm)); // any ranks
      if (prm.mode == "swe")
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

    json null_or(const double v)
    {
      return std::isfinite(v) ? json(v) : json(nullptr);
    }
  
    /// What a run will hold, estimated from the parameters before anything
    /// is allocated (user guide, "Size of a run").
    struct SizeEstimate
    {
      double particles = 0, cells = 0; ///< at most, over the run
      double bytes_per_node = 0;       ///< with every rank of this node
      double available = 0;            ///< bytes the node has available now
      std::string describe() const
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
    };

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

    SizeEstimate estimate_size(const RunParameters &prm_in,
                               const std::optional<coupling::Overlap> &overlap)
    {
      SizeEstimate e;
      RunParameters prm = prm_in;
#ifdef TSUNAMIX_SWE_AVAILABLE
      if (prm.mode == "coupled")
        {
          // the SPH covers [x_i, Channel length] only, the SWE [-L, x_R]
          const auto p_sph = coupling::sph_parameters(prm_in, *overlap);
          prm.dam_break.reservoir_length = std::max(0.0, p_sph.dam_break.reservoir_length);
        }
#endif
      const auto  &db = prm.dam_break;
      MPI_Comm     node;
      MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
      int on_node = 1;
      MPI_Comm_size(node, &on_node);
      MPI_Comm_free(&node);
      if (prm.mode != "swe")
        {
          const auto  &s  = prm.sph;
          const double dx = s.particle_spacing;
          const double nl = s.wall_layers > 0 ? s.wall_layers : std::ceil(2 * s.smoothing_length_ratio);
          const auto  &pc  = prm.periodic_channel;
          const double top = pc.enabled ? 2 * pc.depth / dx :
                                          s.wall_height_ratio * db.impoundment_depth / dx;
          const double cols = (pc.enabled ? pc.length :
                                            db.reservoir_length + db.channel_length) / dx +
                              4 * nl + 20;
          const double across = prm.dimension == 3 ? db.channel_width / dx + 2 * nl : 1.0;
          double fluid = pc.enabled ? pc.length * pc.depth / (dx * dx) :
                                      (db.reservoir_length * db.impoundment_depth +
                                       db.channel_length * db.still_water_depth) / (dx * dx);
          if (db.reservoir_end == "inflow")
            {
              // what the inlet can bring in over the run, and its buffer
              const double q = std::max(std::abs(prm.inflow.discharge),
                                        std::abs(prm.inflow.velocity) * prm.inflow.depth);
              fluid += q * prm.end_time / (dx * dx) + 20 * 1.5 * std::max(top, prm.inflow.depth / dx);
            }
          const double walls = cols * nl + 2 * nl * top + (prm.dimension == 3 ? 2 * nl * cols * top / across : 0.0);
          e.particles = (fluid + walls) * across;
          // state ~200 B per particle on every rank at set-up (each builds the
          // whole geometry), pair lists ~60 (2D) / ~400 (3D) neighbours of 4 B
          const double lists = prm.dimension == 3 ? 1700.0 : 300.0;
          e.bytes_per_node = e.particles * (200.0 * on_node + lists + 200.0);
        }
      if (prm.mode != "sph")
        {
          const double h = prm.swe.cell_size;
          const int swe_dim = prm.mode == "coupled" ? prm.dimension - 1 : prm.dimension;
          e.cells = (prm_in.dam_break.reservoir_length + db.channel_length) / h *
                    (swe_dim == 2 ? std::max(1.0, db.channel_width / h) : 1.0);
          e.bytes_per_node += e.cells * 3000.0;
        }
      e.available = available_memory();
      return e;
    }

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

    /**
     * What a run records (CONTRACT §4): the CSV files, the arrival times,
     * the profile, the field snapshots and the checkpoints, from the
     * solver's face. Every sample is collective; rank 0 writes.
     */
    class Recorder
    {
    public:
      Recorder(Solver &solver, const RunParameters &prm, const fs::path &out_dir,
               const bool resuming, const bool root)
        : solver(solver)
        , prm(prm)
        , G(prm.gauges)
        , out_dir(out_dir)
        , fields_dir(out_dir / "fields")
        , ckpt_dir(out_dir / "checkpoint")
        , root(root)
        , resuming(resuming)
        , thresh(prm.dam_break.still_water_depth + prm.gauges.arrival_threshold)
        , velocity_on(prm.gauges.velocity_interval > 0 && prm.mode != "swe")
        , probe_dx(prm.mode == "swe" ? prm.swe.cell_size : prm.sph.particle_spacing)
        , sustained_samples(std::max<std::uint64_t>(
            1, static_cast<std::uint64_t>(
                 std::llround(sustained_arrival_hold / prm.gauges.output_interval))))
      {
        state.gauges.resize(G.names.size());
      }

      DriverState state;

      /// The pressure probes' points (x, y, z; 2D: y = 0), on every rank.
      const std::vector<std::array<double, 3>> &pressure_probe_points() const
      {
        return probe_points;
      }

      /// Open the CSV files (after the state is known: a resume truncates
      /// them back to the checkpoint's sizes).
      void open_files()
      {
        std::string header = "t";
        for (const auto &n : G.names)
          header += "," + n;
        open(gauges_csv, "gauges.csv", header);
        open(discharge_csv, "discharge.csv", header);
        open(mass_csv, "mass.csv", "t,fluid,inflow,outflow");
        open(front_csv, "front.csv", "t,x_front");
        const auto &S = prm.structures;
        if (!S.names.empty())
          {
            std::string h = "t";
            for (const auto &n : S.names)
              for (const char *c : prm.dimension == 3 || plan_view(prm) ?
                                     std::vector<const char *>{"Fx", "Fy", "Fz", "Mx", "My", "Mz"} :
                                     std::vector<const char *>{"Fx", "Fz"})
                h += "," + n + "." + c;
            open(forces_csv, "forces.csv", h);
            // design checks: depth and discharge upstream of each structure
            const auto boxes = solver.structure_boxes();
            std::string hd   = "t";
            for (std::size_t k = 0; k < S.names.size() && k < boxes.size(); ++k)
              {
                design_x.push_back(boxes[k][0] - S.design_station_distance);
                hd += "," + S.names[k] + ".h," + S.names[k] + ".q";
              }
            open(design_csv, "design_stations.csv", hd);
          }
        if (!S.probe_names.empty())
          {
            std::string h = "t";
            for (const auto &n : S.probe_names)
              h += "," + n;
            open(pressures_csv, "pressures.csv", h);
            for (const auto &q : S.probe_points)
              probe_points.push_back(q.size() == 3 ? std::array<double, 3>{q[0], q[1], q[2]} :
                                                     std::array<double, 3>{q[0], 0.0, q[1]});
          }
        velocity_csv.resize(G.names.size());
        if (velocity_on)
          for (std::size_t g = 0; g < G.names.size(); ++g)
            open(velocity_csv[g], "velocity_" + G.names[g] + ".csv", "t,z,u");
      }

      void read_checkpoint() { tsunamix::read_checkpoint(ckpt_dir, state, solver); }

      /// Gauge depths, discharges, mass ledger, front; arrival times; the
      /// profile once the last gauge registers the front.
      void sample_gauges(const double t)
      {
        const auto        h  = solver.depths(G.positions);
        const auto        q  = solver.discharges(G.positions);
        const double      xf = solver.front_position();
        const MassBalance mb = solver.mass_balance();
        // collective on every rank (the files are open on rank 0 only)
        const auto &S     = prm.structures;
        const auto  loads = !S.names.empty() ? solver.structure_loads() :
                                               std::vector<std::array<double, 6>>{};
        const auto  pressures = !S.probe_names.empty() ? solver.pressures(probe_points) :
                                                         std::vector<double>{};
        const auto  h_design = design_x.empty() ? std::vector<double>{} : solver.depths(design_x);
        const auto  q_design =
          design_x.empty() ? std::vector<double>{} : solver.discharges(design_x);
        if (root)
          {
            if (forces_csv.is_open())
              {
                // 2D: Fx, Fz; 3D: Fx, Fy, Fz, Mx, My, Mz (CONTRACT §4)
                std::vector<double> v;
                for (const auto &L : loads)
                  for (int c = 0; c < 6; ++c)
                    if (prm.dimension == 3 || plan_view(prm) || c == 0 || c == 2)
                      v.push_back(L[c]);
                row(forces_csv, t, v);
              }
            if (pressures_csv.is_open())
              row(pressures_csv, t, pressures);
            if (design_csv.is_open())
              {
                std::vector<double> v;
                for (std::size_t k = 0; k < h_design.size(); ++k)
                  {
                    v.push_back(h_design[k]);
                    v.push_back(q_design[k]);
                  }
                row(design_csv, t, v);
              }
            row(gauges_csv, t, h);
            row(discharge_csv, t, q);
            mass_csv.stream() << t << "," << mb.current << "," << mb.inflow << "," << mb.outflow
                              << "\n";
            front_csv.stream() << t << "," << xf << "\n";
          }
        for (std::size_t g = 0; g < h.size(); ++g)
          {
            auto &s = state.gauges[g];
            if (h[g] > thresh && state.n_gauge_samples > 0)
              {
                if (s.n_above == 0)
                  {
                    // linear interpolation between the last sample below and this one
                    const double w = (thresh - s.h_prev) / std::max(h[g] - s.h_prev, 1e-300);
                    s.run_start    = s.t_prev + std::clamp(w, 0.0, 1.0) * (t - s.t_prev);
                  }
                ++s.n_above;
                if (!s.arrived)
                  {
                    s.arrived = true;
                    s.arrival = s.run_start;
                  }
                if (std::isnan(s.sustained) && s.n_above >= sustained_samples)
                  s.sustained = s.run_start;
              }
            else
              s.n_above = 0;
            s.h_prev = h[g];
            s.t_prev = t;
          }
        ++state.n_gauge_samples;
        if (!state.profile_written && !G.names.empty() && state.gauges.back().arrived)
          write_profile(t);
      }

      void sample_velocity(const double t)
      {
        if (velocity_on)
          for (std::size_t g = 0; g < G.names.size(); ++g)
            {
              const auto prof = solver.velocity_profile(G.positions[g]);
              if (root)
                for (const auto &zu : prof)
                  velocity_csv[g].stream() << t << "," << zu[0] << "," << zu[1] << "\n";
            }
        ++state.n_velocity_samples;
      }

      void sample_fields()
      {
        if (prm.output.field_interval > 0)
          solver.write_fields(fields_dir.string());
        ++state.n_field_samples;
      }

      /// Depth along the whole domain, on a grid of the solver's spacing.
      void write_profile(const double t)
      {
        const bool   pc = prm.periodic_channel.enabled; // the period 0 <= x < L
        const double x0 = pc ? 0.0 : -prm.dam_break.reservoir_length;
        const double x1 = pc ? prm.periodic_channel.length : prm.dam_break.channel_length;
        const double dxp = std::max(probe_dx, (x1 - x0) / 20000.0);
        std::vector<double> xs;
        for (double x = x0 + 0.5 * dxp; x < x1; x += dxp)
          xs.push_back(x);
        const auto h = solver.depths(xs);
        if (root)
          {
            std::ofstream p(out_dir / "profile.csv");
            p << "x,h\n" << std::setprecision(10);
            for (std::size_t k = 0; k < xs.size(); ++k)
              p << xs[k] << "," << h[k] << "\n";
          }
        state.profile_written = true;
        state.profile_time    = t;
      }

      /// Next time of each kind of sample (infinity: none).
      double next_gauge_time() const { return next(state.n_gauge_samples, G.output_interval); }
      double next_velocity_time() const
      {
        return velocity_on ? next(state.n_velocity_samples, G.velocity_interval) :
                             std::numeric_limits<double>::infinity();
      }
      double next_field_time() const
      {
        return next(state.n_field_samples, prm.output.field_interval);
      }

      /// Collective: the solver state and the files' sizes, atomically.
      void checkpoint()
      {
        for (auto &[name, file] : files())
          state.file_sizes[name] = file->size();
        write_checkpoint(ckpt_dir, state, solver, root);
      }

      const fs::path &checkpoint_dir() const { return ckpt_dir; }
      const fs::path &fields() const { return fields_dir; }

    private:
      static double next(const std::uint64_t n, const double interval)
      {
        return interval > 0 ? n * interval : std::numeric_limits<double>::infinity();
      }
      void open(CsvFile &f, const std::string &name, const std::string &header)
      {
        std::int64_t size = -1;
        if (resuming)
          {
            const auto it = state.file_sizes.find(name);
            size          = it == state.file_sizes.end() ? 0 : it->second;
          }
        f.open((out_dir / name).string(), header, root, size);
        names[&f] = name;
      }
      static void row(CsvFile &f, const double t, const std::vector<double> &v)
      {
        auto &o = f.stream();
        o << t;
        for (const double x : v)
          o << "," << x;
        o << "\n";
      }
      std::vector<std::pair<std::string, CsvFile *>> files()
      {
        std::vector<std::pair<std::string, CsvFile *>> out;
        for (auto &[file, name] : names)
          out.emplace_back(name, const_cast<CsvFile *>(file));
        return out;
      }

      Solver                             &solver;
      const RunParameters                &prm;
      const GaugeParameters              &G;
      const fs::path                      out_dir, fields_dir, ckpt_dir;
      const bool                          root, resuming;
      const double                        thresh;
      const bool                          velocity_on;
      const double                        probe_dx;
      const std::uint64_t                 sustained_samples; ///< samples above for a sustained arrival
      CsvFile                             gauges_csv, front_csv, discharge_csv, mass_csv;
      CsvFile                             forces_csv, pressures_csv, design_csv;
      std::vector<double>                 design_x; ///< the design stations, one per structure
      std::vector<std::array<double, 3>>  probe_points;
      std::vector<CsvFile>                velocity_csv;
      std::map<const CsvFile *, std::string> names;
    };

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
                  std::ostringstream s;
                  s << std::fixed << std::setprecision(3) << "t = " << tn << " s  ("
                    << std::setprecision(1) << 100.0 * tn / end_time << " %)  "
                    << std::setprecision(0) << rate << " steps/s  dt " << std::scientific
                    << std::setprecision(2) << dt << "  ETA "
                    << format_seconds((end_time - tn) / std::max(sim_rate, 1e-30));
                  const bool to_file = now - last_log >= 10.0;
                  if (to_file)
                    last_log = now;
                  log.progress(s.str(), to_file);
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

    /// The columns of a CSV file with a header line, in file order.
    struct CsvColumns
    {
      std::vector<std::string>         names;
      std::vector<std::vector<double>> data;
      /// The column called @p name, or nullptr.
      const std::vector<double> *find(const std::string &name) const
      {
        const auto it = std::find(names.begin(), names.end(), name);
        return it == names.end() ? nullptr : &data[static_cast<std::size_t>(it - names.begin())];
      }
    };

    CsvColumns read_columns(const fs::path &file)
    {
      CsvColumns    out;
      std::ifstream in(file);
      std::string   line;
      if (!std::getline(in, line))
        return out;
      std::stringstream h(line);
      for (std::string c; std::getline(h, c, ',');)
        out.names.push_back(c);
      out.data.resize(out.names.size());
      while (std::getline(in, line))
        {
          std::stringstream r(line);
          std::string       c;
          for (std::size_t k = 0; k < out.names.size() && std::getline(r, c, ','); ++k)
            out.data[k].push_back(std::stod(c));
        }
      return out;
    }

    /// Design checks of every structure (docs/theory.md, "Structures and
    /// loads"): from the depth h and discharge q at its design station
    /// (design_stations.csv), h_max and (h u^2)_max = (q^2 / h)_max over the
    /// run, the design-code forces on the structure's width B across the
    /// flow (3D: its y extent; 2D: per metre):
    ///   hydrostatic  F_h = 1/2 rho g h_max^2 B          FEMA P-646 (2019) eq. 6-4
    ///   hydrodynamic F_d = 1/2 rho C_d B (h u^2)_max     FEMA P-646 eq. 6-7, ASCE 7-22 6.10.2
    ///   surge        F_s = 4.5 rho g h_max^2 B          FEMA P-646 eq. 6-10 (Dames & Moore 1980)
    /// beside the simulated peak of Fx, its filtered peak and its
    /// quasi-steady value: the mean of Fx over the second half of the time
    /// after Fx first exceeds 5 % of its filtered peak.
    json design_checks(const fs::path &out_dir, const RunParameters &prm,
                       const std::vector<std::array<double, 6>> &boxes, json &peaks, Log &log)
    {
      const auto   D = read_columns(out_dir / "design_stations.csv");
      const auto   F = read_columns(out_dir / "forces.csv");
      const auto  &S = prm.structures;
      const double rho = prm.sph.reference_density, g = prm.sph.gravity, Cd = S.drag_coefficient;
      json         all = json::object();
      for (std::size_t k = 0; k < S.names.size() && k < boxes.size(); ++k)
        {
          const std::string &n  = S.names[k];
          const double       xs = boxes[k][0] - S.design_station_distance;
          if (xs < -prm.dam_break.reservoir_length || xs > prm.dam_break.channel_length)
            log.line("warning: the design station of " + n + " (x = " + std::to_string(xs) +
                     " m) lies outside the domain: its depth reads 0; set "
                     "Structures/Design station distance");
          const auto *const  hs = D.find(n + ".h"), *const qs = D.find(n + ".q");
          const auto *const  fs_ = F.find(n + ".Fx"), *const ts = F.find("t");
          if (!hs || !qs || !fs_ || !ts)
            continue;
          const bool   whole = prm.dimension == 3 || plan_view(prm); // a width B, forces in N
          const double B     = whole ? boxes[k][4] - boxes[k][1] : 1.0;
          double       h_max = 0, hu2_max = 0;
          for (std::size_t i = 0; i < hs->size(); ++i)
            {
              const double h = (*hs)[i], q = (*qs)[i];
              h_max = std::max(h_max, h);
              if (h > 1e-3)
                hu2_max = std::max(hu2_max, q * q / h);
            }
          const auto  &fx = *fs_, &t = *ts;
          const double peak  = peaks[n].value("peak_Fx", 0.0);
          const double fpeak = peaks[n].value("peak_Fx_filtered", peak);
          std::size_t  i0    = fx.size();
          for (std::size_t i = 0; i < fx.size(); ++i)
            if (std::abs(fx[i]) > 0.05 * std::abs(fpeak))
              {
                i0 = i;
                break;
              }
          double quasi = 0;
          if (i0 < fx.size())
            {
              const double t_half = 0.5 * (t[i0] + t.back());
              double       sum = 0;
              std::size_t  m   = 0;
              for (std::size_t i = i0; i < fx.size(); ++i)
                if (t[i] >= t_half)
                  {
                    sum += fx[i];
                    ++m;
                  }
              quasi = m ? sum / static_cast<double>(m) : 0.0;
            }
          const double Fh = 0.5 * rho * g * h_max * h_max * B;
          const double Fd = 0.5 * rho * Cd * B * hu2_max;
          const double Fs = 4.5 * rho * g * h_max * h_max * B;
          const char  *unit = whole ? " N" : " N/m";
          json         j = {{"station_x", boxes[k][0] - S.design_station_distance},
                            {"h_max", h_max},
                            {"hu2_max", hu2_max},
                            {"width", B},
                            {"rho", rho},
                            {"drag_coefficient", Cd},
                            {"hydrostatic_Fx", Fh},
                            {"hydrodynamic_Fx", Fd},
                            {"surge_Fx", Fs},
                            {"simulated_peak_Fx", peak},
                            {"simulated_peak_Fx_filtered", fpeak},
                            {"simulated_quasi_steady_Fx", quasi},
                            {"sources",
                             {{"hydrostatic_Fx", "FEMA P-646 (2019) eq. 6-4: 1/2 rho g h_max^2 B"},
                              {"hydrodynamic_Fx", "FEMA P-646 (2019) eq. 6-7, ASCE 7-22 sec. 6.10.2: "
                                                  "1/2 rho C_d B (h u^2)_max"},
                              {"surge_Fx", "FEMA P-646 (2019) eq. 6-10 (Dames & Moore 1980): "
                                           "4.5 rho g h_max^2 B"}}}};
          all[n] = j;
          std::ostringstream l;
          l << std::setprecision(4) << "design checks " << n << " (station x = "
            << j["station_x"].get<double>() << " m: h_max " << h_max << " m, (h u^2)_max "
            << hu2_max << " m^3/s^2, B " << B << " m): hydrostatic " << Fh << unit
            << ", hydrodynamic (C_d " << Cd << ") " << Fd << unit << ", surge " << Fs << unit
            << " | simulated Fx peak " << peak << unit << ", filtered " << fpeak << unit
            << ", quasi-steady " << quasi << unit;
          log.line(l.str());
          peaks[n]["design_checks"] = j;
        }
      return all;
    }

    /// Peaks of every column of forces.csv (docs/theory.md, "Structures and
    /// loads"): the raw series' value of largest magnitude (signed) and its
    /// time, and the same of the series filtered by a centred moving average
    /// over @p window s (the samples with |t_j - t_i| <= window / 2; fewer
    /// at the ends). Read back from the file, so a resumed run reports the
    /// peaks of the whole series.
    json structure_peaks(const fs::path &file, const double window)
    {
      json         out = json::object();
      const auto   csv = read_columns(file);
      const auto  &columns = csv.names;
      const auto  &data    = csv.data;
      if (columns.empty())
        return out;
      const auto       &t = data[0];
      const std::size_t n = t.size();
      for (std::size_t k = 1; k < columns.size(); ++k)
        {
          const auto        dot  = columns[k].rfind('.');
          const std::string name = columns[k].substr(0, dot), comp = columns[k].substr(dot + 1);
          const auto       &v    = data[k];
          // prefix sums for the moving average
          std::vector<double> sum(n + 1, 0.0);
          for (std::size_t i = 0; i < n; ++i)
            sum[i + 1] = sum[i] + v[i];
          double peak = 0, t_peak = 0, fpeak = 0, t_fpeak = 0;
          std::size_t lo = 0, hi = 0;
          for (std::size_t i = 0; i < n; ++i)
            {
              if (std::abs(v[i]) > std::abs(peak))
                peak = v[i], t_peak = t[i];
              while (t[lo] < t[i] - 0.5 * window - 1e-12)
                ++lo;
              while (hi < n && t[hi] <= t[i] + 0.5 * window + 1e-12)
                ++hi;
              const double f = (sum[hi] - sum[lo]) / static_cast<double>(hi - lo);
              if (std::abs(f) > std::abs(fpeak))
                fpeak = f, t_fpeak = t[i];
            }
          auto &j                       = out[name];
          j["peak_" + comp]             = n ? json(peak) : json(nullptr);
          j["t_peak_" + comp]           = n ? json(t_peak) : json(nullptr);
          j["peak_" + comp + "_filtered"]   = n ? json(fpeak) : json(nullptr);
          j["t_peak_" + comp + "_filtered"] = n ? json(t_fpeak) : json(nullptr);
          std::ostringstream f;
          f << "centred moving average over " << window << " s";
          j["filter"]        = f.str();
          j["filter_window"] = window;
        }
      return out;
    }

    /// summary.json (CONTRACT §4).
    json make_summary(Solver &solver, const RunParameters &prm, const DriverState &state,
                      const int n_ranks, const double setup_seconds, const json &structures)
    {
      const auto  &G            = prm.gauges;
      const double loop_seconds = state.loop_wall_seconds;
      const auto  &w            = solver.work();
      json         arrivals = json::object(), celerity = json::object();
      json         sustained = json::object();
      for (std::size_t g = 0; g < G.names.size(); ++g)
        {
          arrivals[G.names[g]]  = null_or(state.gauges[g].arrival);
          sustained[G.names[g]] = null_or(state.gauges[g].sustained);
        }
      for (std::size_t g = 1; g < G.names.size(); ++g)
        {
          const double dt_arr = state.gauges[g].arrival - state.gauges[0].arrival;
          celerity[G.names[g]] =
            null_or(dt_arr > 0 ? (G.positions[g] - G.positions[0]) / dt_arr :
                                 std::numeric_limits<double>::quiet_NaN());
        }
      const MassBalance m  = solver.mass_balance();
      json              sz = solver.sizes();
      const double      per_s = 1.0 / std::max(loop_seconds, 1e-9);
      json              stats = solver.statistics();
      json              coupling_ledger = nullptr;
      if (stats.contains("coupling"))
        coupling_ledger = stats["coupling"];
      return {{"mode", prm.mode},
              {"dimension", prm.dimension},
              {"mpi_ranks", n_ranks},
              {"threads_per_rank", omp_get_max_threads()},
              {"omp_wait_policy", std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : ""},
              {"end_time", solver.time()},
              {"particles", sz.value("particles", 0)},
              {"cells", sz.value("cells", 0)},
              {"steps", w.steps},
              {"wall_seconds", loop_seconds},
              {"setup_seconds", setup_seconds},
              {"particle_steps_per_second", w.particle_steps * per_s},
              {"interactions_per_second", w.interactions * per_s},
              {"cell_updates_per_second", w.cell_updates * per_s},
              {"dof_stage_updates_per_second", w.dof_stage_updates * per_s},
              {"arrival_times", arrivals},
              {"sustained_arrival_times", sustained},
              {"sustained_arrival_hold", sustained_arrival_hold},
              {"front_celerity", celerity},
              {"front_position", solver.front_position()},
              {"profile_time", null_or(state.profile_time)},
              {"time_step", {{"min", state.min_dt}, {"max", state.max_dt}}},
              {"mass",
               {{"initial", m.initial},
                {"final", m.current},
                {"outflow", m.outflow},
                {"inflow", m.inflow},
                {"relative_imbalance", (m.current + m.outflow - m.inflow - m.initial) /
                                         std::max(std::abs(m.initial) + std::abs(m.inflow),
                                                  1e-300)}}},
              {"sizes", sz},
              {"coupling", coupling_ledger},
              {"structures", structures},
              {"solver", stats},
              {"version", TSUNAMIX_VERSION}};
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
    const auto         overlap = run_overlap(prm);
    const SizeEstimate size    = estimate_size(prm, overlap);
    if (!(size.bytes_per_node < 1e18) ||
        (size.available > 0 && size.bytes_per_node > 0.9 * size.available))
      throw InputError("the run would need " + size.describe() +
                       ": refused (coarsen SPH/Particle spacing or SWE/Cell size, shorten the "
                       "domain, or run on more nodes)");
    // The solver first: an input error it finds (boundary type, mesh file, ...)
    // must leave no output directory behind.
    auto solver = make_solver(prm, n_ranks, overlap);
    if (!resuming)
      create_output_directory(setup, opt, root);

    Log log((out_dir / "log.txt").string(), root, resuming);
    {
      std::ostringstream s;
      s << "tsunamix " << TSUNAMIX_VERSION << " | deal.II " << DEAL_II_PACKAGE_VERSION
        << " | HDF5 " << H5_VERS_MAJOR << "." << H5_VERS_MINOR << "." << H5_VERS_RELEASE
        << " | MPI ranks " << n_ranks << " | threads per rank " << omp_get_max_threads()
        << " | OpenMP wait " << (std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "?");
      log.line(s.str());
      log.line(std::string(resuming ? "resuming " : "case ") +
               (resuming ? opt.resume : (opt.case_file.empty() ? "(defaults)" : opt.case_file)) +
               " | mode " + prm.mode + " | dimension " + std::to_string(prm.dimension) +
               " | end time " + std::to_string(prm.end_time) + " s | output " + out_dir.string());
    }
    log.line("estimate: " + size.describe());
    if (prm.sph.threads > 0)
      omp_set_num_threads(prm.sph.threads);

    Recorder     rec(*solver, prm, out_dir, resuming, root);
    const double t_setup = wall_clock();
    if (resuming)
      rec.read_checkpoint();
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

    json structures = root && !prm.structures.names.empty() ?
                        structure_peaks(out_dir / "forces.csv", prm.structures.peak_filter_window) :
                        json::object();
    if (root && !prm.structures.names.empty())
      design_checks(out_dir, prm, solver->structure_boxes(), structures, log);
    json summary = make_summary(*solver, prm, rec.state, n_ranks, setup_seconds, structures);
    if (!prm.structures.probe_names.empty())
      {
        // which face each probe reads (docs/theory.md, "Pressure probes")
        const auto &S       = prm.structures;
        const auto &points  = rec.pressure_probe_points();
        const auto  normals = solver->probe_normals(points); // collective
        json       probes  = json::object();
        for (std::size_t k = 0; k < points.size() && k < normals.size(); ++k)
          probes[S.probe_names[k]] = {{"position", points[k]}, {"face_normal", normals[k]}};
        summary["pressure_probes"] = probes;
      }
    if (root)
      std::ofstream(out_dir / "summary.json") << summary.dump(2) << "\n";
    {
      // ranks, threads, load balance (without its history: that stays in
      // summary.json) and time per stage, also in log.txt
      const json &st = summary["solver"];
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
    }
    const auto        &w = solver->work();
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
             (prm.structures.probe_names.empty() ? "" : ", pressures.csv") + ")");
    log.line("ParaView:  " + fs::absolute(rec.fields()).string() +
             (prm.mode == "sph" ? "/particles.xmf" : "/"));
    log.line("plots:     python3 scripts/plot_run.py " + out_dir.string());
    return 0;
  }
} // namespace tsunamix
