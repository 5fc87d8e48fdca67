#include "sph/sph_system.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "common/errors.h"
#include "sph/pair_physics.h"

namespace tsunamix::sph
{
  namespace
  {
    /// MPI reduction of a block of 8 doubles (one element of block8()):
    /// the first 6 by max, the last 2 by sum.
    void max6_sum2_function(void *in, void *inout, int *len, MPI_Datatype *)
    {
      const double *a = static_cast<const double *>(in);
      double       *b = static_cast<double *>(inout);
      for (int k = 0; k < 8 * *len; k += 8)
        {
          for (int j = 0; j < 6; ++j)
            b[k + j] = std::max(a[k + j], b[k + j]);
          for (int j = 6; j < 8; ++j)
            b[k + j] += a[k + j];
        }
    }

    MPI_Op max6_sum2()
    {
      static MPI_Op op = [] {
        MPI_Op o;
        MPI_Op_create(max6_sum2_function, 1, &o);
        return o;
      }();
      return op;
    }

    MPI_Datatype block8()
    {
      static MPI_Datatype type = [] {
        MPI_Datatype t;
        MPI_Type_contiguous(8, MPI_DOUBLE, &t);
        MPI_Type_commit(&t);
        return t;
      }();
      return type;
    }

    struct Timer
    {
      double &target;
      double  start = omp_get_wtime();
      ~Timer() { target += omp_get_wtime() - start; }
    };
  } // namespace

  template <int dim>
  SphSystem<dim>::SphSystem(const SphParameters &parameters, const double particle_spacing,
                            MPI_Comm c)
    : prm(parameters)
    , dx(particle_spacing)
    , W(parameters.smoothing_length_ratio * particle_spacing)
    , eos_(parameters.reference_density, parameters.speed_of_sound, parameters.gamma)
    , eta2(0.01 * W.l * W.l)
    , skin(parameters.neighbour_skin_ratio * W.support)
    , comm(c)
  {
    imbalance_threshold = parameters.imbalance_threshold;
    dt_cap              = parameters.cfl_number * W.l / parameters.speed_of_sound;
    box_low.fill(-std::numeric_limits<double>::infinity());
    box_high.fill(std::numeric_limits<double>::infinity());
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    if (size > 1)
      decomposition = std::make_unique<Decomposition>(comm, dim, 1.02);
  }

  template <int dim>
  void SphSystem<dim>::initialise(ParticleSet<dim> all, const bool at_build_positions)
  {
    // every rank starts from a contiguous slice; the rebuild moves the
    // particles to their Zoltan parts
    const std::size_t n = all.size(), b = n * rank / size, e = n * (rank + 1) / size;
    std::vector<std::uint32_t> slice(e - b);
    std::iota(slice.begin(), slice.end(), static_cast<std::uint32_t>(b));
    all.permute(slice);
    P     = std::move(all);
    owned = P.size();
    partitioned = false;
    list.offsets.clear();
    rebuild(at_build_positions);
    if (!at_build_positions)
      {
        // the first step's drift starts from v
        next_motion = {true, false, 0.0,
                       prm.integrator == TimeIntegrator::symplectic_euler ? 1.0 : 0.5};
        evaluate();
      }
  }

  template <int dim>
  double SphSystem<dim>::stable_time_step() const
  {
    const double l  = W.l;
    double       dt = prm.cfl_number * l / (prm.speed_of_sound + v_max);
    if (a_max > 0)
      dt = std::min(dt, prm.force_cfl_number * std::sqrt(l / a_max));
    if (nu_max > 0)
      dt = std::min(dt, prm.viscous_cfl_number * l * l / nu_max);
    return dt;
  }

  template <int dim>
  std::vector<float> SphSystem<dim>::work_weights() const
  {
    // work of an owned particle: its pairs (a wall pair costs about a third
    // of a fluid pair) plus a fixed share for the per-particle updates
    std::vector<float> w(owned);
    const bool         have = list.offsets.size() == owned + 1;
    for (std::size_t i = 0; i < owned; ++i)
      {
        const double pairs = have ? double(list.offsets[i + 1] - list.offsets[i]) :
                                    (P.kind[i] == wall ? 20.0 : 50.0);
        w[i] = static_cast<float>(P.kind[i] == gone ? 0.0 :
                                                      2.0 + (P.kind[i] == wall ? 0.3 : 1.0) * pairs);
      }
    return w;
  }

  template <int dim>
  double SphSystem<dim>::local_work() const
  {
    double sum = 0;
    for (const float w : work_weights())
      sum += w;
    return sum;
  }

