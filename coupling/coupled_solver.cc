#include "coupling/coupled_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>

#include "common/binary_io.h"
#include "common/errors.h"

namespace tsunamix::coupling
{
  using binary::get;
  using binary::put;

  RunParameters swe_parameters(const RunParameters &prm, const Overlap &o)
  {
    RunParameters s = prm;
    s.mode          = Mode::swe;
    s.dimension     = prm.dimension - 1;
    s.dam_break.channel_length = o.x_swe;
    s.dam_break.channel_end    = ChannelEnd::outflow;
    s.swe.right_boundary       = "state";
    s.swe.coupled              = true;
    s.bathymetry.x_end         = o.x_swe; // Geometry = bathymetry: the SWE ends at x_R
    return s;
  }

  RunParameters sph_parameters(const RunParameters &prm, const Overlap &o)
  {
    RunParameters p = prm;
    p.mode          = Mode::sph;
    // the SPH's "reservoir" starts at its inlet x_i (a negative length puts
    // the inlet downstream of the dam, in the channel)
    p.dam_break.reservoir_length = -o.x_inlet;
    p.dam_break.reservoir_end    = ReservoirEnd::inflow;
    p.inflow                     = InflowParameters{};
    p.inflow.type                = "state";
    p.inflow.depth   = o.x_inlet < 0 ? prm.dam_break.impoundment_depth :
                                       prm.dam_break.still_water_depth;
    p.inflow.velocity = 0.0;
    if (prm.geometry == Geometry::bathymetry)
      {
        // the SPH starts at x_i on the bed, its inlet buffer at the still
        // depth there (the coupling feeds it the SWE's state from the first step)
        p.bathymetry.x_begin = o.x_inlet;
        p.inflow.depth       = std::max(0.0, prm.waves.still_water_level - o.bed_at_inlet);
      }
    return p;
  }

  namespace
  {
    constexpr std::uint32_t coupled_magic = 0x54435031; // "TCP1"

    /// One duplicate of the world communicator per solver, freed after the
    /// solvers are gone (unless MPI is finalized by then).
    class SolverComms
    {
    public:
      explicit SolverComms(MPI_Comm world)
      {
        MPI_Comm_dup(world, &swe);
        MPI_Comm_dup(world, &sph);
      }
      ~SolverComms()
      {
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized)
          {
            MPI_Comm_free(&swe);
            MPI_Comm_free(&sph);
          }
      }
      SolverComms(const SolverComms &)            = delete;
      SolverComms &operator=(const SolverComms &) = delete;

      MPI_Comm swe = MPI_COMM_NULL, sph = MPI_COMM_NULL;
    };

    class CoupledSolver final : public Solver
    {
    public:
      /// The schedule around @p swe_solver and @p sph_solver (on the
      /// communicators @p c holds, if any).
      CoupledSolver(const RunParameters &p, const Overlap &o, std::unique_ptr<SolverComms> c,
                    std::unique_ptr<swe::CouplableSolver> swe_solver,
                    std::unique_ptr<sph::CouplableSolver> sph_solver)
        : prm(p)
        , overlap(o)
        , rho0(p.sph.reference_density)
        , comms(std::move(c))
        , swe(std::move(swe_solver))
        , sph(std::move(sph_solver))
      {
        // a structure inside the overlap would stand in the inlet buffer or
        // the SWE's sampling station: downstream of x_R plus the support
        const double reach = overlap.x_swe + 2.0 * p.sph.smoothing_length_ratio *
                                               p.sph.particle_spacing;
        const auto   boxes = sph->structure_boxes();
        for (std::size_t k = 0; k < boxes.size(); ++k)
          if (boxes[k][0] < reach)
            throw InputError(p.case_file + ": Structures/Files: structure '" +
                             (k < p.structures.names.size() ? p.structures.names[k] :
                                                              std::to_string(k + 1)) +
                             "' starts at x = " + std::to_string(boxes[k][0]) +
                             " m; in coupled mode a structure must lie in the SPH downstream "
                             "of the overlap and its kernel support, x >= " +
                             std::to_string(reach) + " m (Coupling/Interface position + "
                             "Overlap width + 2 l)");
      }

      ~CoupledSolver() override
      {
        swe.reset();
        sph.reset();
      }

      void prepare() override
      {
        swe->prepare();
        sph->prepare();
        connect();
        level_a = swe_state_at_inlet();
        level_b = level_a;
        t_a = t_b = 0.0;
        exterior = sph->take_station_means()[0];
        initial = ledger_masses();
      }

      double time() const override { return t; }

      double stable_time_step() override { return swe->stable_time_step(); }

