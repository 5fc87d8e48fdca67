#include "sph/sph_solver.h"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <mpi.h>
#include <istream>
#include <memory>
#include <ostream>

#include "common/binary_io.h"
#include "common/errors.h"
#include "sph/bathymetry_geometry.h"
#include "sph/checkpoint.h"
#include "sph/dam_break_geometry.h"
#include "common/exact_sum.h"
#include "sph/gravity.h"
#include "sph/particle_output.h"
#include "sph/probes.h"
#include "sph/sph_system.h"

namespace tsunamix::sph
{
  using binary::get;
  using binary::get_vector;
  using binary::put;
  using binary::put_vector;

  namespace
  {
    /// Geometry = bathymetry: Bathymetry/File as the SPH reads it (2D: the
    /// CSV profile, 3D: the raster); null otherwise.
    std::shared_ptr<const coastal::Bed> read_bed(const RunParameters &p)
    {
      if (p.geometry != Geometry::bathymetry)
        return nullptr;
      return std::make_shared<const coastal::Bed>(
        coastal::Bed::read(p));
    }

    /// The probes' settings; on a bed, depths are measured from it.
    ProbeSettings probe_settings(const RunParameters &p,
                                 const std::shared_ptr<const coastal::Bed> &bed)
    {
      auto s = ProbeSettings::from(p);
      if (bed)
        {
          s.bed            = [bed](const double x, const double y) { return bed->z(x, y); };
          s.front_when_dry = std::max(bed->x_min(), p.bathymetry.x_begin);
          s.y_min          = bed->y_min();
          s.channel_width  = bed->y_max() - bed->y_min();
        }
      return s;
    }
  } // namespace

  template <int dim>
  class SphSolver : public CouplableSolver
  {
  public:
    explicit SphSolver(const RunParameters &p, MPI_Comm comm, StructureSites s)
      : prm(p)
      , dx(p.sph.particle_spacing)
      , system(p.sph, p.sph.particle_spacing, comm)
      , bed(read_bed(p))
      , probes(system, probe_settings(p, bed))
      , structures(std::move(s))
    {
      if (p.sph.threads > 0)
        omp_set_num_threads(p.sph.threads);
      if (bed && !structures.sites.empty())
        throw InputError("Structures/Files: structures on a bed of Bathymetry/File (Geometry = "
                         "bathymetry) are not implemented yet in the SPH");
    }

    void prepare() override
    {
      auto G = geometry();
      system.set_box(G.box_low, G.box_high);
      system.set_outflow_x(G.outflow_x);
      system.set_open_boundaries(G.boundaries);
      system.set_periodic_x({G.periodic, G.period_x0, G.period_x1});
      system.set_structures(structures.reference);
      n_fluid_initial  = G.particles.count(fluid);
      n_wall           = G.particles.count(wall);
      ExactSum m0; // the same exact sum as the fluid and outflow masses
      for (std::size_t i = 0; i < G.particles.size(); ++i)
        if (G.particles.kind[i] == fluid)
          m0.add(G.particles.mass[i]);
      initial_mass = m0.value();
      system.initialise(std::move(G.particles));
    }

    double time() const override { return t; }

    double stable_time_step() override { return system.stable_time_step(); }

    /// The dam-break geometry with this run's open ends, or the periodic channel.
    DamBreakGeometry<dim> geometry()
    {
      if (prm.periodic_channel.enabled)
        return make_periodic_channel_geometry<dim>(prm.periodic_channel,
                                                   prm.dam_break.channel_width, prm.sph,
                                                   system.eos());
      const OpenEnds ends = OpenEnds::from(prm);
      if (ends.inlet)
        {
          inflow.type        = prm.inflow.type == "discharge" ? InflowData::discharge :
                                                                InflowData::state;
          inflow.depth       = prm.inflow.depth;
          inflow.velocity    = prm.inflow.velocity;
          inflow.discharge_q = prm.inflow.discharge;
          if (!prm.inflow.hydrograph_file.empty())
            inflow.read_hydrograph(prm.inflow.hydrograph_file);
        }
      if (bed)
        {
          CoastalSea sea;
          sea.bed               = [b = bed](const double x, const double y) { return b->z(x, y); };
          sea.x0                = std::max(bed->x_min(), prm.bathymetry.x_begin); // coupled: x_i
          sea.x1                = bed->x_max();
          sea.y0                = bed->y_min();
          sea.y1                = bed->y_max();
          const auto &w         = prm.waves;
          sea.still_water_level = w.still_water_level;
          if (w.type == WaveType::solitary)
            sea.wave = coastal::SolitaryWave{
              w.height, w.still_water_level - bed->z(w.crest_position, bed->y_centre()),
              w.crest_position, prm.gravity()};
          return make_bathymetry_geometry<dim>(sea, prm.sph, system.eos(), ends);
        }
      return make_dam_break_geometry<dim>(prm.dam_break, prm.sph, system.eos(), ends,
                                          structures);
    }