  template <int dim>
  void SphSystem<dim>::distribute_and_list(const bool repartition, const std::vector<float> &weight)
  {
    const double R = W.support + skin;
    auto coords = [&](const std::size_t i) {
      std::array<double, 3> c{0, 0, 0};
      for (int d = 0; d < dim; ++d)
        c[d] = P.x_build[d][i];
      return c;
    };
    if (size > 1)
      {
        Timer            t{times.balance};
        std::vector<int> destination(owned, rank);
        if (repartition)
          {
            std::vector<std::array<double, 3>> xs(owned);
            for (std::size_t i = 0; i < owned; ++i)
              xs[i] = coords(i);
            std::vector<float> share(size);
            double             total = 0;
            for (int r = 0; r < size; ++r)
              total += speed[r];
            for (int r = 0; r < size; ++r)
              share[r] = static_cast<float>(speed[r] / total);
            decomposition->set_part_sizes(share);
            destination = decomposition->partition(xs, weight, P.id);
            boxes.resize(size);
            for (int r = 0; r < size; ++r)
              boxes[r] = decomposition->box(r);
            // ranks whose part is within R of this one's (a symmetric relation):
            // the only ones that exchange ghosts or, between repartitions,
            // migrating particles with this rank
            neighbour_ranks.clear();
            for (int r = 0; r < size; ++r)
              {
                bool near = r != rank;
                for (int d = 0; d < dim; ++d)
                  near = near && boxes[r].first[d] - R <= boxes[rank].second[d] &&
                         boxes[r].second[d] + R >= boxes[rank].first[d];
                if (near)
                  neighbour_ranks.push_back(r);
              }
            partitioned = true;
            ++repartitions;
          }
        else
          {
            const auto &[lo, hi] = boxes[rank];
            for (std::size_t i = 0; i < owned; ++i)
              {
                const auto c  = coords(i);
                bool       in = true;
                for (int d = 0; d < dim; ++d)
                  in = in && c[d] >= lo[d] && c[d] <= hi[d];
                if (!in)
                  destination[i] = decomposition->owner(c);
              }
          }
        // particles that changed rank, and those whose new rank is not a
        // neighbour (possible only after a repartition): then all ranks use
        // the collective exchange
        double counts[2] = {0, 0};
        for (const int r : destination)
          if (r != rank)
            {
              counts[0] += 1;
              counts[1] += !std::binary_search(neighbour_ranks.begin(), neighbour_ranks.end(), r);
            }
        MPI_Allreduce(MPI_IN_PLACE, counts, 2, MPI_DOUBLE, MPI_SUM, comm);
        migrated += counts[0];
        migrate(P, destination, comm, counts[1] > 0 ? nullptr : &neighbour_ranks);
        ++(counts[1] > 0 ? collective_migrations : neighbour_migrations);
        owned = P.size();
      }
    {
      Timer t{times.neighbour_search};
      list.sort(P, R, false);
    }
    // ghosts: every owned particle within R of another rank's part
    std::vector<std::vector<std::uint32_t>> send(size);
    if (size > 1)
      {
        Timer       t{times.balance};
        const auto &[mlo, mhi] = boxes[rank];
        for (std::size_t i = 0; i < owned; ++i)
          {
            const auto c        = coords(i);
            bool       interior = true;
            for (int d = 0; d < dim; ++d)
              interior = interior && c[d] - R > mlo[d] && c[d] + R < mhi[d];
            if (interior)
              continue;
            for (int r = 0; r < size; ++r)
              {
                if (r == rank)
                  continue;
                bool near = true;
                for (int d = 0; d < dim; ++d)
                  near = near && c[d] >= boxes[r].first[d] - R && c[d] <= boxes[r].second[d] + R;
                if (near)
                  send[r].push_back(static_cast<std::uint32_t>(i));
              }
          }
      }
    {
      Timer t{times.exchange};
      halo.setup(std::move(send), comm, size > 1 ? &neighbour_ranks : nullptr);
      halo.append_ghosts(P);
      wall_halo = halo.subset(P.kind, [](const std::uint8_t k) { return k == wall; });
    }
    Timer t{times.neighbour_search};
    list.build(P, owned, R);
  }

  template <int dim>
  double SphSystem<dim>::compute_seconds() const
  {
    return times.fluid + times.wall + times.integrate + times.neighbour_search;
  }

  template <int dim>
  double SphSystem<dim>::predicted_imbalance() const
  {
    // time each rank will need: its work over its measured speed
    return imbalance(local_work() / speed[rank], comm);
  }

  template <int dim>
  void SphSystem<dim>::measure_speeds()
  {
    // work done and compute time spent per rank since the last rebuild; the
    // work (pair counts) is fixed between rebuilds, so work / time is the
    // rank's speed. Cores of one machine need not be equally fast (measured
    // on the CI machine: one core 23 % slower than the other).
    if (size == 1 || list.offsets.size() != owned + 1)
      return;
    const double mine[2] = {local_work(), compute_seconds() - compute_mark};
    std::vector<double> all(2 * size);
    MPI_Allgather(mine, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, comm);
    double t_max = 0, t_sum = 0;
    for (int r = 0; r < size; ++r)
      {
        t_max = std::max(t_max, all[2 * r + 1]);
        t_sum += all[2 * r + 1];
      }
    if (t_sum / size < 0.02) // too short to time
      return;
    measured_imbalance = t_max / (t_sum / size);
    // new speeds of the ranks that did measurable work, scaled so that their
    // mean equals the mean of their old speeds; a rank with (almost) no work
    // keeps its old speed, so it can never be starved of particles for good
    std::vector<double> fresh(size, -1.0);
    double              s_new = 0, s_old = 0;
    int                 n_valid = 0;
    for (int r = 0; r < size; ++r)
      if (all[2 * r] > 0 && all[2 * r + 1] > 1e-3)
        {
          fresh[r] = all[2 * r] / all[2 * r + 1];
          s_new += fresh[r];
          s_old += speed[r];
          ++n_valid;
        }
    if (n_valid < 2)
      return;
    double mean = 0;
    for (int r = 0; r < size; ++r)
      {
        if (fresh[r] > 0)
          {
            const double f = fresh[r] * s_old / s_new;
            speed[r]       = timed ? 0.5 * speed[r] + 0.5 * f : f;
          }
        speed[r] = std::clamp(speed[r], 0.2, 5.0);
        mean += speed[r] / size;
      }
    for (auto &v : speed)
      v /= mean;
    timed = true;
  }