      void advance(const double dt) override
      {
        // 1. SWE over [t, t + dt], its interface boundary's exterior state the
        //    SPH's section state at x_R averaged over the previous step
        swe->advance(dt);
        // 2. the SWE state at the inlet plane at the new level
        level_a = level_b;
        t_a     = t;
        level_b = swe_state_at_inlet();
        t_b     = t + dt;
        // 3. SPH sub-steps to t + dt, its inlet fed with the SWE state
        //    interpolated linearly in time between the two levels
        const double target = t + dt;
        double       ts     = sph->time();
        while (ts < target)
          {
            double       h_s  = sph->stable_time_step();
            const double left = target - ts;
            if (h_s >= left)
              h_s = left;
            else if (2.0 * h_s > left)
              h_s = 0.5 * left; // two even sub-steps rather than a sliver
            sph->advance(h_s);
            ts += h_s;
            ++sph_substeps;
          }
        // 4. the SPH's mean section state at x_R over the step, low-passed
        //    with Coupling/Exchange filter time: the SWE's exterior state for
        //    the next step
        {
          const auto   mean = sph->take_station_means()[0];
          const double T_f  = prm.coupling.exchange_filter_time;
          if (T_f > 0.0)
            {
              const double w = -std::expm1(-dt / T_f); // 1 - exp(-dt / T_f)
              for (int k = 0; k < 2; ++k)
                exterior[k] += w * (mean[k] - exterior[k]);
            }
          else
            exterior = mean;
        }
        t        = target;
        ++counters.steps;
        const auto &ws = sph->work();
        const auto &wf = swe->work();
        counters.particle_steps    = ws.particle_steps;
        counters.interactions      = ws.interactions;
        counters.cell_updates      = wf.cell_updates;
        counters.dof_stage_updates = wf.dof_stage_updates;
      }

      std::vector<double> depths(const std::vector<double> &x) const override
      {
        return split(x, [](const Solver &s, const std::vector<double> &xs) { return s.depths(xs); });
      }

      std::vector<double> discharges(const std::vector<double> &x) const override
      {
        return split(x,
                     [](const Solver &s, const std::vector<double> &xs) { return s.discharges(xs); });
      }

      /// The SPH's shoreline where the SPH holds it (its water reaches past
      /// the inlet), else the SWE's. Collective (both).
      std::optional<std::array<double, 2>> shoreline() const override
      {
        const auto s = sph->shoreline();
        const auto f = swe->shoreline();
        return s && (*s)[0] > overlap.x_inlet ? s : f;
      }

      double front_position() const override
      {
        const double f_sph = sph->front_position();
        const double f_swe = swe->front_position();
        return f_sph > overlap.x_inlet ? f_sph : std::min(f_swe, overlap.x_inlet);
      }

      // the gauges' profiles and spacing are the SPH's (the channel's)
      bool   has_vertical_structure() const override { return true; }
      double probe_spacing() const override { return sph->probe_spacing(); }

      std::vector<std::array<double, 2>> velocity_profile(const double x) const override
      {
        return sph->velocity_profile(x); // collective on the SPH; empty upstream of x_i
      }

      // structures live in the SPH (downstream of the overlap)
      std::vector<std::array<double, 6>> structure_loads() const override
      {
        return sph->structure_loads();
      }
      std::vector<std::array<double, 6>> structure_boxes() const override
      {
        return sph->structure_boxes();
      }
      std::vector<double> pressures(const std::vector<std::array<double, 3>> &points) const override
      {
        return sph->pressures(points);
      }
      std::vector<std::array<double, 3>>
      probe_normals(const std::vector<std::array<double, 3>> &points) const override
      {
        return sph->probe_normals(points);
      }

      MassBalance mass_balance() const override
      {
        const auto  m = ledger_masses();
        MassBalance b;
        b.initial = initial.counted;
        b.current = m.counted;
        b.inflow  = m.external_in;
        b.outflow = m.external_out;
        return b;
      }

      void write_fields(const std::string &dir) override
      {
        sph->write_fields(dir);
        swe->write_fields(dir);
      }

      nlohmann::json sizes() const override
      {
        auto s = sph->sizes();
        const auto f = swe->sizes();
        s["cells"] = f.value("cells", 0);
        s["dofs"]  = f.value("dofs", 0);
        return s;
      }

      const WorkCounters &work() const override { return counters; }

