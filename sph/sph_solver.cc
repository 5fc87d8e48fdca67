#include "sph/sph_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>

#include "common/binary_io.h"
#include "common/errors.h"
#include "sph/dam_break_geometry.h"
#include "sph/particle_output.h"
#include "sph/sph_system.h"

namespace tsunamix::sph
{
  using binary::get;
  using binary::get_vector;
  using binary::put;
  using binary::put_vector;

  template <int dim>
  class SphSolver : public Solver
  {
  public:
    explicit SphSolver(const RunParameters &p)
      : prm(p)
      , dx(p.sph.particle_spacing)
      , system(p.sph, p.sph.particle_spacing)
    {
      if (p.sph.threads > 0)
        omp_set_num_threads(p.sph.threads);
    }

    void prepare() override
    {
      auto G = make_dam_break_geometry<dim>(prm.dam_break, prm.sph, system.eos());
      system.box_low   = G.box_low;
      system.box_high  = G.box_high;
      system.outflow_x = G.outflow_x;
      n_fluid_initial  = G.particles.count(fluid);
      n_wall           = G.particles.count(wall);
      initial_mass     = 0;
      for (std::size_t i = 0; i < G.particles.size(); ++i)
        if (G.particles.kind[i] == fluid)
          initial_mass += G.particles.mass[i];
      system.initialise(std::move(G.particles));
    }

    double time() const override { return t; }

    double stable_time_step() override { return system.stable_time_step(); }

    void advance(const double dt) override
    {
      system.step(dt);
      t += dt;
      ++counters.steps;
      counters.particle_steps = static_cast<double>(system.particle_updates);
      counters.interactions   = static_cast<double>(system.interactions);
    }

    /// Candidates near a vertical line through (x, y_centre).
    template <typename F>
    void for_particles_near(const double x, const double radius, F &&f) const
    {
      const auto  &P     = system.particles();
      const auto   range = system.neighbour_list().x_range(x - radius, x + radius);
      const double yc    = 0.5 * prm.dam_break.channel_width;
      for (std::size_t j = range.first; j < range.second; ++j)
        {
          if (P.kind[j] == gone || std::abs(P.x[0][j] - x) >= radius)
            continue;
          if (dim == 3 && std::abs(P.x[1][j] - yc) >= radius)
            continue;
          f(j);
        }
    }

    /// V_j W(|point - r_j|): the kernel weight of particle j at a probe point.
    double weight(const Vec<dim> &point, const std::size_t j) const
    {
      const auto &P  = system.particles();
      double      r2 = 0;
      for (int d = 0; d < dim; ++d)
        {
          const double dd = point[d] - P.x[d][j];
          r2 += dd * dd;
        }
      const auto &K = system.kernel();
      return r2 < K.support_squared ? P.mass[j] / P.rho[j] * K.value(std::sqrt(r2)) : 0.0;
    }

    double depth_at(const double x) const
    {
      const auto  &P    = system.particles();
      const auto  &K    = system.kernel();
      const double supp = K.support;
      std::vector<std::size_t> near;
      double                   z_top = -1e300;
      bool                     any_fluid = false;
      for_particles_near(x, supp, [&](const std::size_t j) {
        near.push_back(j);
        if (P.kind[j] == fluid)
          {
            any_fluid = true;
            z_top     = std::max(z_top, P.x[dim - 1][j]);
          }
      });
      if (!any_fluid)
        return 0.0;
      Vec<dim> point{};
      point[0] = x;
      if constexpr (dim == 3)
        point[1] = 0.5 * prm.dam_break.channel_width;
      auto colour = [&](const double z) {
        point[dim - 1] = z;
        double c       = 0;
        for (const auto j : near)
          c += weight(point, j);
        return c;
      };
      const double step = dx / 8;
      double       z    = z_top + supp;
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
      std::vector<double> h(xs.size());
#pragma omp parallel for schedule(dynamic, 1)
      for (std::size_t k = 0; k < xs.size(); ++k)
        h[k] = depth_at(xs[k]);
      return h;
    }

