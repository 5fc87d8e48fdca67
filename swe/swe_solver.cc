// SweSolver<dim>: parameters, initial state, time stepping, probes, checkpoints.
#include "swe/solver_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/binary_io.h"
#include "common/errors.h"
#include "common/exact_sum.h"
#include "swe/hyperbolic_system.h"

namespace tsunamix::swe
{
  // ------------------------------------------------------------ parameters
  Hydrograph Hydrograph::parse(const std::string &text)
  {
    Hydrograph         h;
    std::istringstream in(text);
    std::string        item;
    while (std::getline(in, item, ','))
      {
        if (item.find_first_not_of(" \t") == std::string::npos)
          continue;
        const auto colon = item.find(':');
        try
          {
            if (colon == std::string::npos)
              throw std::invalid_argument("no ':'");
            std::size_t  used = 0;
            const double ti   = std::stod(item.substr(0, colon), &used);
            const double Qi   = std::stod(item.substr(colon + 1), &used);
            if (!std::isfinite(ti) || !std::isfinite(Qi) || Qi < 0)
              throw std::invalid_argument("bad number");
            if (!h.points.empty() && ti <= h.points.back().first)
              throw std::invalid_argument("times must increase");
            h.points.emplace_back(ti, Qi);
          }
        catch (const std::exception &)
          {
            throw InputError("parameter SWE/Inflow hydrograph = '" + text + "': entry '" + item +
                             "' is not 'time:discharge' with increasing times and discharge "
                             ">= 0 (e.g. 0:0.1, 10:0.2)");
          }
      }
    return h;
  }

  double Hydrograph::operator()(const double t) const
  {
    if (points.empty())
      return 0.0;
    if (t <= points.front().first)
      return points.front().second;
    if (t >= points.back().first)
      return points.back().second;
    const auto it = std::upper_bound(points.begin(), points.end(), t,
                                     [](double x, const auto &p) { return x < p.first; });
    const auto &[t1, Q1] = *it;
    const auto &[t0, Q0] = *(it - 1);
    return Q0 + (Q1 - Q0) * (t - t0) / (t1 - t0);
  }

  void check_parameters(const RunParameters &prm)
  {
    const auto &s  = prm.swe;
    const auto &db = prm.dam_break;
    auto fail = [](const std::string &name, const std::string &what) {
      throw InputError("parameter " + name + " " + what);
    };
    if (prm.dimension != 1 && prm.dimension != 2)
      fail("Dimension", "= " + std::to_string(prm.dimension) + ": SWE mode allows 1 or 2");
    if (!(s.cell_size > 0) || !std::isfinite(s.cell_size))
      fail("SWE/Cell size", "= " + std::to_string(s.cell_size) + ": must be > 0 m");
    const bool coastal = prm.geometry == Geometry::bathymetry;
    if (coastal && s.coupled && prm.dimension != 1)
      fail("Geometry", "= bathymetry: coupled with the 1D SWE only (Dimension = 2); the 3D/2D "
                       "coupled coastal runs are not yet");
    if (coastal && !s.mesh_file.empty())
      fail("SWE/Mesh file", "cannot be used with Geometry = bathymetry (the mesh covers the "
                            "raster's extent)");
    if ((prm.dimension == 1 || s.mesh_file.empty()) && !s.coupled && !coastal)
      if (s.cell_size > (db.reservoir_length > 0 ?
                           std::min(db.reservoir_length, db.channel_length) :
                           db.channel_length))
        fail("SWE/Cell size", "= " + std::to_string(s.cell_size) +
                                " m: must not exceed the reservoir and channel lengths");
    if (!(db.impoundment_depth > 0))
      fail("Dam break/Impoundment depth", "must be > 0 m (a depth cannot be negative)");
    if (!(db.still_water_depth >= 0))
      fail("Dam break/Still water depth", "must be >= 0 m (a depth cannot be negative)");
    if (!coastal && (!(db.reservoir_length > 0 || (db.reservoir_length == 0 && db.reservoir_end == ReservoirEnd::inflow)) ||
        !(db.channel_length > 0 || s.coupled)))
      fail("Dam break/Reservoir length and Channel length",
           "must be > 0 m (Reservoir length = 0 only with Reservoir end = inflow)");
    if (prm.dimension == 2 && !(db.channel_width > 0))
      fail("Dam break/Channel width", "must be > 0 m in 2D");
    if (!(s.cfl_number > 0 && s.cfl_number <= 1))
      fail("SWE/CFL number", "= " + std::to_string(s.cfl_number) + ": must be in (0, 1]");
    if (!(s.dry_depth > 0) || !(s.dry_depth < db.impoundment_depth))
      fail("SWE/Dry depth", "= " + std::to_string(s.dry_depth) +
                              ": must be > 0 and below the impoundment depth");
    if (s.polynomial_degree != 1)
      fail("SWE/Polynomial degree", "= " + std::to_string(s.polynomial_degree) +
                                      ": only 1 (continuous Q1) is implemented");
    if (!(s.darcy_friction_factor >= 0))
      fail("SWE/Darcy friction factor", "must be >= 0");
    if (s.bathymetry != "flat" && s.bathymetry != "bump")
      fail("SWE/Bathymetry", "= '" + s.bathymetry + "': allowed: flat | bump");
    if (s.bathymetry == "bump" && !(s.bump_half_width > 0))
      fail("SWE/Bump half width", "must be > 0 m");
    if (s.initial_state != "dam break" && s.initial_state != "lake at rest")
      fail("SWE/Initial state", "= '" + s.initial_state + "': allowed: dam break | lake at rest");
    if (!(s.smoothness_power > 0))
      fail("SWE/Smoothness power", "must be > 0");
    if (!(s.state_depth >= 0))
      fail("SWE/State depth", "must be >= 0 m (a depth cannot be negative)");
    const auto left  = parse_boundary_kind(s.left_boundary, "SWE/Left boundary");
    const auto right = s.right_boundary == "auto" ?
                         (db.open_end ? BoundaryKind::outflow : BoundaryKind::wall) :
                         parse_boundary_kind(s.right_boundary, "SWE/Right boundary");
    const auto hydro = Hydrograph::parse(s.inflow_hydrograph);
    if ((left == BoundaryKind::inflow || right == BoundaryKind::inflow) && hydro.points.empty())
      fail("SWE/Inflow hydrograph", "is empty but a boundary is of type inflow: give "
                                    "'time:discharge, ...' (m^3/s; per unit width in 1D)");
    if (prm.dimension == 1 && !s.mesh_file.empty())
      fail("SWE/Mesh file", "is only used in 2D (Dimension = 2)");
  }