    /// Sampling station of boundary @p b: one kernel support plus two
    /// spacings inside the fluid.
    double station(const OpenBoundary &b) const
    {
      const double off = system.kernel().support + 2.0 * dx;
      return b.side == OpenBoundary::upstream ? b.plane + off : b.plane - off;
    }

    /// New (h_b, U_b) of every open boundary from the prescribed data at
    /// time t and the fluid sampled at its station, relaxed over
    /// SPH/Boundary relaxation time. Collective.
    void update_boundaries(const double dt)
    {
      const auto &B = system.open_boundaries();
      if (B.empty() && coupling_x.empty())
        return;
      std::vector<double> xs;
      for (const auto &b : B)
        xs.push_back(station(b));
      xs.insert(xs.end(), coupling_x.begin(), coupling_x.end());
      const auto   sec = probes.sections(xs);
      for (std::size_t k = 0; k < coupling_x.size(); ++k)
        {
          coupling_sum[k][0] += dt * sec[B.size() + k][0];
          coupling_sum[k][1] += dt * sec[B.size() + k][1];
        }
      coupling_time += dt;
      const double g   = gravity_components(prm.sph).normal; // shallow water on the slope
      const double w   = dt / (prm.sph.boundary_relaxation_time + dt);
      for (std::size_t k = 0; k < B.size(); ++k)
        {
          const auto        &b = B[k];
          bool               dry = b.dry_fluid;
          const SectionState fluid{sec[k][0], sec[k][0] > 0.5 * dx ? sec[k][1] / sec[k][0] : 0.0};
          SectionState       target;
          std::array<double, 2> src{};
          if (source && b.side == OpenBoundary::upstream)
            src = source(t);
          const double hp = source ? src[0] : inflow.depth_at(t);
          const double Up = source ? src[1] : inflow.velocity_at(t);
          if (b.side == OpenBoundary::upstream)
            target = source && source_imposes == InletImposes::state ?
                       SectionState{hp, Up} :
                     source && source_imposes == InletImposes::discharge ?
                       Characteristics::inlet_discharge(hp * Up, hp, fluid, g) :
                     source || inflow.type == InflowData::state ?
                       Characteristics::inlet_state({hp, Up}, fluid, g) :
                       Characteristics::inlet_discharge(inflow.discharge_at(t), inflow.depth_at(t),
                                                        fluid, g);
          else
            {
              dry = !(fluid.h > 0.5 * dx);
              SectionState ref{prm.outflow.reference_depth, prm.outflow.reference_velocity};
              if (ref.h < 0)
                ref.h = prm.dam_break.still_water_depth;
              target = dry ? SectionState{0.0, 0.0} :
                                     Characteristics::outlet_state(fluid, ref, g);
            }
          SectionState s = b.state;
          s.h += w * (target.h - s.h);
          s.U += w * (target.U - s.U);
          double U_particles = s.U;
          if (b.side == OpenBoundary::upstream)
            {
              // the buffer's depth is a whole number of spacings h_d: its
              // velocity keeps the imposed quantity on h_d (the incoming
              // invariant U + 2 sqrt(g h) of a subcritical state, the
              // discharge of a discharge or supercritical inflow)
              const double h_d = OpenBoundary::levels_below(s.h, dx) * dx;
              if (h_d > 0)
                {
                  if (!source && inflow.type == InflowData::discharge)
                    U_particles = inflow.discharge_at(t) / h_d;
                  else if (source && source_imposes != InletImposes::characteristic)
                    U_particles = hp * Up / h_d;
                  else if (Up < std::sqrt(g * hp))
                    U_particles = Up + 2.0 * std::sqrt(g * hp) - 2.0 * std::sqrt(g * h_d);
                  else
                    U_particles = s.U * s.h / h_d; // supercritical: the imposed discharge
                }
            }
          system.set_open_boundary_state(k, s, U_particles, dry);
        }
    }