      nlohmann::json statistics() const override
      {
        const auto m = ledger_masses();
        nlohmann::json c;
        const double counted_imbalance =
          m.counted - (initial.counted + m.external_in - m.external_out);
        c["units"] = prm.dimension == 2 ? "kg per m of width" : "kg";
        c["overlap"] = {{"x_inlet", overlap.x_inlet},
                        {"x_swe", overlap.x_swe},
                        {"source", overlap.source},
                        {"swe_cells_in_overlap", swe_cells_in_overlap()}};
        c["swe"] = {{"initial", initial.swe},
                    {"final", m.swe},
                    {"upstream_inflow", m.external_in},
                    {"interface_outflow", m.swe_interface_out},
                    {"residual", m.swe - (initial.swe + m.external_in - m.swe_interface_out)}};
        c["sph"] = {{"initial", initial.sph},
                    {"final", m.sph},
                    {"inlet_net_inflow", m.sph_inlet_in},
                    {"outflow", m.external_out},
                    {"residual", m.sph - (initial.sph + m.sph_inlet_in - m.external_out)},
                    {"particles_created", sph->sizes().value("particles_created", 0)}};
        c["exchange"] = {{"swe_to_sph", m.swe_interface_out},
                         {"sph_received", m.sph_inlet_in},
                         {"difference", m.swe_interface_out - m.sph_inlet_in}};
        c["counted_once"] = {
          {"rule", "SPH fluid everywhere plus the SWE water upstream of x_inlet (lumped "
                   "control volumes split at x_inlet); the overlap's water is the SPH's"},
          {"initial", initial.counted},
          {"final", m.counted},
          {"inflow", m.external_in},
          {"outflow", m.external_out},
          {"imbalance", counted_imbalance},
          {"relative_imbalance",
           counted_imbalance / std::max(std::abs(initial.counted) + m.external_in, 1e-300)}};
        c["time"] = {{"swe_steps", counters.steps},
                     {"sph_substeps", sph_substeps},
                     {"sph_substeps_per_swe_step",
                      counters.steps ? double(sph_substeps) / double(counters.steps) : 0.0}};
        nlohmann::json s;
        s["coupling"] = c;
        s["sph"]      = sph->statistics();
        s["swe"]      = swe->statistics();
        return s;
      }

      void save_checkpoint(std::ostream &out) const override
      {
        put(out, coupled_magic);
        put(out, t);
        put(out, t_a);
        put(out, t_b);
        put(out, level_a);
        put(out, level_b);
        put(out, exterior);
        put(out, initial);
        put(out, counters);
        put(out, sph_substeps);
        swe->save_checkpoint(out);
        sph->save_checkpoint(out);
      }

      void load_checkpoint(std::istream &in) override
      {
        std::uint32_t magic = 0;
        get(in, magic);
        if (magic != coupled_magic)
          throw InputError("--resume: the checkpoint is not a coupled-mode checkpoint");
        get(in, t);
        get(in, t_a);
        get(in, t_b);
        get(in, level_a);
        get(in, level_b);
        get(in, exterior);
        get(in, initial);
        get(in, counters);
        get(in, sph_substeps);
        swe->load_checkpoint(in);
        sph->load_checkpoint(in);
        connect();
      }

    private:
      struct Masses
      {
        double swe = 0, sph = 0, counted = 0;
        double external_in = 0, external_out = 0;
        double swe_interface_out = 0, sph_inlet_in = 0;
      };

      /// Hook the solvers to each other (after prepare or load).
      void connect()
      {
        swe->set_exterior_state(swe::downstream_boundary_id,
                                [this](double, double, double) {
                                  const double h = exterior[0];
                                  const double u = h > 0.5 * prm.sph.particle_spacing ?
                                                     exterior[1] / h :
                                                     0.0;
                                  return std::array<double, 3>{h, u, 0.0};
                                });
        sph->set_inflow_source([this](const double time) {
          const double span = t_b - t_a;
          const double w = span > 0 ? std::clamp((time - t_a) / span, 0.0, 1.0) : 1.0;
          return std::array<double, 2>{level_a[0] + w * (level_b[0] - level_a[0]),
                                       level_a[1] + w * (level_b[1] - level_a[1])};
        }, prm.coupling.inlet_condition == InletCondition::state          ? sph::CouplingFace::InletImposes::state :
           prm.coupling.inlet_condition == InletCondition::characteristic ? sph::CouplingFace::InletImposes::characteristic :
                                                                            sph::CouplingFace::InletImposes::discharge);
        sph->set_coupling_stations({overlap.x_swe});
      }

      /// (h, U) of the SWE at the inlet plane (centre line). Collective (SWE).
      std::array<double, 2> swe_state_at_inlet() const
      {
        const double h = swe->depths({overlap.x_inlet})[0];
        const double q = swe->discharges({overlap.x_inlet})[0];
        return {h, h > prm.swe.dry_depth ? q / h : 0.0};
      }

