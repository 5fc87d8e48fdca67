#include "sph/sph_solver.h"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <mpi.h>
#include <istream>
#include <ostream>

#include "common/binary_io.h"
#include "common/errors.h"
#include "sph/dam_break_geometry.h"
#include "common/exact_sum.h"
#include "sph/gravity.h"
#include "sph/particle_output.h"
#include "sph/sph_system.h"

namespace tsunamix::sph
{
  using binary::get;
  using binary::get_vector;
  using binary::put;
  using binary::put_vector;

  template <int dim>
  class SphSolver : public CouplableSolver, public ExtraParticlesFace
  {
  public:
    explicit SphSolver(const RunParameters &p, MPI_Comm comm, StructureSites s)
      : prm(p)
      , dx(p.sph.particle_spacing)
      , system(p.sph, p.sph.particle_spacing, comm)
      , structures(std::move(s))
    {
      if (p.sph.threads > 0)
        omp_set_num_threads(p.sph.threads);
    }

    void prepare() override
    {
      auto G = geometry();
      system.box_low   = G.box_low;
      system.box_high  = G.box_high;
      system.outflow_x = G.outflow_x;
      system.boundaries = G.boundaries;
      system.periodic_x = {G.periodic, G.period_x0, G.period_x1};
      for (const auto &e : extra_fluid)
        {
          std::array<double, dim> x;
          for (int d = 0; d < dim; ++d)
            x[d] = e[d];
          const double rho0 = system.eos().rho0;
          G.particles.add(x, rho0, rho0 * std::pow(dx, dim), fluid);
        }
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
      auto &B = system.boundaries;
      if (B.empty() && coupling_x.empty())
        return;
      std::vector<double> xs;
      for (const auto &b : B)
        xs.push_back(station(b));
      xs.insert(xs.end(), coupling_x.begin(), coupling_x.end());
      const auto   sec = sections(xs);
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
          auto              &b = B[k];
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
              b.dry_fluid = !(fluid.h > 0.5 * dx);
              SectionState ref{prm.outflow.reference_depth, prm.outflow.reference_velocity};
              if (ref.h < 0)
                ref.h = prm.dam_break.still_water_depth;
              target = b.dry_fluid ? SectionState{0.0, 0.0} :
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
          b.set_state(s, dx, U_particles);
        }
    }

    void add_initial_fluid(const std::vector<std::array<double, 3>> &positions) override
    {
      extra_fluid.insert(extra_fluid.end(), positions.begin(), positions.end());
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
          const auto sec = sections(coupling_x);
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
      counters.particle_steps = static_cast<double>(system.particle_updates);
      counters.interactions   = static_cast<double>(system.interactions);
    }

    /// Probe criterion (docs/theory.md, "Probes"): a fluid particle is
    /// water for the probes if it has at least this many fluid neighbours
    /// within 2l (a single particle has none, a drop of n particles n - 1; a
    /// one-layer sheet about 8, the free surface of a body about 25) ...
    static constexpr unsigned probe_min_neighbours = 5;

    /// ... and belongs to the main body: the x interval of the largest group
    /// (most particles) of such particles that follow one another along x
    /// with no gap wider than the kernel support 2l (particles further apart
    /// do not interact). Buffer particles always count.
    struct MainBody
    {
      bool   any  = false;
      double x_lo = 0, x_hi = 0; ///< m
      bool   contains(const double x) const { return any && x >= x_lo && x <= x_hi; }
    };

    bool probe_candidate(const std::size_t i) const
    {
      const auto &P = system.particles();
      return P.kind[i] == fluid && P.n_fluid_neighbours[i] >= probe_min_neighbours;
    }