  template <int dim>
  void SphSystem<dim>::rebuild(const bool at_build_positions)
  {
    if (speed.size() != static_cast<std::size_t>(size))
      speed.assign(size, 1.0);
    measure_speeds();
    P.resize(owned); // drop the ghosts
    if (!at_build_positions)
      {
        // buffer particles born since the last build join (their owner may
        // differ: the distribution below migrates them)
        if (pending.size() > 0)
          {
            P.append(pending);
            pending.resize(0);
            owned = P.size();
          }
        // particles that left since the last build go; the rest start a new list
        std::vector<std::uint32_t> keep;
        keep.reserve(owned);
        for (std::size_t i = 0; i < owned; ++i)
          if (P.kind[i] != gone)
            keep.push_back(static_cast<std::uint32_t>(i));
        if (keep.size() != owned)
          P.permute(keep);
        owned = P.size();
        for (int d = 0; d < dim; ++d)
          P.x_build[d] = P.x[d];
      }
    list.offsets.clear(); // the old lists index the old layout
    distribute_and_list(size > 1 && !partitioned, work_weights());
    double imb = size > 1 ? predicted_imbalance() : 1.0;
    bool   rep = false;
    if (size > 1 && imb > imbalance_threshold)
      {
        // the water (or the machine) moved the load: new Zoltan cuts from the
        // new lists' weights, part sizes in proportion to the ranks' speeds
        const auto w = work_weights();
        P.resize(owned);
        list.offsets.clear();
        distribute_and_list(true, w);
        imb = predicted_imbalance();
        rep = true;
      }
    balance_history.push_back({double(list.n_builds()), imb, measured_imbalance, rep ? 1.0 : 0.0});
    compute_mark = compute_seconds();
  }

  template <int dim>
  void SphSystem<dim>::exchange_ghosts()
  {
    Timer                 t{times.exchange};
    std::vector<double *> f;
    for (int d = 0; d < dim; ++d)
      f.push_back(P.x[d].data());
    for (int d = 0; d < dim; ++d)
      f.push_back(P.v[d].data());
    f.push_back(P.rho.data());
    f.push_back(P.nu_les.data());
    // with open boundaries kinds change between rebuilds (buffer <-> fluid,
    // inlet <-> dormant, gone): the ghosts take their owner's
    const bool kinds = !boundaries.empty();
    if (kinds)
      {
        kind_f.resize(P.size());
        for (std::size_t i = 0; i < owned; ++i)
          kind_f[i] = P.kind[i];
        f.push_back(kind_f.data());
      }
    halo.update(f);
    if (kinds)
      for (std::size_t i = owned; i < P.size(); ++i)
        P.kind[i] = static_cast<std::uint8_t>(kind_f[i]);
    // a ghost beyond the open end has left (its owner marked it gone)
    for (std::size_t i = owned; i < P.size(); ++i)
      if (P.kind[i] == fluid && P.x[0][i] > outflow_x)
        P.kind[i] = gone;
  }