  // ------------------------------------------------------------ solver
  template <int dim>
  SweSolver<dim>::SweSolver(const RunParameters &prm_in, MPI_Comm comm, SolidFootprint solid)
    : prm(prm_in)
    , comm(comm)
    , offline(comm, prm, std::move(solid))
  {
    check_parameters(prm);
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &n_ranks);
    hydrograph = Hydrograph::parse(prm.swe.inflow_hydrograph);
    if (prm.geometry == Geometry::bathymetry)
      {
        // with waves the seaward end is the generating-absorbing boundary
        if (prm.waves.type != WaveType::none)
          prm.swe.left_boundary = "state";
        if (prm.waves.type == WaveType::surface_elevation)
          incoming = coastal::Table::read(prm.waves.file, "Waves/File", "t", "eta");
      }
  }


  template <int dim>
  double SweSolver<dim>::incoming_elevation(const double time) const
  {
    if (incoming.a.empty() || time < incoming.a.front() || time > incoming.a.back())
      return 0.0;
    return incoming(time);
  }


  template <int dim>
  void SweSolver<dim>::set_coastal_state()
  {
    const auto  &g     = offline.graph;
    const auto  &w     = prm.waves;
    const double level = w.still_water_level;
    std::optional<coastal::SolitaryWave> wave;
    if (w.type == WaveType::solitary)
      wave = coastal::SolitaryWave{w.height,
                                   level - offline.bed->z(w.crest_position, offline.y_centre),
                                   w.crest_position, prm.gravity()};
    for (unsigned i = 0; i < g.n_relevant; ++i)
      {
        const double d = level - g.z[i]; // still depth (< 0: land)
        U.h[i]         = std::max(0.0, d);
        for (int c = 0; c < dim; ++c)
          U.q[c][i] = 0.0;
        // the wave rides on the sea only: land above the level stays dry
        if (wave && d > 0)
          {
            const double x = g.x[0][i];
            U.h[i] += wave->elevation(x);
            U.q[0][i] = U.h[i] * wave->velocity(x, d);
          }
      }
  }


  template <int dim>
  SweSolver<dim>::~SweSolver()
  {
    free_windows();
  }


  template <int dim>
  void SweSolver<dim>::free_windows()
  {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized)
      for (auto &w : windows)
        MPI_Win_free(&w);
    windows.clear();
  }


  template <int dim>
  void SweSolver<dim>::create_windows()
  {
    // collective (prepare): expose the owned coordinates, h, q and ledger
    free_windows();
    const auto &g = offline.graph;
    for (int c = 0; c < dim; ++c)
      coordinates[c].assign(g.x[c].begin(), g.x[c].begin() + g.n_owned);
    for (auto &l : ledger_dof)
      l.assign(g.n_owned, 0.0);
    scatter_ledger();
    owned_per_rank.resize(n_ranks);
    unsigned n = g.n_owned;
    MPI_Allgather(&n, 1, MPI_UNSIGNED, owned_per_rank.data(), 1, MPI_UNSIGNED, comm);
    if (n_ranks == 1)
      return; // rank 0 reads its own data directly
    auto expose = [&](double *data, std::size_t size) {
      MPI_Win w;
      MPI_Win_create(data, MPI_Aint(size * sizeof(double)), sizeof(double), MPI_INFO_NULL, comm,
                     &w);
      windows.push_back(w);
    };
    for (int c = 0; c < dim; ++c)
      expose(coordinates[c].data(), g.n_owned);
    expose(U.h.data(), g.n_owned);
    for (int c = 0; c < dim; ++c)
      expose(U.q[c].data(), g.n_owned);
    for (auto &l : ledger_dof)
      expose(l.data(), g.n_owned);
    if (coastal())
      {
        expose(max_h.data(), g.n_owned);
        expose(max_hu2.data(), g.n_owned);
      }
  }


  template <int dim>
  void SweSolver<dim>::scatter_ledger()
  {
    const auto &g = offline.graph;
    for (std::size_t k = 0; k < g.boundary.size(); ++k)
      {
        const auto &b = g.boundary[k];
        if (const int l = ledger_slot(b.boundary_id); l >= 0)
          ledger_dof[l][b.index] = U.ledger.flux[k];
      }
  }


  template <int dim>
  void SweSolver<dim>::set_initial_state()
  {
    const auto  &g  = offline.graph;
    const auto  &db = prm.dam_break;
    const bool   lake = prm.swe.initial_state == "lake at rest";
    U.resize(g.n_relevant, g.boundary.size());
    t = 0.0;
    if (prm.geometry == Geometry::bathymetry)
      return set_coastal_state();
    for (unsigned i = 0; i < g.n_relevant; ++i)
      {
        const double x     = std::abs(g.x[0][i]) < 1e-8 * prm.swe.cell_size ? 0.0 : g.x[0][i];
        // a node on the dam line gets the mean level: the lumped mass then
        // holds exactly the volume of the discontinuous initial data
        const double level = lake ? db.impoundment_depth :
                             x < 0.0 ? db.impoundment_depth :
                             x > 0.0 ? db.still_water_depth :
                                       0.5 * (db.impoundment_depth + db.still_water_depth);
        U.h[i] = std::max(0.0, level - g.z[i]);
      }
    t = 0.0;
  }


  template <int dim>
  void SweSolver<dim>::prepare()
  {
    offline.setup();
    const auto &g = offline.graph;

    typename HyperbolicModule<dim>::Settings settings;
    settings.cfl_number       = prm.swe.cfl_number;
    settings.dry_depth        = prm.swe.dry_depth;
    settings.friction_factor  = prm.swe.darcy_friction_factor;
    settings.second_order     = prm.swe.second_order;
    settings.smoothness_power = prm.swe.smoothness_power;
    settings.gravity          = prm.gravity();
    hyperbolic = std::make_unique<HyperbolicModule<dim>>(g, settings);

    auto  &bd = hyperbolic->boundary_data();
    double width = 0.0;
    for (const auto &b : g.boundary)
      if (b.kind == BoundaryKind::inflow)
        width += std::sqrt(dot(b.N, b.N));
    MPI_Allreduce(MPI_IN_PLACE, &width, 1, MPI_DOUBLE, MPI_SUM, comm);
    bd.inflow_width     = width > 0 ? width : 1.0;
    bd.inflow_discharge = [this](double time) { return hydrograph(time); };
    // SWE-only runs: the constant SWE/State depth and velocity on every
    // state boundary until a coupling sets a function per boundary id
    const double h_s = prm.swe.state_depth, u_s = prm.swe.state_velocity;
    bd.exterior = [this, h_s, u_s](int id, double time, const Vec<dim> &x) {
      ExteriorState<dim> e;
      const auto it = exterior.find(id);
      if (it == exterior.end())
        {
          e.h    = h_s;
          e.v[0] = u_s;
          return e;
        }
      const auto s = it->second(time, x[0], dim > 1 ? x[dim - 1] : 0.0);
      e.h = s[0];
      for (int c = 0; c < dim; ++c)
        e.v[c] = s[1 + c];
      return e;
    };

    if (prm.geometry == Geometry::bathymetry)
      {
        // the seaward boundary's exterior: the still sea plus the incoming
        // wave alone (docs/swe.md §9)
        const double level = prm.waves.still_water_level;
        const double grav  = prm.gravity();
        exterior.emplace(upstream_boundary_id, [this, level, grav](double time, double x, double y) {
          // the still depth at the boundary point (it varies along a 2D sea boundary)
          const double d_sea = std::max(0.0, level - offline.bed->z(x, y));
          const auto   s = coastal::incoming_wave_state(d_sea, incoming_elevation(time), grav);
          return std::array<double, 3>{s[0], s[1], 0.0};
        });
      }
    set_initial_state();
    hyperbolic->apply_boundary_conditions(U, 0.0);
    for (auto &f : U.ledger.flux)
      f = 0.0;
    initial_mass = mass_balance().current;
    if (coastal())
      {
        max_h.assign(g.n_owned, 0.0);
        max_hu2.assign(g.n_owned, 0.0);
        update_maxima();
      }
    create_windows();

    // 1D probe elements: [x_i, x_j] with x_j > x_i for owned i
    elements.clear();
    if constexpr (dim == 1)
      {
        for (unsigned i = 0; i < g.n_owned; ++i)
          for (unsigned k = g.row_start[i]; k < g.row_start[i + 1]; ++k)
            {
              const unsigned j = g.column[k];
              if (g.x[0][j] > g.x[0][i])
                elements.push_back({g.x[0][i], g.x[0][j], i, j});
            }
        std::sort(elements.begin(), elements.end(),
                  [](const Element &a, const Element &b) { return a.x0 < b.x0; });
      }
  }


  template <int dim>
  double SweSolver<dim>::stable_time_step()
  {
    const auto   start = std::chrono::steady_clock::now();
    const double tau   = hyperbolic->tau_max(U, t);
    // the viscosity computed here is reused by the first stage: count it as stepping time
    advance_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!(tau > 0) || !std::isfinite(tau))
      {
        if (tau == std::numeric_limits<double>::max())
          return 1e30; // everything dry and at rest
        throw NumericalFailure("SWE: no stable time step (tau_max = " + std::to_string(tau) +
                               ") at step " + std::to_string(counters.steps) +
                               ", t = " + std::to_string(t) + " s");
      }
    return prm.swe.cfl_number * tau;
  }


  template <int dim>
  void SweSolver<dim>::advance_recursive(const double dt, const unsigned depth)
  {
    const auto &g = offline.graph;
    backup.h      = U.h;
    for (int c = 0; c < dim; ++c)
      backup.q[c] = U.q[c];
    backup.ledger = U.ledger;
    if (hyperbolic->step(U, t, dt))
      {
        t += dt;
        ++n_substeps;
        counters.cell_updates += 3.0 * double(g.n_global_cells);
        counters.dof_stage_updates += 3.0 * double(g.n_global_dofs);
        min_dt = n_substeps == 1 ? dt : std::min(min_dt, dt);
        max_dt = std::max(max_dt, dt);
        return;
      }
    // a stage broke the invariant-domain bound: halve (rare; e.g. sudden inflow)
    if (depth > 30)
      throw NumericalFailure("SWE: time step collapsed below " + std::to_string(dt) +
                             " s (negative depth or NaN) at step " +
                             std::to_string(counters.steps) + ", t = " + std::to_string(t) +
                             " s");
    U.h = backup.h;
    for (int c = 0; c < dim; ++c)
      U.q[c] = backup.q[c];
    U.ledger = backup.ledger;
    hyperbolic->invalidate_cache();
    advance_recursive(0.5 * dt, depth + 1);
    advance_recursive(0.5 * dt, depth + 1);
  }


  template <int dim>
  void SweSolver<dim>::advance(const double dt)
  {
    const auto start = std::chrono::steady_clock::now();
    if (dt > 0)
      advance_recursive(dt, 0);
    ++counters.steps;
    update_maxima();
    scatter_ledger();
    advance_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }


  template <int dim>
  void SweSolver<dim>::update_maxima()
  {
    for (std::size_t i = 0; i < max_h.size(); ++i)
      {
        const double h = U.h[i];
        double       q2 = 0.0;
        for (int c = 0; c < dim; ++c)
          q2 += U.q[c][i] * U.q[c][i];
        max_h[i]   = std::max(max_h[i], h);
        max_hu2[i] = std::max(max_hu2[i], h > prm.swe.dry_depth ? q2 / h : 0.0);
      }
  }


  template <int dim>
  std::vector<double> SweSolver<dim>::depths(const std::vector<double> &xs) const
  {
    return sample(xs, U.h);
  }


  template <int dim>
  std::vector<double> SweSolver<dim>::discharges(const std::vector<double> &xs) const
  {
    // q_x at the centre line: per unit width, as the SPH's width mean
    return sample(xs, U.q[0]);
  }


  template <int dim>
  std::vector<double> SweSolver<dim>::sample(const std::vector<double> &xs,
                                             const std::vector<double> &field) const
  {
    std::vector<double> sum(2 * xs.size(), 0.0);
    for (std::size_t p = 0; p < xs.size(); ++p)
      {
        const double x = xs[p];
        if constexpr (dim == 1)
          {
            auto it = std::upper_bound(elements.begin(), elements.end(), x,
                                       [](double v, const Element &e) { return v < e.x0; });
            if (it == elements.begin())
              continue;
            --it;
            const bool last = it->x1 >= offline.x_max;
            if (x < it->x1 || (last && x <= it->x1))
              {
                const double w = (x - it->x0) / (it->x1 - it->x0);
                sum[2 * p] += (1 - w) * field[it->i0] + w * field[it->i1];
                sum[2 * p + 1] += 1.0;
              }
          }
        else
          {
            const auto loc = locate(x);
            if (!loc.empty())
              {
                double v = 0;
                for (const auto &[i, w] : loc)
                  v += w * field[i];
                sum[2 * p] += v;
                sum[2 * p + 1] += 1.0;
              }
          }
      }
    MPI_Allreduce(MPI_IN_PLACE, sum.data(), int(sum.size()), MPI_DOUBLE, MPI_SUM, comm);
    std::vector<double> h(xs.size(), 0.0);
    for (std::size_t p = 0; p < xs.size(); ++p)
      h[p] = sum[2 * p + 1] > 0 ? sum[2 * p] / sum[2 * p + 1] : 0.0;
    return h;
  }


  template <int dim>
  std::vector<std::array<double, 6>> SweSolver<dim>::structure_loads() const
  {
    // what the wall boundary term of each hole's nodes takes out of the water's momentum
    // (hyperbolic_module.cc, the lumped natural flux q (q.N)/h + g h^2/2 N), times rho0:
    // exact sums, so the same on any partition
    // the moment about the base centre (x_c, y_c, z_b): node i's force acts at (x_i, y_i,
    // z_b + h_i / 3), the centre of the hydrostatic pressure
    const auto       &g = offline.graph;
    const std::size_t n = offline.solid.names.size();
    std::vector<ExactSum> sum(n * 6);
    const double rho = prm.density(), gravity = prm.gravity();
    if constexpr (dim == 2)
      for (const auto &b : g.boundary)
        {
          const int k = b.boundary_id - structure_boundary_id(0);
          if (k < 0 || k >= static_cast<int>(n) || b.index >= g.n_owned)
            continue;
          const unsigned i  = b.index;
          const double   h  = U.h[i];
          const double   qN = U.q[0][i] * b.N[0] + U.q[1][i] * b.N[1];
          const double   vN = h > prm.swe.dry_depth ? qN / h : 0.0;
          const auto    &box = offline.solid.boxes[k];
          const double   fx = rho * (U.q[0][i] * vN + 0.5 * gravity * h * h * b.N[0]);
          const double   fy = rho * (U.q[1][i] * vN + 0.5 * gravity * h * h * b.N[1]);
          const double   rx = g.x[0][i] - 0.5 * (box[0] + box[3]);
          const double   ry = g.x[1][i] - 0.5 * (box[1] + box[4]);
          const double   rz = g.z[i] - box[2] + h / 3.0; // above the base, on the local bed
          sum[6 * k + 0].add(fx);
          sum[6 * k + 1].add(fy);
          sum[6 * k + 3].add(-rz * fy);
          sum[6 * k + 4].add(rz * fx);
          sum[6 * k + 5].add(rx * fy - ry * fx);
        }
    std::vector<std::array<double, 6>> out(n, std::array<double, 6>{});
    for (std::size_t k = 0; k < n; ++k)
      for (int c = 0; c < 6; ++c)
        out[k][c] = sum[6 * k + c].global(comm).value();
    return out;
  }


  template <int dim>
  double SweSolver<dim>::front_position() const
  {
    const auto  &g   = offline.graph;
    const double thr = prm.dam_break.still_water_depth + prm.gauges.arrival_threshold;
    double       xf  = -std::numeric_limits<double>::max();
    for (unsigned i = 0; i < g.n_owned; ++i)
      {
        const double h_i = U.h[i];
        if (!(h_i > thr))
          continue;
        const double x_i = g.x[0][i];
        xf               = std::max(xf, x_i);
        for (unsigned k = g.row_start[i]; k < g.row_start[i + 1]; ++k)
          {
            const unsigned j   = g.column[k];
            const double   x_j = g.x[0][j];
            if (x_j > x_i && !(U.h[j] > thr))
              xf = std::max(xf, x_i + (h_i - thr) / (h_i - U.h[j]) * (x_j - x_i));
          }
      }
    MPI_Allreduce(MPI_IN_PLACE, &xf, 1, MPI_DOUBLE, MPI_MAX, comm);
    return xf == -std::numeric_limits<double>::max() ? offline.x_min : xf;
  }


  template <int dim>
  std::optional<std::array<double, 2>> SweSolver<dim>::shoreline() const
  {
    if (prm.geometry != Geometry::bathymetry)
      return std::nullopt;
    // the landward-most wet node i (h > Waves/Run-up depth); where its
    // neighbour j further landward is dry, the shoreline is where i's
    // surface z_i + h_i meets the bed between them (linear), else node i
    const auto  &g   = offline.graph;
    const double thr = prm.waves.runup_depth;
    double       x_s = -std::numeric_limits<double>::max(), z_s = x_s;
    for (unsigned i = 0; i < g.n_owned; ++i)
      {
        if (!(U.h[i] > thr))
          continue;
        const double x_i = g.x[0][i], eta = g.z[i] + U.h[i];
        double       x = x_i, z = g.z[i];
        for (unsigned k = g.row_start[i]; k < g.row_start[i + 1]; ++k)
          {
            const unsigned j = g.column[k];
            if (!(g.x[0][j] > x_i) || U.h[j] > thr || !(g.z[j] > g.z[i]))
              continue;
            const double w = std::min(1.0, (eta - g.z[i]) / (g.z[j] - g.z[i]));
            if (x_i + w * (g.x[0][j] - x_i) > x)
              {
                x = x_i + w * (g.x[0][j] - x_i);
                z = g.z[i] + w * (g.z[j] - g.z[i]);
              }
          }
        if (x > x_s)
          {
            x_s = x;
            z_s = z;
          }
      }
    // the rank holding the landward-most point gives its z (ties: the highest)
    double x_all = x_s;
    MPI_Allreduce(MPI_IN_PLACE, &x_all, 1, MPI_DOUBLE, MPI_MAX, comm);
    double z_all = x_s == x_all ? z_s : -std::numeric_limits<double>::max();
    MPI_Allreduce(MPI_IN_PLACE, &z_all, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (x_all == -std::numeric_limits<double>::max())
      return std::nullopt; // all dry
    return std::array<double, 2>{x_all, z_all};
  }


  template <int dim>
  MassBalance SweSolver<dim>::mass_balance() const
  {
    // exact (order-independent) sums: the same bits on any number of ranks
    const auto    &g = offline.graph;
    ExactSum volume, out, in;
    for (unsigned i = 0; i < g.n_owned; ++i)
      volume.add(g.mass[i] * U.h[i]);
    for (std::size_t k = 0; k < g.boundary.size(); ++k)
      {
        const auto kind = g.boundary[k].kind;
        if (kind == BoundaryKind::inflow || kind == BoundaryKind::state)
          in.add(-U.ledger.flux[k]);
        else
          out.add(U.ledger.flux[k]);
      }
    MassBalance m;
    m.initial = initial_mass;
    m.current = volume.global(comm).value();
    m.outflow = out.global(comm).value();
    m.inflow  = in.global(comm).value();
    return m;
  }


  template <int dim>
  double SweSolver<dim>::max_velocity() const
  {
    const auto &g = offline.graph;
    double      v = 0;
    for (unsigned i = 0; i < g.n_owned; ++i)
      {
        double q2 = 0;
        for (int c = 0; c < dim; ++c)
          q2 += U.q[c][i] * U.q[c][i];
        if (U.h[i] > prm.swe.dry_depth)
          v = std::max(v, std::sqrt(q2) / U.h[i]);
      }
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, comm);
    return v;
  }


  template <int dim>
  double SweSolver<dim>::min_depth() const
  {
    const auto &g = offline.graph;
    double      v = std::numeric_limits<double>::max();
    for (unsigned i = 0; i < g.n_owned; ++i)
      v = std::min(v, U.h[i]);
    MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MIN, comm);
    return v;
  }


  template <int dim>
  std::pair<double, double>
  SweSolver<dim>::l1_error(const std::function<double(double)> &exact) const
  {
    double v[2] = {0, 0};
    if constexpr (dim == 1)
      {
        // 5-point Gauss on each owned element of the Q1 interpolant
        static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                     0.5384693101056831, 0.9061798459386640};
        static const double wg[5] = {0.2369268850561891, 0.4786286704993665,
                                     0.5688888888888889, 0.4786286704993665,
                                     0.2369268850561891};
        for (const auto &e : elements)
          {
            const double len = e.x1 - e.x0;
            for (int q = 0; q < 5; ++q)
              {
                const double s  = 0.5 * (xg[q] + 1.0);
                const double x  = e.x0 + s * len;
                const double hn = (1 - s) * U.h[e.i0] + s * U.h[e.i1];
                const double he = exact(x);
                v[0] += 0.5 * wg[q] * len * std::abs(hn - he);
                v[1] += 0.5 * wg[q] * len * std::abs(he);
              }
          }
      }
    else
      {
        // lumped: sum_i m_i |h_i - h_exact(x_i)| (second-order consistent)
        const auto &g = offline.graph;
        for (unsigned i = 0; i < g.n_owned; ++i)
          {
            const double he = exact(g.x[0][i]);
            v[0] += g.mass[i] * std::abs(U.h[i] - he);
            v[1] += g.mass[i] * std::abs(he);
          }
      }
    MPI_Allreduce(MPI_IN_PLACE, v, 2, MPI_DOUBLE, MPI_SUM, comm);
    return {v[0], v[1]};
  }


  template <int dim>
  nlohmann::json SweSolver<dim>::sizes() const
  {
    nlohmann::json j = {{"particles", 0},
                        {"cells", offline.graph.n_global_cells},
                        {"dofs", offline.graph.n_global_dofs}};
    if (offline.removed_cells > 0) // the structures' holes (2D)
      {
        j["structure_cells_removed"] = offline.removed_cells;
        j["structure_area_removed"]  = offline.removed_area;
      }
    return j;
  }


  template <int dim>
  nlohmann::json SweSolver<dim>::statistics() const
  {
    const auto   m   = mass_balance();
    const double err = m.current - (m.initial + m.inflow - m.outflow);
    nlohmann::json s;
    s["swe"] = {{"dofs", offline.graph.n_global_dofs},
                {"cells", offline.graph.n_global_cells},
                {"rk_stages_per_step", 3},
                {"substeps", n_substeps},
                {"min_dt", min_dt},
                {"max_dt", max_dt},
                {"advance_seconds", advance_seconds},
                {"cell_updates_per_second",
                 advance_seconds > 0 ? counters.cell_updates / advance_seconds : 0.0},
                {"dof_stage_updates_per_second",
                 advance_seconds > 0 ? counters.dof_stage_updates / advance_seconds : 0.0},
                {"mass_balance_error", err},
                {"mass_balance_relative_error", m.initial > 0 ? err / m.initial : err},
                {"dry_depth", prm.swe.dry_depth},
                {"cfl_number", prm.swe.cfl_number},
                {"second_order", prm.swe.second_order}};
    return s;
  }


  // ------------------------------------------------------------ checkpoints
  namespace
  {
    // 1002: with the field snapshots' times (and a coastal run's maxima)
    constexpr std::uint64_t swe_magic = 0x5357453130303032ull;
  }

  template <int dim>
  void SweSolver<dim>::save_checkpoint(std::ostream &out) const
  {
    // Not collective: rank 0 reads every rank's owned part through the
    // one-sided windows (passive target). The other ranks are blocked in the
    // driver's next collective meanwhile, so their state does not change.
    // The state is written keyed by support point, in (x, y) order, so that
    // any number of ranks can resume it.
    if (rank != 0)
      return;
    // x, h, q, ledger per slot (+ the maxima of a coastal run)
    const int n_fields = dim + 1 + dim + 4 + (coastal() ? 2 : 0);
    std::vector<std::vector<double>> all(n_fields);
    std::vector<const double *>      own(n_fields);
    for (int c = 0; c < dim; ++c)
      own[c] = coordinates[c].data();
    own[dim] = U.h.data();
    for (int c = 0; c < dim; ++c)
      own[dim + 1 + c] = U.q[c].data();
    for (int l = 0; l < 4; ++l)
      own[2 * dim + 1 + l] = ledger_dof[l].data();
    if (coastal())
      {
        own[2 * dim + 5] = max_h.data();
        own[2 * dim + 6] = max_hu2.data();
      }
    std::vector<double> buf;
    for (int r = 0; r < n_ranks; ++r)
      {
        const unsigned n = owned_per_rank[r];
        buf.resize(n);
        for (int f = 0; f < n_fields; ++f)
          {
            if (r == 0)
              buf.assign(own[f], own[f] + n);
            else
              {
                MPI_Win_lock(MPI_LOCK_SHARED, r, 0, windows[f]);
                MPI_Get(buf.data(), int(n), MPI_DOUBLE, r, 0, int(n), MPI_DOUBLE, windows[f]);
                MPI_Win_unlock(r, windows[f]);
              }
            all[f].insert(all[f].end(), buf.begin(), buf.end());
          }
      }
    const std::size_t n_global = all[0].size();
    std::vector<std::size_t> order(n_global);
    for (std::size_t k = 0; k < n_global; ++k)
      order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      for (int c = 0; c < dim; ++c)
        if (all[c][a] != all[c][b])
          return all[c][a] < all[c][b];
      return false;
    });
    binary::put(out, swe_magic);
    binary::put(out, std::int32_t(dim));
    binary::put(out, std::int32_t(n_ranks));
    binary::put(out, t);
    binary::put(out, initial_mass);
    binary::put(out, counters);
    binary::put(out, advance_seconds);
    binary::put(out, n_substeps);
    binary::put(out, std::uint64_t(n_global));
    for (int f = 0; f < n_fields; ++f)
      {
        std::vector<double> sorted(n_global);
        for (std::size_t k = 0; k < n_global; ++k)
          sorted[k] = all[f][order[k]];
        binary::put_vector(out, sorted);
      }
    binary::put_vector(out, snapshot_times);
  }


  template <int dim>
  void SweSolver<dim>::load_checkpoint(std::istream &in)
  {
    // every rank reads the whole stream (the driver reads the file on every rank);
    // the driver resumes without prepare(): build mesh and graph first (collective)
    if (!hyperbolic)
      prepare();
    std::uint64_t magic = 0, n_global = 0;
    std::int32_t  d = 0, ranks = 0;
    binary::get(in, magic);
    if (magic != swe_magic)
      throw InputError("--resume: the checkpoint is not an SWE checkpoint of this version");
    binary::get(in, d);
    binary::get(in, ranks);
    if (d != dim)
      throw InputError("--resume: the checkpoint has Dimension = " + std::to_string(d));
    binary::get(in, t);
    binary::get(in, initial_mass);
    binary::get(in, counters);
    binary::get(in, advance_seconds);
    binary::get(in, n_substeps);
    binary::get(in, n_global);
    const int n_fields = dim + 1 + dim + 4 + (coastal() ? 2 : 0); // as save_checkpoint
    std::vector<std::vector<double>> all(n_fields);
    for (auto &f : all)
      binary::get_vector(in, f);
    const auto &g = offline.graph;
    if (n_global != g.n_global_dofs || all[0].size() != n_global)
      throw InputError("--resume: the SWE checkpoint has " + std::to_string(n_global) +
                       " DoFs, this mesh " + std::to_string(g.n_global_dofs) +
                       " (same SWE/Cell size needed)");
    // the file is sorted by support point: binary search each relevant node
    auto less = [&](std::size_t k, const double *x) {
      for (int c = 0; c < dim; ++c)
        if (all[c][k] != x[c])
          return all[c][k] < x[c];
      return false;
    };
    std::vector<std::size_t> idx(n_global);
    for (std::size_t k = 0; k < n_global; ++k)
      idx[k] = k;
    for (auto &l : ledger_dof)
      std::fill(l.begin(), l.end(), 0.0);
    for (unsigned i = 0; i < g.n_relevant; ++i)
      {
        double x[dim];
        for (int c = 0; c < dim; ++c)
          x[c] = g.x[c][i];
        const auto it = std::lower_bound(idx.begin(), idx.end(), x,
                                         [&](std::size_t k, const double *p) { return less(k, p); });
        bool found = it != idx.end();
        for (int c = 0; found && c < dim; ++c)
          found = all[c][*it] == x[c];
        if (!found)
          throw InputError("--resume: the SWE checkpoint's mesh differs from this run's");
        const std::size_t k = *it;
        U.h[i]              = all[dim][k];
        for (int c = 0; c < dim; ++c)
          U.q[c][i] = all[dim + 1 + c][k];
        if (i < g.n_owned)
          for (int l = 0; l < 4; ++l)
            ledger_dof[l][i] = all[2 * dim + 1 + l][k];
        if (i < g.n_owned && coastal())
          {
            max_h[i]   = all[2 * dim + 5][k];
            max_hu2[i] = all[2 * dim + 6][k];
          }
      }
    for (std::size_t k = 0; k < g.boundary.size(); ++k)
      {
        const auto &b     = g.boundary[k];
        const int   l     = ledger_slot(b.boundary_id);
        U.ledger.flux[k]  = l >= 0 ? ledger_dof[l][b.index] : 0.0;
      }
    binary::get_vector(in, snapshot_times);
    n_snapshots = static_cast<unsigned>(snapshot_times.size());
    hyperbolic->invalidate_cache();
  }


  template <int dim>
  void SweSolver<dim>::set_exterior_state(const int id, ExteriorFunction f)
  {
    exterior[id] = std::move(f);
  }


  template <int dim>
  double SweSolver<dim>::boundary_outflow(const int id) const
  {
    const auto   &g = offline.graph;
    ExactSum s;
    for (std::size_t k = 0; k < g.boundary.size(); ++k)
      if (g.boundary[k].boundary_id == id)
        s.add(U.ledger.flux[k]);
    return s.global(comm).value();
  }


  template <int dim>
  double SweSolver<dim>::weighted_volume(const std::function<double(double, double)> &w) const
  {
    const auto   &g = offline.graph;
    ExactSum s;
    for (unsigned i = 0; i < g.n_owned; ++i)
      {
        const double wi = w(g.x[0][i], dim > 1 ? g.x[dim - 1][i] : 0.0);
        if (wi != 0.0)
          s.add(wi * g.mass[i] * U.h[i]);
      }
    return s.global(comm).value();
  }


  std::unique_ptr<CouplableSolver> make_solver(const RunParameters &prm, MPI_Comm comm,
                                               SolidFootprint solid)
  {
    check_parameters(prm);
    if (solid && prm.dimension != 2)
      throw InputError(prm.case_file + ": Structures/Files in Mode = swe need Dimension = 2 "
                       "(a plan-view mesh, in which a structure is a hole); this run has "
                       "Dimension = " + std::to_string(prm.dimension));
    if (solid)
      for (std::size_t g = 0; g < prm.gauges.positions.size(); ++g)
        if (const int k = solid.body(prm.gauges.positions[g], 0.5 * prm.dam_break.channel_width); k >= 0)
          throw InputError(prm.case_file + ": Gauges/Positions: gauge " + prm.gauges.names[g] +
                           " (x = " + std::to_string(prm.gauges.positions[g]) + " m, on the centre "
                           "line) lies inside structure '" + solid.names[k] + "', a hole in the "
                           "SWE mesh");
    if (prm.dimension == 1)
      return std::make_unique<SweSolver<1>>(prm, comm);
    return std::make_unique<SweSolver<2>>(prm, comm, std::move(solid));
  }

  template class SweSolver<1>;
  template class SweSolver<2>;
} // namespace tsunamix::swe