    /// The main body from bins of width 2l along x (from the least candidate
    /// x, found first): per bin the number of
    /// candidates and their least and largest x (integer sums and max
    /// reductions, so the same on any number of ranks). A gap wider than 2l
    /// can only lie between two occupied bins, and there it is the next bin's
    /// least x minus the previous one's largest. Collective.
    MainBody main_body() const
    {
      const auto    &P    = system.particles();
      const double   gap  = system.kernel().support;
      const MPI_Comm comm = system.communicator();
      double         range[2] = {-1e300, -1e300}; // {-min x, max x} of the candidates
      for (std::size_t i = 0; i < system.n_owned(); ++i)
        if (probe_candidate(i))
          {
            range[0] = std::max(range[0], -P.x[0][i]);
            range[1] = std::max(range[1], P.x[0][i]);
          }
      if (system.n_ranks() > 1)
        MPI_Allreduce(MPI_IN_PLACE, range, 2, MPI_DOUBLE, MPI_MAX, comm);
      if (!(-range[0] <= range[1]))
        return {};
      const double      x0 = -range[0];
      const std::size_t nb = static_cast<std::size_t>(std::floor((range[1] - x0) / gap)) + 1;
      std::vector<unsigned long long> count(nb, 0);
      std::vector<double>             ext(2 * nb, -1e300); // per bin {-min x, max x}
      for (std::size_t i = 0; i < system.n_owned(); ++i)
        if (probe_candidate(i))
          {
            const double      x = P.x[0][i];
            const std::size_t b = static_cast<std::size_t>(
              std::clamp(std::floor((x - x0) / gap), 0.0, static_cast<double>(nb - 1)));
            ++count[b];
            ext[2 * b]     = std::max(ext[2 * b], -x);
            ext[2 * b + 1] = std::max(ext[2 * b + 1], x);
          }
      if (system.n_ranks() > 1)
        {
          MPI_Allreduce(MPI_IN_PLACE, count.data(), static_cast<int>(nb), MPI_UNSIGNED_LONG_LONG,
                        MPI_SUM, comm);
          MPI_Allreduce(MPI_IN_PLACE, ext.data(), static_cast<int>(2 * nb), MPI_DOUBLE, MPI_MAX,
                        comm);
        }
      MainBody           best;
      unsigned long long best_n = 0, run_n = 0;
      double             run_lo = 0, run_hi = 0;
      auto close_run = [&] {
        if (run_n > best_n)
          {
            best_n = run_n;
            best   = {true, run_lo, run_hi};
          }
      };
      for (std::size_t b = 0; b < nb; ++b)
        {
          if (count[b] == 0)
            continue;
          const double lo = -ext[2 * b], hi = ext[2 * b + 1];
          if (run_n > 0 && lo - run_hi > gap)
            {
              close_run();
              run_n = 0;
            }
          if (run_n == 0)
            run_lo = lo;
          run_n += count[b];
          run_hi = hi;
        }
      close_run();
      return best;
    }

    /// What a probe needs of one particle near its vertical line.
    struct Near
    {
      std::uint64_t id;
      double        x[dim];
      double        volume; ///< m / rho
      double        u;      ///< horizontal velocity
      double        p;      ///< pressure, Pa
      double        rho;    ///< density, kg/m^3
      std::uint8_t  kind;
    };