    // ---- CouplingFace --------------------------------------------------
    void set_inflow_source(Source s, const InletImposes imposes) override
    {
      source         = std::move(s);
      source_imposes = imposes;
    }

    void set_coupling_stations(const std::vector<double> &x) override
    {
      coupling_x = x;
      coupling_sum.assign(x.size(), {0.0, 0.0});
      coupling_time = 0.0;
    }

    std::vector<std::array<double, 2>> take_station_means() override
    {
      std::vector<std::array<double, 2>> m(coupling_x.size());
      if (coupling_time > 0)
        for (std::size_t k = 0; k < m.size(); ++k)
          m[k] = {coupling_sum[k][0] / coupling_time, coupling_sum[k][1] / coupling_time};
      else
        {
          const auto sec = probes.sections(coupling_x);
          for (std::size_t k = 0; k < m.size(); ++k)
            m[k] = {sec[k][0], sec[k][1]};
        }
      coupling_sum.assign(coupling_x.size(), {0.0, 0.0});
      coupling_time = 0.0;
      return m;
    }

    void advance(const double dt) override
    {
      update_boundaries(dt);
      system.step(dt);
      t += dt;
      if (prm.sph.wall_condition == WallCondition::log_law && t > 0.5 * prm.end_time)
        {
          // the wall-law force on the walls, time-integrated over the second
          // half of the run (this rank's walls; summed in statistics())
          const auto &F = system.wall_shear_force();
          for (int d = 0; d < 3; ++d)
            wall_impulse[d] += dt * F[d];
          wall_impulse_time += dt;
        }
      ++counters.steps;
      counters.particle_steps = static_cast<double>(system.particle_updates());
      counters.interactions   = static_cast<double>(system.interactions());
    }

    std::vector<double> depths(const std::vector<double> &xs) const override
    {
      return probes.depths(xs);
    }

    std::vector<double> discharges(const std::vector<double> &xs) const override
    {
      return probes.discharges(xs);
    }

    double front_position() const override { return probes.front_position(); }

    /// The landward end of the water (Probes::shoreline_position()) on the
    /// bed; 3D: the bed's z on the centre line at that x. Collective.
    std::optional<std::array<double, 2>> shoreline() const override
    {
      if (!bed)
        return std::nullopt;
      const double x = probes.shoreline_position();
      return std::array<double, 2>{x, bed->z(x, bed->y_centre())};
    }

    bool   has_vertical_structure() const override { return true; }
    double probe_spacing() const override { return prm.sph.particle_spacing; }
    std::string field_index() const override { return "particles.xmf"; }

    std::vector<std::array<double, 2>> velocity_profile(const double x) const override
    {
      return probes.velocity_profile(x);
    }

    std::vector<std::array<double, 6>> structure_boxes() const override { return structures.box; }

    std::vector<std::array<double, 6>> structure_loads() const override
    {
      std::vector<std::array<double, 6>> out;
      for (const auto &L : system.structure_loads())
        out.push_back({L.force[0], L.force[1], L.force[2], L.moment[0], L.moment[1],
                       L.moment[2]});
      return out;
    }
    std::vector<std::array<double, 3>>
    probe_normals(const std::vector<std::array<double, 3>> &points) const override
    {
      return probes.normals(points);
    }

    std::vector<double> pressures(const std::vector<std::array<double, 3>> &points) const override
    {
      return probes.pressures(points);
    }