  template <int dim>
  void SphSystem<dim>::rebuild_if_needed()
  {
    bool need = rebuild_next || list.offsets.size() != owned + 1;
    if (collective_check)
      {
        // the last step was longer than the bound assumed: ask every rank
        int flags[2];
        {
          Timer t{times.neighbour_search};
          flags[0] = need || list.moved_beyond(P, owned, skin);
          flags[1] = escaped;
        }
        {
          Timer t{times.exchange};
          MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, comm);
        }
        if (flags[1])
          throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                                 "beyond the walls' extent)");
        need = flags[0];
      }
    else if (!need)
      {
        Timer t{times.neighbour_search};
        if (list.moved_beyond(P, owned, skin))
          throw std::logic_error("SPH: a particle moved beyond the pair-list skin although "
                                 "the displacement bound said it could not (a bug)");
      }
    if (need)
      {
        // an escaped particle must not reach the cell grid: check first
        int e = escaped;
        {
          Timer t{times.exchange};
          MPI_Allreduce(MPI_IN_PLACE, &e, 1, MPI_INT, MPI_MAX, comm);
        }
        if (e)
          throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                                 "beyond the walls' extent)");
        rebuild(false);
      }
    else
      exchange_ghosts();
  }

  template <int dim>
  void SphSystem<dim>::evaluate()
  {
    rebuild_if_needed();
    {
      Timer             t{times.wall};
      const std::size_t n = P.size(); // owned and ghosts
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        if (acts_as_fluid(P.kind[i]))
          P.p[i] = eos_.pressure(P.rho[i]);
      wall_pass();
    }
    if (size > 1)
      {
        Timer                 t{times.exchange};
        std::vector<double *> f{P.p.data(), P.rho.data()};
        for (int d = 0; d < dim; ++d)
          f.push_back(P.v[d].data());
        wall_halo.update(f);
      }
    fluid_pass(); // times itself: compute in times.fluid, reductions in times.exchange
  }

  // Adami, Hu & Adams (2012), eqs. (27)-(28): the wall particle takes the
  // Shepard average of its fluid neighbours' pressure plus the hydrostatic
  // head between them (static walls, so the wall acceleration is zero), and
  // the mirrored (no-slip) velocity. Negative wall pressure is clipped to 0
  // so that fluid is not sucked onto the wall.
  template <int dim>
  void SphSystem<dim>::wall_pass()
  {
    const std::size_t n     = owned;
    const int         vert  = dim - 1;
    const double      g     = prm.gravity;
    const double      supp2 = W.support_squared;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (P.kind[i] != wall)
          continue;
        double   sw = 0, sp = 0, sr = 0;
        Vec<dim> sv{};
        Vec<dim> xi;
        for (int d = 0; d < dim; ++d)
          xi[d] = P.x[d][i];
        for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          {
            const std::uint32_t j = list.neighbours[k];
            if (!acts_as_fluid(P.kind[j]))
              continue;
            Vec<dim> r;
            double   r2 = 0;
            for (int d = 0; d < dim; ++d)
              {
                r[d] = xi[d] - P.x[d][j];
                r2 += r[d] * r[d];
              }
            if (r2 >= supp2)
              continue;
            const double w = W.value(std::sqrt(r2));
            sw += w;
            sp += P.p[j] * w;
            sr += P.rho[j] * r[vert] * w;
            for (int d = 0; d < dim; ++d)
              sv[d] += P.v[d][j] * w;
          }
        if (sw > 0)
          {
            const double pw = pair::wall_pressure(sw, sp, sr, g);
            P.p[i]          = pw;
            P.rho[i]        = eos_.density(pw);
            const double sign = prm.no_slip_walls ? -1.0 : 1.0;
            for (int d = 0; d < dim; ++d)
              P.v[d][i] = sign * sv[d] / sw;
          }
        else
          {
            P.p[i]   = 0;
            P.rho[i] = eos_.rho0;
            for (int d = 0; d < dim; ++d)
              P.v[d][i] = 0;
          }
      }
  }

  template <int dim>
  void SphSystem<dim>::prepare_pair_data()
  {
    // Per-particle factors of the pair terms, so that the pair loop has no
    // division by rho_j and no branch on the particle kind: a particle that
    // is gone has zero mass and volume here and so contributes nothing.
    const std::size_t n = P.size();
    pr.resize(n);
    vol.resize(n);
    m_eff.resize(n);
    nu_eff.resize(n);
    is_fluid.resize(n);
    const double nu_k = prm.kinematic_viscosity;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      {
        const bool   live = P.kind[i] != gone && P.kind[i] != dormant;
        const double rho  = P.rho[i];
        pr[i]       = live ? P.p[i] / (rho * rho) : 0.0;
        m_eff[i]    = live ? P.mass[i] : 0.0;
        vol[i]      = live ? P.mass[i] / rho : 0.0;
        nu_eff[i]   = nu_k + P.nu_les[i];
        is_fluid[i] = acts_as_fluid(P.kind[i]) ? 1.0 : 0.0;
      }
  }

  template <int dim>
  void SphSystem<dim>::fluid_pass()
  {
    const double t_start = omp_get_wtime();
    prepare_pair_data();
    const std::size_t n       = owned;
    const int         vert    = dim - 1;
    const double      g       = prm.gravity;
    const double      inv_l   = W.inv_l;
    const double      alpha_g = W.alpha_g;
    const double      nu_k    = prm.kinematic_viscosity;
    const double      cs_l    = prm.smagorinsky_constant * W.l;
    const double      cs_l2   = cs_l * cs_l;
    const double      eta2_   = eta2;
    // delta-SPH (Fourtakas et al. 2019): D_i = delta l c0 sum_j psi_ij . grad W V_j with the
    // hydrostatic part of rho_j - rho_i removed (linearised Tait: rho0 g dz / c0^2).
    const double delta_term =
      prm.density_diffusion ? 2.0 * prm.density_diffusion_delta * W.l * prm.speed_of_sound : 0.0;
    const double hydro = eos_.rho0 * g / (prm.speed_of_sound * prm.speed_of_sound);
    nu_next.resize(P.size());

    const double *const X  = P.x[0].data();
    const double *const Y  = P.x[1].data();
    const double *const Z  = P.x[vert].data();
    const double *const VX = P.v[0].data();
    const double *const VY = P.v[1].data(); // 2D: only read under dim == 3
    const double *const VZ = P.v[vert].data();
    const double *const RHO = P.rho.data();
    const double *const PR  = pr.data();
    const double *const M   = m_eff.data();
    const double *const VOL = vol.data();
    const double *const NU  = nu_eff.data();
    const double *const FL  = is_fluid.data();
    const std::uint32_t *const NB = list.neighbours.data();

    double             vmax = 0, amax = 0, numax = 0, reach = 0;
    unsigned long long n_int = 0, n_upd = 0;
    const NextMotion   nm    = next_motion;
    const double       dtc   = dt_cap;
    const auto        &VB    = nm.from_half ? P.v_half : P.v;
    int                bad   = 0;
    // buffer particles move at the speed the boundary state gives them (the
    // same on every rank); step() checks collectively if it rose above this
    const double buffer_bound = 2.0 * max_buffer_speed();
    buffer_speed_assumed      = buffer_bound;
    // a buffer particle born near the plane is not in the lists yet: rebuild
    if (births_near_plane)
      reach = std::numeric_limits<double>::infinity();
    births_near_plane = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax, amax, numax, reach) \
  reduction(+ : n_int, n_upd) reduction(| : bad)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (P.kind[i] != fluid)
          {
            nu_next[i] = 0;
            if (is_buffer(P.kind[i]))
              {
                // moves with the boundary state, which changes slowly: bound
                // the next drift by twice the present speed
                double d2 = 0, v2 = 0;
                for (int d = 0; d < dim; ++d)
                  {
                    const double dd = P.x[d][i] - P.x_build[d][i];
                    d2 += dd * dd;
                    v2 += P.v[d][i] * P.v[d][i];
                  }
                const double speed = std::max(2.0 * std::sqrt(v2), buffer_bound);
                reach = std::max(reach, std::sqrt(d2) + (nm.moves ? dtc * speed : 0.0));
                vmax = std::max(vmax, v2);
              }
            continue;
          }
        const double xi = X[i], yi = Y[i], zi = Z[i];
        // in 2D VY aliases VZ (v[1] is the vertical): y terms only in 3D
        const double vxi = VX[i], vyi = dim == 3 ? VY[i] : 0.0, vzi = VZ[i];
        const double rhoi = RHO[i], pr_i = PR[i], nui = NU[i];
        double ax = 0, ay = 0, az = 0, drho = 0, inside = 0, nf = 0;
        double gxx = 0, gxy = 0, gxz = 0, gyx = 0, gyy = 0, gyz = 0, gzx = 0, gzy = 0, gzz = 0;
        const std::uint64_t k0 = list.offsets[i], k1 = list.offsets[i + 1];