    /// Every rank's owned live particles within the kernel support of one
    /// of the vertical lines at @p xs (centre line in 3D), gathered on every
    /// rank and sorted by (x, id): the probes see the same particles in the
    /// same order on any number of ranks. Fluid particles that fail the probe
    /// criterion (probe_min_neighbours, main_body()) are left out. Collective.
    std::vector<Near> gather_near(std::vector<double> xs, const bool fluid_only,
                                  const bool all_y = false) const
    {
      const MainBody body = main_body();
      const auto  &P    = system.particles();
      const double supp = system.kernel().support;
      const double yc   = 0.5 * prm.dam_break.channel_width;
      std::sort(xs.begin(), xs.end());
      std::vector<Near> mine;
      if (!xs.empty())
        {
          const auto range = system.neighbour_list().x_range(xs.front() - supp, xs.back() + supp);
          // periodic x: the images beyond the ends too (a line near x0 sees
          // the water near x1 across the seam); without it there are none
          std::vector<std::size_t> candidates;
          for (std::size_t j = range.first; j < std::min(range.second, system.n_owned()); ++j)
            candidates.push_back(j);
          for (std::size_t j = system.periodic_images_begin(); j < P.size(); ++j)
            candidates.push_back(j);
          for (const std::size_t j : candidates)
            {
              if (P.kind[j] == gone || P.kind[j] == dormant ||
                  (fluid_only && !acts_as_fluid(P.kind[j])))
                continue;
              if (dim == 3 && !all_y && std::abs(P.x[1][j] - yc) >= supp)
                continue;
              const double xj = P.x[0][j];
              // periodic x: one body by construction (the images lie beyond it)
              const bool in_body = system.periodic_x.on || body.contains(xj);
              if (P.kind[j] == fluid && !(probe_candidate(j) && in_body))
                continue;
              const auto   it = std::lower_bound(xs.begin(), xs.end(), xj - supp);
              if (it == xs.end() || *it > xj + supp)
                continue;
              Near q;
              q.id = P.id[j];
              for (int d = 0; d < dim; ++d)
                q.x[d] = P.x[d][j];
              q.volume = P.mass[j] / P.rho[j];
              q.u      = P.v[0][j];
              q.p      = P.p[j];
              q.rho    = P.rho[j];
              q.kind   = P.kind[j];
              mine.push_back(q);
            }
        }
      std::vector<Near> all;
      const MPI_Comm    comm = system.communicator();
      const int         size = system.n_ranks();
      if (size == 1)
        all = std::move(mine);
      else
        {
          int              n = static_cast<int>(mine.size() * sizeof(Near));
          std::vector<int> counts(size), offsets(size, 0);
          MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
          for (int r = 1; r < size; ++r)
            offsets[r] = offsets[r - 1] + counts[r - 1];
          all.resize((offsets[size - 1] + counts[size - 1]) / sizeof(Near));
          MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(),
                         MPI_BYTE, comm);
        }
      std::sort(all.begin(), all.end(), [](const Near &a, const Near &b) {
        return a.x[0] < b.x[0] || (a.x[0] == b.x[0] && a.id < b.id);
      });
      return all;
    }

    /// The gathered particles within the support of the line at @p x.
    static std::pair<std::size_t, std::size_t> line_range(const std::vector<Near> &near,
                                                          const double x, const double supp)
    {
      auto lo = std::lower_bound(near.begin(), near.end(), x - supp,
                                 [](const Near &a, const double v) { return a.x[0] < v; });
      auto hi = std::upper_bound(near.begin(), near.end(), x + supp,
                                 [](const double v, const Near &a) { return v < a.x[0]; });
      return {static_cast<std::size_t>(lo - near.begin()),
              static_cast<std::size_t>(hi - near.begin())};
    }

    /// V_j W(|point - r_j|): the kernel weight of particle q at a probe point.
    double weight(const Vec<dim> &point, const Near &q) const
    {
      double r2 = 0;
      for (int d = 0; d < dim; ++d)
        {
          const double dd = point[d] - q.x[d];
          r2 += dd * dd;
        }
      const auto &K = system.kernel();
      return r2 < K.support_squared ? q.volume * K.value(std::sqrt(r2)) : 0.0;
    }

    /// {sum V_j W u_j, sum V_j W} over @p near at @p point (Shepard numerator, denominator).
    std::pair<double, double> shepard_u(const Vec<dim> &point,
                                        const std::vector<const Near *> &near) const
    {
      double su = 0, sw = 0;
      for (const Near *p : near)
        {
          const double w = weight(point, *p);
          su += w * p->u;
          sw += w;
        }
      return {su, sw};
    }

    double depth_at(const double x, const std::vector<Near> &gathered) const
    {
      return depth_at(x, 0.5 * prm.dam_break.channel_width, gathered);
    }

    /// Depth at (x, y) (y unused in 2D) from the gathered particles.
    double depth_at(const double x, const double y, const std::vector<Near> &gathered) const
    {
      const auto  &K    = system.kernel();
      const double supp = K.support;
      const auto [b, e] = line_range(gathered, x, supp);
      std::vector<const Near *> near;
      double                    z_top     = -1e300;
      bool                      any_fluid = false;
      for (std::size_t k = b; k < e; ++k)
        {
          const Near &q = gathered[k];
          if (std::abs(q.x[0] - x) >= supp)
            continue;
          if (dim == 3 && std::abs(q.x[1] - y) >= supp)
            continue;
          near.push_back(&q);
          if (acts_as_fluid(q.kind))
            {
              any_fluid = true;
              z_top     = std::max(z_top, q.x[dim - 1]);
            }
        }
      if (!any_fluid)
        return 0.0;
      Vec<dim> point{};
      point[0] = x;
      if constexpr (dim == 3)
        point[1] = y;
      auto colour = [&](const double z) {
        point[dim - 1] = z;
        double c       = 0;
        for (const Near *q : near)
          c += weight(point, *q);
        return c;
      };
      const double step    = dx / 8;
      double       z       = z_top + supp;
      double       c_above = colour(z);
      while (z > 0)
        {
          const double z_below = std::max(0.0, z - step);
          const double c_below = colour(z_below);
          if (c_below >= 0.5)
            {
              // linear interpolation of the 1/2 crossing
              const double w = (c_below - 0.5) / std::max(c_below - c_above, 1e-300);
              return std::max(0.0, z_below + w * (z - z_below));
            }
          z       = z_below;
          c_above = c_below;
          if (z <= 0)
            break;
        }
      return 0.0;
    }

    std::vector<double> depths(const std::vector<double> &xs) const override
    {
      const double start    = omp_get_wtime();
      const auto   gathered = gather_near(xs, false);
      std::vector<double> h(xs.size());
#pragma omp parallel for schedule(dynamic, 1)
      for (std::size_t k = 0; k < xs.size(); ++k)
        h[k] = depth_at(xs[k], gathered);
      probe_seconds += omp_get_wtime() - start;
      return h;
    }

    /// Depth h and discharge q = int_0^h u dz (Shepard-interpolated u over
    /// the fluid and buffer particles, midpoint rule in steps of dx/4) at
    /// (x, y) from the gathered particles.
    std::array<double, 2> section_at(const double x, const double y,
                                     const std::vector<Near> &gathered) const
    {
      const auto  &K = system.kernel();
      const double h = depth_at(x, y, gathered);
      if (!(h > 0))
        return {0.0, 0.0};
      std::vector<const Near *> near;
      const auto [b, e] = line_range(gathered, x, K.support);
      for (std::size_t k = b; k < e; ++k)
        if (acts_as_fluid(gathered[k].kind) &&
            (dim == 2 || std::abs(gathered[k].x[1] - y) < K.support))
          near.push_back(&gathered[k]);
      const double dz = 0.25 * dx;
      const int    nz = std::max(1, static_cast<int>(std::ceil(h / dz)));
      double       q  = 0;
      for (int m = 0; m < nz; ++m)
        {
          Vec<dim> point{};
          point[0]       = x;
          point[dim - 1] = (m + 0.5) * h / nz;
          if constexpr (dim == 3)
            point[1] = y;
          const auto [su, sw] = shepard_u(point, near);
          if (sw > 0)
            q += su / sw * h / nz;
        }
      return {h, q};
    }

    /// Section means at every @p xs: {h, q}, in 3D averaged over lines
    /// across the width (spacing about l, none closer than l to a side
    /// wall). Collective; the same on any number of ranks.
    std::vector<std::array<double, 2>> sections(const std::vector<double> &xs) const
    {
      const double start    = omp_get_wtime();
      const auto   gathered = gather_near(xs, false, dim == 3);
      std::vector<double> ys{0.5 * prm.dam_break.channel_width};
      if constexpr (dim == 3)
        {
          const double W = prm.dam_break.channel_width, l = system.kernel().l;
          const int    n = std::max(1, static_cast<int>(std::lround((W - 2 * l) / l)) + 1);
          ys.clear();
          for (int m = 0; m < n; ++m)
            ys.push_back(n == 1 ? 0.5 * W : l + m * (W - 2 * l) / (n - 1));
        }
      std::vector<std::array<double, 2>> out(xs.size(), {0.0, 0.0});
#pragma omp parallel for schedule(dynamic, 1)
      for (std::size_t k = 0; k < xs.size(); ++k)
        for (const double y : ys)
          {
            const auto s = section_at(xs[k], y, gathered);
            out[k][0] += s[0] / ys.size();
            out[k][1] += s[1] / ys.size();
          }
      probe_seconds += omp_get_wtime() - start;
      return out;
    }

    std::vector<double> discharges(const std::vector<double> &xs) const override
    {
      std::vector<double> q;
      for (const auto &s : sections(xs))
        q.push_back(s[1]);
      return q;
    }

    /// The downstream end of the main body (main_body()): isolated particles
    /// and drops ahead of it do not count. Collective.
    double front_position() const override
    {
      const MainBody body = main_body();
      return body.any ? body.x_hi : -prm.dam_break.reservoir_length;
    }

    std::vector<std::array<double, 2>> velocity_profile(const double x) const override
    {
      const auto  &K        = system.kernel();
      const auto   gathered = gather_near({x}, false);
      const double h        = depth_at(x, gathered);
      std::vector<std::array<double, 2>> profile;
      if (h < dx)
        return profile;
      std::vector<const Near *> near;
      const auto [b, e] = line_range(gathered, x, K.support);
      for (std::size_t k = b; k < e; ++k)
        if (acts_as_fluid(gathered[k].kind))
          near.push_back(&gathered[k]);
      for (double z = 0.5 * dx; z < h; z += dx)
        {
          Vec<dim> point{};
          point[0]       = x;
          point[dim - 1] = z;
          if constexpr (dim == 3)
            point[1] = 0.5 * prm.dam_break.channel_width;
          const auto [su, sw] = shepard_u(point, near);
          if (sw > 0.2)
            profile.push_back({z, su / sw});
        }
      return profile;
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

    /// The unit normal of the structure face under each probe point: that
    /// of the nearest structure wall particle of the surface layer whose
    /// face the point is on, n . (x - x_w) > dx/4 (the face lies dx/2 from
    /// the particle along n; a particle at an edge may carry the other
    /// face's normal, e.g. the bottom's of a box on the bed), the smallest
    /// (distance, id) over every rank, so the same on any rank count; 0 if
    /// there is none. Collective.
    std::vector<Vec<dim>> face_normals(const std::vector<std::array<double, 3>> &points) const
    {
      const auto           &P = system.particles();
      const int             n = static_cast<int>(points.size());
      // per probe: (distance^2, id, normal)
      std::vector<double> best(static_cast<std::size_t>(n) * (2 + dim), 0.0);
      for (int k = 0; k < n; ++k)
        {
          double *b = &best[k * (2 + dim)];
          b[0]      = std::numeric_limits<double>::infinity();
          const double pk[3] = {points[k][0], dim == 3 ? points[k][1] : points[k][2], points[k][2]};
          for (std::size_t j = 0; j < system.n_owned(); ++j)
            {
              if (P.kind[j] != wall || P.body[j] < 1)
                continue;
              double nn = 0, r2 = 0, on = 0;
              for (int d = 0; d < dim; ++d)
                {
                  nn += P.normal[d][j] * P.normal[d][j];
                  r2 += (P.x[d][j] - pk[d]) * (P.x[d][j] - pk[d]);
                  on += P.normal[d][j] * (pk[d] - P.x[d][j]);
                }
              if (nn == 0 || on <= 0.25 * prm.sph.particle_spacing || r2 > b[0] ||
                  (r2 == b[0] && double(P.id[j]) >= b[1]))
                continue;
              b[0] = r2;
              b[1] = double(P.id[j]);
              for (int d = 0; d < dim; ++d)
                b[2 + d] = P.normal[d][j];
            }
        }
      const MPI_Comm comm = system.communicator();
      int            size = 1;
      MPI_Comm_size(comm, &size);
      std::vector<double> all(best.size() * size);
      MPI_Allgather(best.data(), static_cast<int>(best.size()), MPI_DOUBLE, all.data(),
                    static_cast<int>(best.size()), MPI_DOUBLE, comm);
      std::vector<Vec<dim>> out(n);
      for (int k = 0; k < n; ++k)
        {
          const double *w = nullptr;
          for (int r = 0; r < size; ++r)
            {
              const double *c = &all[(static_cast<std::size_t>(r) * n + k) * (2 + dim)];
              if (std::isfinite(c[0]) && (!w || c[0] < w[0] || (c[0] == w[0] && c[1] < w[1])))
                w = c;
            }
          for (int d = 0; d < dim; ++d)
            out[k][d] = w ? w[2 + d] : 0.0;
        }
      return out;
    }

    std::vector<std::array<double, 3>>
    probe_normals(const std::vector<std::array<double, 3>> &points) const override
    {
      if (probe_normal.size() != points.size()) // else those pressures() found
        probe_normal = face_normals(points);
      std::vector<std::array<double, 3>> out;
      for (const auto &n : probe_normal)
        out.push_back(dim == 3 ? std::array<double, 3>{n[0], n[1], n[dim - 1]} :
                                 std::array<double, 3>{n[0], 0.0, n[dim - 1]});
      return out;
    }

    /// Shepard interpolation of the fluid pressure carried to the probe
    /// point x by the hydrostatic head, the wall particles' own extrapolation
    /// (Adami et al. 2012, eq. 27, static wall):
    /// p(x) = sum_f V_f W_f (p_f + rho_f g (z_f - z)) / sum_f V_f W_f over the
    /// fluid and buffer particles on the water's side of the probe's face
    /// only, n . (x_f - x) > 0 with n the face's normal (probe_normals): the
    /// support 2 l can be wider than the structure, whose other side must
    /// not be seen; 0 where sum_f V_f W_f < 0.1 (dry). docs/theory.md.
    std::vector<double> pressures(const std::vector<std::array<double, 3>> &points) const override
    {
      const double        start = omp_get_wtime();
      if (probe_normal.size() != points.size())
        probe_normal = face_normals(points);
      std::vector<double> xs;
      for (const auto &q : points)
        xs.push_back(q[0]);
      const auto          gathered = gather_near(xs, true, true);
      const double        supp     = system.kernel().support;
      const double        g        = prm.sph.gravity;
      std::vector<double> out(points.size(), 0.0);
      for (std::size_t k = 0; k < points.size(); ++k)
        {
          Vec<dim> point;
          point[0]       = points[k][0];
          point[dim - 1] = points[k][2];
          if constexpr (dim == 3)
            point[1] = points[k][1];
          const auto [b, e] = line_range(gathered, point[0], supp);
          const Vec<dim> &nk = probe_normal[k];
          double sp = 0, sw = 0;
          for (std::size_t m = b; m < e; ++m)
            {
              const Near &q    = gathered[m];
              double      side = 0;
              for (int d = 0; d < dim; ++d)
                side += nk[d] * (q.x[d] - point[d]);
              if (side <= 0.0 && norm<dim>(nk) > 0.0)
                continue; // behind the face
              const double w = weight(point, q);
              sp += w * (q.p + q.rho * g * (q.x[dim - 1] - point[dim - 1]));
              sw += w;
            }
          out[k] = sw >= 0.1 ? sp / sw : 0.0;
        }
      probe_seconds += omp_get_wtime() - start;
      return out;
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
      system.times.output += omp_get_wtime() - start;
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
      auto           T     = system.times;
      T.probes             = probe_seconds;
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
      const auto    &H = system.balance_history;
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
      double bytes = system.halo_bytes(), ghosts = double(system.n_ghosts());
      double nbrs = system.n_neighbour_ranks(), ghost_max = ghosts;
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
                 nlohmann::json{{"advection_steps", system.advection_steps},
                                {"acoustic_steps", system.acoustic_steps},
                                {"acoustic_per_advection",
                                 system.advection_steps > 0 ?
                                   double(system.acoustic_steps) / system.advection_steps : 0.0}} :
                 nlohmann::json(nullptr)},
              {"stage_seconds", stage_max},
              {"stage_seconds_mean", stage_mean},
              {"load_imbalance",
               {{"max", H.empty() ? 1.0 : hmax},
                {"mean", H.empty() ? 1.0 : hsum / H.size()},
                {"measured_max", H.empty() ? 1.0 : mmax},
                {"measured_mean", H.empty() ? 1.0 : msum / H.size()},
                {"rank_speeds", system.rank_speeds()},
                {"threshold", system.imbalance_threshold},
                {"repartitions", system.repartitions},
                {"compute_time_max_over_mean", csum > 0 ? cmax / (csum / ranks) : 1.0},
                {"history_build_predicted_measured_repartitioned", history}}},
              {"halo",
               {{"ghosts_final_mean", ghosts / ranks},
                {"ghosts_final_max", ghost_max},
                {"neighbour_ranks_max", nbrs},
                {"bytes_sent_total", bytes},
                {"bytes_per_step", bytes / steps},
                {"migrated_particles", system.migrated}}}};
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
      put(o, std::uint64_t(system.boundaries.size()));
      for (const auto &b : system.boundaries)
        {
          put(o, b.state.h);
          put(o, b.state.U);
          put(o, b.U_buffer);
          put(o, b.dry_fluid);
        }
      system.save(o);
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
      system.box_low    = G.box_low;
      system.box_high   = G.box_high;
      system.outflow_x  = G.outflow_x;
      system.boundaries = G.boundaries;
      system.periodic_x = {G.periodic, G.period_x0, G.period_x1};
      system.set_structures(structures.reference);
      std::uint64_t nb = 0;
      get(in, nb);
      if (nb != system.boundaries.size())
        throw InputError("checkpoint: written with " + std::to_string(nb) +
                         " open boundaries, this run has " +
                         std::to_string(system.boundaries.size()));
      for (auto &b : system.boundaries)
        {
          SectionState st;
          double       U_particles = 0;
          get(in, st.h);
          get(in, st.U);
          get(in, U_particles);
          get(in, b.dry_fluid);
          b.set_state(st, dx, U_particles);
        }
      system.load(in);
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
    StructureSites      structures;
    InflowData          inflow;
    Source              source; ///< coupling: the inlet's prescribed state in time
    InletImposes        source_imposes = InletImposes::discharge; ///< coupling: what the inlet imposes
    std::vector<double> coupling_x; ///< coupling stations
    std::vector<std::array<double, 3>> extra_fluid; ///< ExtraParticlesFace
    std::vector<std::array<double, 2>> coupling_sum; ///< sum of dt (h, q) at them
    double              coupling_time = 0; ///< sum of dt
    ParticleFieldWriter writer;
    WorkCounters        counters;
    double              t               = 0;
    std::array<double, 3> wall_impulse{};   ///< log-law: sum dt F_wall, t > end/2, this rank
    double              wall_impulse_time = 0;
    mutable double      probe_seconds   = 0;
    mutable std::vector<Vec<dim>> probe_normal; ///< pressures(): the faces' normals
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