    MassBalance mass_balance() const override
    {
      MassBalance m;
      m.initial = initial_mass;
      m.current = system.fluid_mass();
      m.outflow = system.outflow_mass();
      m.inflow  = system.inflow_mass();
      return m;
    }

    void write_fields(const std::string &fields_dir) override
    {
      const double start = omp_get_wtime();
      writer.write<dim>(fields_dir, t, system.particles(), system.n_owned(),
                        system.communicator());
      system.add_output_seconds(omp_get_wtime() - start);
    }

    unsigned long long global_count(const ParticleKind k) const
    {
      const auto        &P = system.particles();
      unsigned long long n = 0;
      for (std::size_t i = 0; i < system.n_owned(); ++i)
        n += P.kind[i] == k;
      MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, system.communicator());
      return n;
    }

    nlohmann::json sizes() const override
    {
      return {{"particles", n_fluid_initial},
              {"particles_final", global_count(fluid)},
              {"particles_created", system.births()},
              {"buffer_particles", global_count(inlet) + global_count(outlet) +
                                     global_count(dormant)},
              {"wall_particles", n_wall},
              {"cells", 0}};
    }

    const WorkCounters &work() const override { return counters; }

    nlohmann::json statistics() const override
    {
      const MPI_Comm comm  = system.communicator();
      const int      ranks = system.n_ranks();
      auto           T     = system.times();
      T.probes             = probes.seconds();
      // per stage: the slowest rank's time and the mean over ranks
      constexpr int      n_stages = 8;
      const char        *names[n_stages] = {"neighbour_search", "balance", "exchange", "wall",
                                            "fluid", "integrate", "probes", "output"};
      double             v[n_stages] = {T.neighbour_search, T.balance, T.exchange, T.wall,
                                        T.fluid, T.integrate, T.probes, T.output};
      double             vmax[n_stages], vsum[n_stages];
      MPI_Allreduce(v, vmax, n_stages, MPI_DOUBLE, MPI_MAX, comm);
      MPI_Allreduce(v, vsum, n_stages, MPI_DOUBLE, MPI_SUM, comm);
      nlohmann::json stage_max, stage_mean;
      for (int k = 0; k < n_stages; ++k)
        {
          stage_max[names[k]]  = vmax[k];
          stage_mean[names[k]] = vsum[k] / ranks;
        }
      // measured compute imbalance: max/mean of the time in the pair passes
      const double compute = T.wall + T.fluid + T.neighbour_search;
      double       cmax = 0, csum = 0;
      MPI_Allreduce(&compute, &cmax, 1, MPI_DOUBLE, MPI_MAX, comm);
      MPI_Allreduce(&compute, &csum, 1, MPI_DOUBLE, MPI_SUM, comm);
      // load-imbalance history (pair-count work, max/mean), at most 200 entries
      const auto    &H = system.distribution().balance_history();
      double         hmax = 0, hsum = 0, mmax = 0, msum = 0;
      nlohmann::json history = nlohmann::json::array();
      const std::size_t every = std::max<std::size_t>(1, (H.size() + 199) / 200);
      for (std::size_t k = 0; k < H.size(); ++k)
        {
          hmax = std::max(hmax, H[k].imbalance);
          hsum += H[k].imbalance;
          mmax = std::max(mmax, H[k].measured);
          msum += H[k].measured;
          if (k % every == 0 || k + 1 == H.size())
            history.push_back(
              {H[k].build, H[k].imbalance, H[k].measured, H[k].repartitioned > 0});
        }
      double bytes = system.distribution().halo_bytes(), ghosts = double(system.n_ghosts());
      double nbrs = system.distribution().n_neighbour_ranks(), ghost_max = ghosts;
      MPI_Allreduce(MPI_IN_PLACE, &bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
      MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_DOUBLE, MPI_SUM, comm);
      MPI_Allreduce(MPI_IN_PLACE, &ghost_max, 1, MPI_DOUBLE, MPI_MAX, comm);
      MPI_Allreduce(MPI_IN_PLACE, &nbrs, 1, MPI_DOUBLE, MPI_MAX, comm);
      const double steps = std::max<double>(1.0, double(counters.steps));
      nlohmann::json wall_law = nullptr;
      if (prm.sph.wall_condition == WallCondition::log_law)
        {
          // mean wall-law force on the walls over the second half of the run
          // (the stress on the water is minus this), and the last evaluation's
          std::array<double, 3> J = wall_impulse, F = system.wall_shear_force();
          MPI_Allreduce(MPI_IN_PLACE, J.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
          MPI_Allreduce(MPI_IN_PLACE, F.data(), 3, MPI_DOUBLE, MPI_SUM, comm);
          const double T = wall_impulse_time;
          wall_law = {{"mean_force_second_half", T > 0 ? nlohmann::json{J[0] / T, J[1] / T, J[2] / T} :
                                                         nlohmann::json(nullptr)},
                      {"averaging_seconds", T},
                      {"final_force", {F[0], F[1], F[2]}},
                      {"units", dim == 2 ? "N/m (x, z, 0)" : "N (x, y, z)"}};
        }
      return {{"threads", omp_get_max_threads()},
              {"wall_law_force", wall_law},
              {"mpi_ranks", ranks},
              {"smoothing_length", system.kernel().l},
              {"neighbour_list_builds", system.neighbour_list().n_builds()},
              {"outer_layer_model",
               prm.sph.mixing_length_outer_layer ? "mixing-length" : "smagorinsky"},
              {"time_integrator",
               prm.sph.integrator == TimeIntegrator::dual ? "dual" :
               prm.sph.integrator == TimeIntegrator::verlet ? "verlet" : "symplectic euler"},
              {"dual_time_stepping",
               prm.sph.integrator == TimeIntegrator::dual ?
                 nlohmann::json{{"advection_steps", system.n_advection_steps()},
                                {"acoustic_steps", system.n_acoustic_steps()},
                                {"acoustic_per_advection",
                                 system.n_advection_steps() > 0 ?
                                   double(system.n_acoustic_steps()) /
                                     system.n_advection_steps() :
                                   0.0}} :
                 nlohmann::json(nullptr)},
              {"stage_seconds", stage_max},
              {"stage_seconds_mean", stage_mean},
              {"load_imbalance",
               {{"max", H.empty() ? 1.0 : hmax},
                {"mean", H.empty() ? 1.0 : hsum / H.size()},
                {"measured_max", H.empty() ? 1.0 : mmax},
                {"measured_mean", H.empty() ? 1.0 : msum / H.size()},
                {"rank_speeds", system.distribution().rank_speeds()},
                {"threshold", system.distribution().imbalance_threshold()},
                {"repartitions", system.distribution().repartitions()},
                {"compute_time_max_over_mean", csum > 0 ? cmax / (csum / ranks) : 1.0},
                {"history_build_predicted_measured_repartitioned", history}}},
              {"halo",
               {{"ghosts_final_mean", ghosts / ranks},
                {"ghosts_final_max", ghost_max},
                {"neighbour_ranks_max", nbrs},
                {"bytes_sent_total", bytes},
                {"bytes_per_step", bytes / steps},
                {"migrated_particles", system.distribution().migrated()}}}};
    }

    void save_checkpoint(std::ostream &o) const override
    {
      put(o, std::uint32_t(0x5453504A)); // "TSPJ": "TSPI" of before the outer-layer distances
      put(o, std::int32_t(dim));
      put(o, t);
      put(o, counters);
      put(o, initial_mass);
      put(o, n_fluid_initial);
      put(o, n_wall);
      {
        // every rank's share summed: the reloaded run keeps it on rank 0
        std::array<double, 3> J = wall_impulse;
        MPI_Allreduce(MPI_IN_PLACE, J.data(), 3, MPI_DOUBLE, MPI_SUM, system.communicator());
        put(o, J);
        put(o, wall_impulse_time);
      }
      put(o, std::uint64_t(system.open_boundaries().size()));
      for (const auto &b : system.open_boundaries())
        {
          put(o, b.state.h);
          put(o, b.state.U);
          put(o, b.U_buffer);
          put(o, b.dry_fluid);
        }
      checkpoint::save(o, system);
      const std::uint64_t ne = writer.entries().size();
      put(o, ne);
      for (const auto &e : writer.entries())
        {
          put(o, e.time);
          put(o, std::uint64_t(e.n));
          put_vector(o, std::vector<char>(e.file.begin(), e.file.end()));
        }
    }

    void load_checkpoint(std::istream &in) override
    {
      std::uint32_t magic = 0;
      std::int32_t  d_in  = 0;
      get(in, magic);
      get(in, d_in);
      if (magic != 0x5453504A || d_in != dim)
        throw InputError("checkpoint: not an SPH checkpoint of dimension " +
                         std::to_string(dim) + " of this tsunamix version");
      get(in, t);
      get(in, counters);
      get(in, initial_mass);
      get(in, n_fluid_initial);
      get(in, n_wall);
      get(in, wall_impulse);
      get(in, wall_impulse_time);
      {
        int r = 0;
        MPI_Comm_rank(system.communicator(), &r);
        if (r != 0)
          wall_impulse = {0.0, 0.0, 0.0};
      }
      auto G = geometry();
      system.set_box(G.box_low, G.box_high);
      system.set_outflow_x(G.outflow_x);
      system.set_open_boundaries(G.boundaries);
      system.set_periodic_x({G.periodic, G.period_x0, G.period_x1});
      system.set_structures(structures.reference);
      std::uint64_t nb = 0;
      get(in, nb);
      if (nb != system.open_boundaries().size())
        throw InputError("checkpoint: written with " + std::to_string(nb) +
                         " open boundaries, this run has " +
                         std::to_string(system.open_boundaries().size()));
      for (std::size_t k = 0; k < nb; ++k)
        {
          SectionState st;
          double       U_particles = 0;
          bool         dry         = false;
          get(in, st.h);
          get(in, st.U);
          get(in, U_particles);
          get(in, dry);
          system.set_open_boundary_state(k, st, U_particles, dry);
        }
      checkpoint::load(in, system);
      std::uint64_t ne = 0;
      get(in, ne);
      std::vector<ParticleFieldWriter::Entry> entries;
      for (std::uint64_t k = 0; k < ne; ++k)
        {
          ParticleFieldWriter::Entry e;
          std::uint64_t              n;
          std::vector<char>          name;
          get(in, e.time);
          get(in, n);
          get_vector(in, name);
          e.n    = n;
          e.file = std::string(name.begin(), name.end());
          entries.push_back(e);
        }
      writer.set_entries(entries);
    }

  private:
    RunParameters       prm;
    double              dx;
    SphSystem<dim>      system;
    std::shared_ptr<const coastal::Bed> bed; ///< Geometry = bathymetry, else null
    Probes<dim>         probes; ///< on system and bed (declared after them)
    StructureSites      structures;
    InflowData          inflow;
    Source              source; ///< coupling: the inlet's prescribed state in time
    InletImposes        source_imposes = InletImposes::discharge; ///< coupling: what the inlet imposes
    std::vector<double> coupling_x; ///< coupling stations
    std::vector<std::array<double, 2>> coupling_sum; ///< sum of dt (h, q) at them
    double              coupling_time = 0; ///< sum of dt
    ParticleFieldWriter writer;
    WorkCounters        counters;
    double              t               = 0;
    std::array<double, 3> wall_impulse{};   ///< log-law: sum dt F_wall, t > end/2, this rank
    double              wall_impulse_time = 0;
    double              initial_mass    = 0;
    std::size_t         n_fluid_initial = 0, n_wall = 0;
  };

  std::unique_ptr<CouplableSolver> make_solver(const RunParameters &prm, MPI_Comm comm,
                                               StructureSites structures)
  {
    if (prm.dimension == 2)
      return std::make_unique<SphSolver<2>>(prm, comm, std::move(structures));
    if (prm.dimension == 3)
      return std::make_unique<SphSolver<3>>(prm, comm, std::move(structures));
    throw InputError("Dimension = " + std::to_string(prm.dimension) +
                     ": SPH runs in 2 (x-z plane) or 3 dimensions");
  }
} // namespace tsunamix::sph