#pragma omp simd reduction(+ : ax, ay, az, drho, inside, nf, gxx, gxy, gxz, gyx, gyy, gyz, gzx, \
                             gzy, gzz)
        for (std::uint64_t k = k0; k < k1; ++k)
          {
            const std::uint32_t j  = NB[k];
            const double        rx = xi - X[j];
            const double        rz = zi - Z[j];
            const double        ry = dim == 3 ? yi - Y[j] : 0.0;
            const double        r2 = rx * rx + ry * ry + rz * rz;
            const double        q  = std::sqrt(r2) * inv_l;
            // grad_i W_ij = F r_ij, eq. (2); F = 0 beyond the support 2 l
            const double F   = pair::gradient_factor(q, alpha_g);
            const double in  = pair::in_support(q);
            const double fj  = FL[j];
            const double mj  = M[j];
            const double Vj  = VOL[j];
            const double vx  = vxi - VX[j];
            const double vz  = vzi - VZ[j];
            const double vy  = dim == 3 ? vyi - VY[j] : 0.0;
            const double reg = r2 / (r2 + eta2_);
            // eq. (3): pressure term and laminar + eddy viscous term (walls take the fluid's nu)
            const double fp  = pair::pressure_factor(mj, pr_i, PR[j], F);
            const double nuj = pair::neighbour_viscosity(nui, NU[j], fj);
            const double fv  = pair::viscous_factor(mj, nui, nuj, rhoi, RHO[j], F, reg);
            ax += fp * rx + fv * vx;
            az += fp * rz + fv * vz;
            if constexpr (dim == 3)
              ay += fp * ry + fv * vy;
            // eq. (4): against the wall's own (zero) velocity for wall neighbours
            const double cx = vxi - fj * VX[j], cz = vzi - fj * VZ[j];
            double       cr = cx * rx + cz * rz;
            if constexpr (dim == 3)
              cr += (vyi - fj * VY[j]) * ry;
            // delta-SPH between fluid particles only
            const double drho_t = RHO[j] - rhoi - hydro * (zi - Z[j]);
            drho += pair::continuity(mj, F, cr, fj, delta_term, Vj, drho_t, reg);
            // resolved velocity gradient sum_j V_j (v_j - v_i) (x) grad_i W_ij from fluid
            // neighbours only (see the note in docs/theory.md: the mirrored no-slip ghost
            // velocity would put the wall jump u/dx into |S|)
            const double s = -fj * Vj * F;
            gxx += s * vx * rx;
            gxz += s * vx * rz;
            gzx += s * vz * rx;
            gzz += s * vz * rz;
            if constexpr (dim == 3)
              {
                gxy += s * vx * ry;
                gyx += s * vy * rx;
                gyy += s * vy * ry;
                gyz += s * vy * rz;
                gzy += s * vz * ry;
              }
            inside += in * (mj > 0.0 ? 1.0 : 0.0);
            nf += in * fj;
          }
        az -= g;

        P.a[0][i]    = ax;
        P.a[vert][i] = az;
        if constexpr (dim == 3)
          P.a[1][i] = ay;
        P.drho[i]               = drho;
        P.n_fluid_neighbours[i] = static_cast<std::uint16_t>(std::min(nf, 65535.0));
        // eq. (6): nu_LES = (Cs l)^2 |S|, |S| = sqrt(2 S:S), S = (G + G^T)/2
        double ss = gxx * gxx + gzz * gzz + 0.5 * (gxz + gzx) * (gxz + gzx);
        if constexpr (dim == 3)
          ss += gyy * gyy + 0.5 * (gxy + gyx) * (gxy + gyx) + 0.5 * (gyz + gzy) * (gyz + gzy);
        const double nu_les = pair::smagorinsky(cs_l2, ss);
        nu_next[i]          = nu_les;
        const double a2 = ax * ax + ay * ay + az * az;
        // how far from its build position this particle can be after the next drift
        {
          double d2 = 0, vn2 = 0;
          const double acc[3] = {ax, dim == 3 ? ay : az, az};
          for (int d = 0; d < dim; ++d)
            {
              const double dd = P.x[d][i] - P.x_build[d][i];
              const double vn = VB[d][i] + nm.h * acc[d];
              d2 += dd * dd;
              vn2 += vn * vn;
            }
          const double r = std::sqrt(d2) +
                           (nm.moves ? dtc * (std::sqrt(vn2) + nm.c * dtc * std::sqrt(a2)) : 0.0);
          reach = std::max(reach, r);
        }
        vmax            = std::max(vmax, vxi * vxi + vyi * vyi + vzi * vzi);
        amax            = std::max(amax, a2);
        numax           = std::max(numax, nu_k + nu_les);
        n_int += static_cast<unsigned long long>(inside);
        ++n_upd;
        bad |= !(std::isfinite(a2) && std::isfinite(drho));
      }
    P.nu_les.swap(nu_next);
    times.fluid += omp_get_wtime() - t_start;
    // global maxima for the time step (exact: the same on any rank count)
    // and global sums of the counters and of the outflow
    // one reduction: entries [0, 6) by max, [6, 8) by sum
    double all[8] = {vmax, amax, numax, double(bad), reach, double(escaped), double(n_int),
                     double(n_upd)};
    {
      Timer t{times.exchange};
      MPI_Allreduce(MPI_IN_PLACE, all, 1, block8(), max6_sum2(), comm);
    }
    const double *maxima = all, *sums = all + 6;
    v_max  = std::sqrt(maxima[0]);
    a_max  = std::sqrt(maxima[1]);
    nu_max = maxima[2];
    interactions += static_cast<unsigned long long>(sums[0]);
    last_fluid_count = static_cast<unsigned long long>(sums[1]);
    rebuild_next = !(maxima[4] <= 0.5 * skin); // NaN: rebuild (and fail below)
    if (maxima[5] > 0)
      throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                             "beyond the walls' extent)");
    if (maxima[3] > 0)
      throw NumericalFailure("SPH: non-finite acceleration or density rate (NaN/Inf)");
  }

  template <int dim>
  void SphSystem<dim>::drift(const double dt, const std::array<std::vector<double>, dim> &vel)
  {
    const std::size_t     n   = owned;
    int                   out = 0;
    std::vector<ExactSum> left(omp_get_max_threads());
#pragma omp parallel reduction(| : out)
    {
      ExactSum &mine = left[omp_get_thread_num()];
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        {
          if (P.kind[i] != fluid)
            continue;
          bool outside = false;
          for (int d = 0; d < dim; ++d)
            {
              P.x[d][i] += dt * vel[d][i];
              outside |= !(P.x[d][i] >= box_low[d] && P.x[d][i] <= box_high[d]);
            }
          if (P.x[0][i] > outflow_x)
            {
              P.kind[i] = gone;
              mine.add(P.mass[i]);
            }
          else if (outside)
            out = 1;
        }
    }
    for (const auto &l : left)
      outflow += l;
    escaped |= out; // acted on (on every rank) at the next evaluation
  }

  template <int dim>
  double SphSystem<dim>::fluid_mass() const
  {
    ExactSum s;
    for (std::size_t i = 0; i < owned; ++i)
      if (P.kind[i] == fluid)
        s.add(P.mass[i]);
    return s.global(comm).value();
  }

  template <int dim>
  void SphSystem<dim>::step(const double dt)
  {
    const std::size_t n = owned;
    // the last evaluation bounded this drift assuming dt <= dt_cap
    collective_check = dt > dt_cap * (1.0 + 1e-12) || max_buffer_speed() > buffer_speed_assumed;
    if (prm.integrator == TimeIntegrator::symplectic_euler)
      {
        {
          Timer t{times.integrate};
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i)
            if (P.kind[i] == fluid)
              for (int d = 0; d < dim; ++d)
                P.v[d][i] += dt * P.a[d][i];
          drift(dt, P.v);
          open_boundary_pass(dt);
        }
        // The seed's order: density from the *updated* velocity (and positions).
        // Using d rho/dt of the old state instead would make the acoustic
        // (v, rho) pair a forward-Euler system, unstable at any step (measured:
        // a tank at rest reaches |v| ~ 6 m/s in 1 s). So this scheme costs a
        // second pair pass per step.
        next_motion = {false, false, 0.0, 0.0}; // no drift before the second evaluation
        evaluate();
        {
          Timer        t{times.integrate};
          const auto   nn = owned;
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < nn; ++i)
            if (P.kind[i] == fluid)
              P.rho[i] += dt * P.drho[i];
        }
        next_motion = {true, false, 0.0, 1.0}; // next step: x += dt (v + dt a)
        evaluate();
      }
    else
      {
        // Kick-drift-kick leapfrog. The dissipative terms need v at the new
        // positions: they see the prediction v^n + dt a^n.
        {
          Timer t{times.integrate};
          const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i)
            if (P.kind[i] == fluid)
              {
                for (int d = 0; d < dim; ++d)
                  {
                    P.v_half[d][i] = P.v[d][i] + h * P.a[d][i];
                    P.v[d][i]      = P.v_half[d][i] + h * P.a[d][i];
                  }
                P.rho_half[i] = P.rho[i] + h * P.drho[i];
                P.rho[i]      = P.rho_half[i] + h * P.drho[i];
              }
          drift(dt, P.v_half);
          open_boundary_pass(dt);
        }
        next_motion = {true, true, 0.5 * dt, 0.5}; // v after the second kick, then kick + drift
        evaluate();
        {
          Timer        t{times.integrate};
          const double h  = 0.5 * dt;
          const auto   nn = owned; // the evaluation may have compacted or migrated
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < nn; ++i)
            if (P.kind[i] == fluid)
              {
                for (int d = 0; d < dim; ++d)
                  P.v[d][i] = P.v_half[d][i] + h * P.a[d][i];
                P.rho[i] = P.rho_half[i] + h * P.drho[i];
              }
        }
      }
    particle_updates += last_fluid_count;
  }

  template <int dim>
  double SphSystem<dim>::max_buffer_speed() const
  {
    // the profiles grow with z: the fastest buffer particle is the top one
    double s = 0;
    for (const auto &b : boundaries)
      s = std::max({s, std::abs(b.state.U), std::abs(b.u_at(std::max(b.state.h, 0.0)))});
    return s;
  }

  template <int dim>
  void SphSystem<dim>::set_buffer_state(ParticleSet<dim> &Q, const std::size_t i,
                                        const OpenBoundary &b) const
  {
    const int    vert = dim - 1;
    const double z    = Q.x[vert][i];
    const double h    = b.state.h;
    if (b.side == OpenBoundary::upstream)
      {
        // the slots below the buffer's free surface act, those above sleep
        const bool active = z < h;
        Q.kind[i]         = active ? inlet : dormant;
        Q.rho[i]          = active ? eos_.hydrostatic_density(h - z, prm.gravity) : eos_.rho0;
        Q.v[0][i]         = b.u_at(z);
        for (int d = 1; d < dim; ++d)
          Q.v[d][i] = 0.0;
      }
    else
      {
        Q.rho[i] = eos_.hydrostatic_density(std::max(h - z, 0.0), prm.gravity);
        // a dry section gives no state: the particle keeps its velocity
        if (!b.dry_fluid)
          {
            Q.v[0][i] = b.u_at(z);
            for (int d = 1; d < dim; ++d)
              Q.v[d][i] = 0.0;
          }
      }
    for (int d = 0; d < dim; ++d)
      {
        Q.v_half[d][i] = Q.v[d][i];
        Q.a[d][i]      = 0.0;
      }
    Q.rho_half[i] = Q.rho[i];
    Q.drho[i]     = 0.0;
  }

  // Open boundaries (open_boundary.h, docs/theory.md "Open boundaries"),
  // after the drift of the fluid: every owned buffer particle takes its
  // boundary's state and moves with it; then the transitions, decided by
  // each particle's own position only (so they are the same on any number of
  // ranks):
  //   inlet  -> fluid   crossed the plane into the fluid (inflow += m); a new
  //                     inlet particle is born `depth` behind it (next generation id)
  //   dormant at the plane, or any inlet particle out of the far end (reverse
  //                     flow): reborn at the other end of the buffer, same id
  //   fluid  -> gone    flowed back into the inlet buffer by more than dx/2 while the
  //                     buffer flows out (inflow -= m); while it flows in or rests,
  //                     such a stray particle is reflected at plane - dx/2
  //   fluid  -> outlet  crossed the outlet plane (outflow += m)
  //   outlet -> fluid   flowed back (outflow -= m)
  //   outlet -> gone    out of the far end of the outlet buffer
  // Births wait in `pending` until the next rebuild: a particle born at the
  // far end is out of every fluid particle's reach (the buffer is deeper than
  // 2 l + skin); one born at the near end (reverse flow) forces a rebuild at
  // the next evaluation.
  template <int dim>
  void SphSystem<dim>::open_boundary_pass(const double dt)
  {
    if (boundaries.empty())
      return;
    const OpenBoundary *in = nullptr, *out = nullptr;
    for (const auto &b : boundaries)
      (b.side == OpenBoundary::upstream ? in : out) = &b;
    const int         vert = dim - 1;
    const std::size_t n    = owned;
    ExactSum          d_in, d_out;
    ParticleSet<dim>  born;
    int               near = 0;
    auto              advance_buffer = [&](ParticleSet<dim> &Q, const std::size_t i) {
      const OpenBoundary &b = Q.kind[i] == outlet ? *out : *in;
      set_buffer_state(Q, i, b);
      for (int d = 0; d < dim; ++d)
        Q.x[d][i] += dt * Q.v[d][i];
      return &b;
    };
    auto rebirth = [&](const std::size_t i, const double shift, const std::uint64_t id) {
      const std::size_t k = born.size();
      Vec<dim>          x;
      for (int d = 0; d < dim; ++d)
        x[d] = P.x[d][i];
      x[0] += shift;
      born.add(x, P.rho[i], P.mass[i], static_cast<ParticleKind>(P.kind[i]));
      born.id[k] = id;
      set_buffer_state(born, k, *in);
    };
    (void)vert;
    for (std::size_t i = 0; i < n; ++i)
      {
        const std::uint8_t k = P.kind[i];
        if (k == wall || k == gone)
          continue;
        if (k == fluid)
          {
            const double x = P.x[0][i];
            // half a spacing of tolerance: the fluid at the plane jitters,
            // and the buffer's pressure pushes a particle that strayed in back
            if (in && x < in->plane - 0.5 * dx)
              {
                if (in->U_buffer < -0.01 * std::sqrt(prm.gravity * std::max(in->state.h, 0.0)))
                  {
                    P.kind[i] = gone; // reverse flow: the inlet buffer carries this water now
                    d_in.add(-P.mass[i]);
                  }
                else
                  {
                    // the buffer flows into the domain (or rests): a stray
                    // particle is reflected at the tolerance plane, as by a wall
                    P.x[0][i] = 2.0 * (in->plane - 0.5 * dx) - x;
                    P.v[0][i] = std::abs(P.v[0][i]);
                    P.v_half[0][i] = std::abs(P.v_half[0][i]);
                  }
              }
            else if (out && out->in_buffer(x))
              {
                P.kind[i] = outlet;
                d_out.add(P.mass[i]);
                set_buffer_state(P, i, *out);
              }
            continue;
          }
        if ((k == outlet && !out) || (k != outlet && !in))
          continue;
        const OpenBoundary &b = *advance_buffer(P, i);
        const double        x = P.x[0][i];
        if (b.side == OpenBoundary::downstream)
          {
            if (b.beyond(x))
              P.kind[i] = gone; // left; counted when it entered the buffer
            else if (!b.in_buffer(x))
              {
                P.kind[i] = fluid; // reverse flow at the outlet
                d_out.add(-P.mass[i]);
              }
            continue;
          }
        if (!b.in_buffer(x))
          {
            if (P.kind[i] == inlet)
              {
                // into the fluid; the slot's next generation fills the far end
                P.kind[i] = fluid;
                d_in.add(P.mass[i]);
                const double rho = P.rho[i];
                rebirth(i, -b.depth, P.id[i] + b.n_slots * static_cast<std::uint64_t>(b.layers));
                // the newborn's mass: its own hydrostatic density times the cell volume
                born.mass.back() = born.rho.back() * std::pow(dx, dim);
                (void)rho;
              }
            else
              {
                rebirth(i, -b.depth, P.id[i]); // a dormant slot goes round
                P.kind[i] = gone;
              }
          }
        else if (b.beyond(x))
          {
            rebirth(i, b.depth, P.id[i]); // reverse flow: round to the near end
            P.kind[i] = gone;
            near      = 1;
          }
      }
    // the pending births move with the buffer too (they cannot reach the
    // plane before the next rebuild)
    for (std::size_t i = 0; i < pending.size(); ++i)
      advance_buffer(pending, i);
    pending.append(born);
    n_births += born.size();
    births_near_plane |= near;
    inflow += d_in;
    outflow += d_out;
  }

  template <int dim>
  unsigned long long SphSystem<dim>::births() const
  {
    unsigned long long n = n_births;
    MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    return n;
  }

  template class SphSystem<2>;
  template class SphSystem<3>;
} // namespace tsunamix::sph