      /// Gauges: the SPH's from x_i on, the SWE's upstream. Collective (both).
      template <typename F>
      std::vector<double> split(const std::vector<double> &x, F f) const
      {
        std::vector<double> xs_sph, xs_swe;
        for (const double v : x)
          (v >= overlap.x_inlet ? xs_sph : xs_swe).push_back(v);
        const auto a = f(*sph, xs_sph);
        const auto b = f(*swe, xs_swe);
        std::vector<double> r;
        std::size_t         i = 0, j = 0;
        for (const double v : x)
          r.push_back(v >= overlap.x_inlet ? a[i++] : b[j++]);
        return r;
      }

      double swe_cell_size() const
      {
        // the generated SWE mesh is uniform between its ends (make_solver refuses a Gmsh one)
        if (prm.geometry == Geometry::bathymetry)
          {
            const double L = overlap.x_swe - overlap.x_begin; // [x_first, x_R] in uniform cells
            return L / std::max(1L, std::lround(L / prm.swe.cell_size));
          }
        const double L = prm.dam_break.reservoir_length, Lr = overlap.x_swe;
        if (Lr <= 0)
          return (L + Lr) / std::max(1L, std::lround((L + Lr) / prm.swe.cell_size));
        return L / std::max(1L, std::lround(L / prm.swe.cell_size));
      }

      long swe_cells_in_overlap() const
      {
        return std::lround((overlap.x_swe - overlap.x_inlet) / swe_cell_size());
      }

      /// Every ledger term, kg (2D: kg/m). Collective (both).
      Masses ledger_masses() const
      {
        Masses       m;
        const double dxs = swe_cell_size();
        const auto   sw  = swe->mass_balance();
        const auto   sp  = sph->mass_balance();
        const double upstream =
          swe->weighted_volume([&](double x, double) { return overlap.swe_weight(x, dxs); });
        m.swe               = rho0 * sw.current;
        m.sph               = sp.current;
        m.counted           = rho0 * upstream + sp.current;
        m.external_in       = -rho0 * swe->boundary_outflow(swe::upstream_boundary_id);
        m.external_out      = sp.outflow;
        m.swe_interface_out = rho0 * swe->boundary_outflow(swe::downstream_boundary_id);
        m.sph_inlet_in      = sp.inflow;
        return m;
      }

      RunParameters                         prm;
      Overlap                               overlap;
      double                                rho0;
      std::unique_ptr<SolverComms>          comms; ///< null around fakes (unit tests)
      std::unique_ptr<swe::CouplableSolver> swe;
      std::unique_ptr<sph::CouplableSolver> sph;

      double                t = 0, t_a = 0, t_b = 0;
      std::array<double, 2> level_a{}, level_b{}; ///< SWE (h, U) at x_i at t_a, t_b
      std::array<double, 2> exterior{};           ///< SPH mean (h, q) at x_R
      Masses                initial;
      WorkCounters          counters;
      unsigned long long    sph_substeps = 0;
    };
  } // namespace

  std::unique_ptr<Solver> make_solver(const RunParameters &prm, MPI_Comm world,
                                      const Overlap &overlap, const StructureSiteMaker &sites)
  {
    if (prm.dimension != 2 && prm.dimension != 3)
      throw InputError("Dimension = " + std::to_string(prm.dimension) +
                       ": coupled mode allows 2 (SPH x-z plane + 1D SWE) or 3 (3D SPH + 2D "
                       "plan-view SWE)");
    // the SWE's interface boundary is the generated mesh's end x = x_R, and
    // the ledger splits its lumped volumes at x_i by the generated uniform
    // cell size (swe_cell_size): a Gmsh mesh has neither
    if (!prm.swe.mesh_file.empty())
      throw InputError(prm.case_file + ": SWE/Mesh file = '" + prm.swe.mesh_file +
                       "': Mode = coupled needs the generated SWE mesh (its interface "
                       "boundary at x_R and the mass ledger assume it); leave SWE/Mesh file "
                       "empty, or run Mode = swe");
    auto                comms   = std::make_unique<SolverComms>(world);
    const RunParameters swe_prm = swe_parameters(prm, overlap);
    const RunParameters sph_prm = sph_parameters(prm, overlap);
    auto                swe     = swe::make_solver(swe_prm, comms->swe);
    auto                sph     = sph::make_solver(sph_prm, comms->sph,
                                                   sites ? sites(sph_prm) : sph::StructureSites{});
    return std::make_unique<CoupledSolver>(prm, overlap, std::move(comms), std::move(swe),
                                           std::move(sph));
  }


  std::unique_ptr<Solver> couple(const RunParameters &prm, const Overlap &overlap,
                                 std::unique_ptr<swe::CouplableSolver> swe,
                                 std::unique_ptr<sph::CouplableSolver> sph)
  {
    return std::make_unique<CoupledSolver>(prm, overlap, nullptr, std::move(swe),
                                           std::move(sph));
  }
} // namespace tsunamix::coupling