    double front_position() const override
    {
      const auto &P     = system.particles();
      double      front = -prm.dam_break.reservoir_length;
      const std::size_t n = P.size();
#pragma omp parallel for reduction(max : front)
      for (std::size_t i = 0; i < n; ++i)
        if (P.kind[i] == fluid && P.n_fluid_neighbours[i] >= 3)
          front = std::max(front, P.x[0][i]);
      return front;
    }

    std::vector<std::array<double, 2>> velocity_profile(const double x) const override
    {
      const auto  &P = system.particles();
      const auto  &K = system.kernel();
      const double h = depth_at(x);
      std::vector<std::array<double, 2>> profile;
      if (h < dx)
        return profile;
      std::vector<std::size_t> near;
      for_particles_near(x, K.support, [&](const std::size_t j) {
        if (P.kind[j] == fluid)
          near.push_back(j);
      });
      for (double z = 0.5 * dx; z < h; z += dx)
        {
          Vec<dim> point{};
          point[0]       = x;
          point[dim - 1] = z;
          if constexpr (dim == 3)
            point[1] = 0.5 * prm.dam_break.channel_width;
          double su = 0, sw = 0;
          for (const auto j : near)
            {
              const double w = weight(point, j);
              su += w * P.v[0][j];
              sw += w;
            }
          if (sw > 0.2)
            profile.push_back({z, su / sw});
        }
      return profile;
    }

    MassBalance mass_balance() const override
    {
      MassBalance m;
      m.initial = initial_mass;
      const auto &P = system.particles();
      double      s = 0;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == fluid)
          s += P.mass[i];
      m.current = s;
      m.outflow = system.outflow_mass;
      return m;
    }

    void write_fields(const std::string &fields_dir) override
    {
      const double start = omp_get_wtime();
      writer.write<dim>(fields_dir, t, system.particles());
      system.times.output += omp_get_wtime() - start;
    }

    nlohmann::json sizes() const override
    {
      return {{"particles", n_fluid_initial},
              {"particles_final", system.particles().count(fluid)},
              {"wall_particles", n_wall},
              {"cells", 0}};
    }

    const WorkCounters &work() const override { return counters; }

    nlohmann::json statistics() const override
    {
      const auto &T = system.times;
      return {{"threads", omp_get_max_threads()},
              {"smoothing_length", system.kernel().l},
              {"neighbour_list_builds", system.neighbour_list().n_builds()},
              {"stage_seconds",
               {{"neighbour_search", T.neighbour_search},
                {"wall", T.wall},
                {"fluid", T.fluid},
                {"integrate", T.integrate},
                {"output", T.output}}}};
    }

    void save_checkpoint(std::ostream &o) const override
    {
      put(o, std::uint32_t(0x54535048)); // "TSPH"
      put(o, std::int32_t(dim));
      put(o, t);
      put(o, counters);
      put(o, initial_mass);
      put(o, n_fluid_initial);
      put(o, n_wall);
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
      if (magic != 0x54535048 || d_in != dim)
        throw InputError("checkpoint: not an SPH checkpoint of dimension " +
                         std::to_string(dim));
      get(in, t);
      get(in, counters);
      get(in, initial_mass);
      get(in, n_fluid_initial);
      get(in, n_wall);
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
      auto G = make_dam_break_geometry<dim>(prm.dam_break, prm.sph, system.eos());
      system.box_low   = G.box_low;
      system.box_high  = G.box_high;
      system.outflow_x = G.outflow_x;
    }

  private:
    RunParameters       prm;
    double              dx;
    SphSystem<dim>      system;
    ParticleFieldWriter writer;
    WorkCounters        counters;
    double              t               = 0;
    double              initial_mass    = 0;
    std::size_t         n_fluid_initial = 0, n_wall = 0;
  };

  std::unique_ptr<Solver> make_solver(const RunParameters &prm)
  {
    if (prm.dimension == 2)
      return std::make_unique<SphSolver<2>>(prm);
    if (prm.dimension == 3)
      return std::make_unique<SphSolver<3>>(prm);
    throw InputError("Dimension = " + std::to_string(prm.dimension) +
                     ": SPH runs in 2 (x-z plane) or 3 dimensions");
  }
} // namespace tsunamix::sph