#include "common/binary_io.h"

namespace tsunamix::sph
{
  template <int dim>
  void SphSystem<dim>::save(std::ostream &o) const
  {
    using namespace binary;
    put(o, outflow.global(comm).v);
    put(o, inflow.global(comm).v);
    put(o, births());
    put(o, interactions);
    put(o, particle_updates);
    put(o, last_fluid_count);
    put(o, v_max);
    put(o, a_max);
    put(o, nu_max);
    put(o, times);
    put(o, rebuild_next);
    put(o, list.n_builds());
    put(o, repartitions);
    put(o, migrated);
    put_vector(o, balance_history);
    // the owned particles of every rank, then the pending births, gathered
    // field by field to rank 0
    auto gather = [&](const ParticleSet<dim> &Q, const std::size_t n) {
      int              n_local = static_cast<int>(n);
      std::vector<int> counts(size);
      MPI_Gather(&n_local, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
      Q.for_each_field([&](const auto &field) {
        using T = typename std::remove_reference_t<decltype(field)>::value_type;
        std::vector<int> bc(size), bo(size);
        int              total = 0;
        for (int r = 0; r < size; ++r)
          {
            bc[r] = counts[r] * static_cast<int>(sizeof(T));
            bo[r] = total;
            total += bc[r];
          }
        std::vector<T> all(rank == 0 ? total / sizeof(T) : 0);
        MPI_Gatherv(field.data(), n_local * static_cast<int>(sizeof(T)), MPI_BYTE, all.data(),
                    bc.data(), bo.data(), MPI_BYTE, 0, comm);
        put_vector(o, all);
      });
    };
    gather(P, owned);
    gather(pending, pending.size());
    int near = births_near_plane;
    MPI_Allreduce(MPI_IN_PLACE, &near, 1, MPI_INT, MPI_MAX, comm);
    put(o, near);
  }

  template <int dim>
  void SphSystem<dim>::load(std::istream &in)
  {
    using namespace binary;
    get(in, outflow.v);
    get(in, inflow.v);
    get(in, n_births);
    get(in, interactions);
    get(in, particle_updates);
    get(in, last_fluid_count);
    get(in, v_max);
    get(in, a_max);
    get(in, nu_max);
    get(in, times);
    get(in, rebuild_next);
    unsigned builds = 0;
    get(in, builds);
    get(in, repartitions);
    get(in, migrated);
    std::vector<BalanceRecord> history;
    get_vector(in, history);
    auto read_set = [&](ParticleSet<dim> &Q) {
      Q.for_each_field([&](auto &field) { get_vector(in, field); });
      const std::size_t n  = Q.size();
      bool              ok = true;
      Q.for_each_field([&](const auto &field) { ok = ok && field.size() == n; });
      if (!ok)
        throw InputError("checkpoint: inconsistent particle arrays");
    };
    ParticleSet<dim> all, born;
    read_set(all);
    read_set(born);
    int near = 0;
    get(in, near);
    if (rank != 0)
      {
        // the global sums stay on rank 0
        times = StageTimes{}, outflow = ExactSum{}, inflow = ExactSum{};
        n_births = 0;
      }
    // the lists come out as at the last build, so the run goes on bit for bit
    initialise(std::move(all), true);
    // the births wait on rank 0 for the next rebuild, which sends them to their owners
    if (rank == 0)
      pending = std::move(born);
    int any_near = near;
    MPI_Allreduce(MPI_IN_PLACE, &any_near, 1, MPI_INT, MPI_MAX, comm);
    births_near_plane = rank == 0 ? any_near : 0;
    list.set_builds(builds);
    balance_history = std::move(history);
  }

  template void SphSystem<2>::save(std::ostream &) const;
  template void SphSystem<3>::save(std::ostream &) const;
  template void SphSystem<2>::load(std::istream &);
  template void SphSystem<3>::load(std::istream &);
} // namespace tsunamix::sph
