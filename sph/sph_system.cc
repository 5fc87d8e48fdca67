#include "sph/sph_system.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace tsunamix::sph
{
  namespace
  {
    struct Timer
    {
      double &target;
      double  start = omp_get_wtime();
      ~Timer() { target += omp_get_wtime() - start; }
    };
  } // namespace

  template <int dim>
  SphSystem<dim>::SphSystem(const SphParameters &parameters, const double particle_spacing)
    : prm(parameters)
    , dx(particle_spacing)
    , W(parameters.smoothing_length_ratio * particle_spacing)
    , eos_(parameters.reference_density, parameters.speed_of_sound, parameters.gamma)
    , eta2(0.01 * W.l * W.l)
    , skin(parameters.neighbour_skin_ratio * W.support)
  {
    box_low.fill(-std::numeric_limits<double>::infinity());
    box_high.fill(std::numeric_limits<double>::infinity());
  }

  template <int dim>
  void SphSystem<dim>::initialise(ParticleSet<dim> particles)
  {
    P = std::move(particles);
    list.build(P, W.support + skin);
    evaluate();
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
  void SphSystem<dim>::rebuild_if_needed()
  {
    Timer t{times.neighbour_search};
    if (list.needs_rebuild(P, skin))
      list.build(P, W.support + skin);
  }

  template <int dim>
  void SphSystem<dim>::evaluate()
  {
    rebuild_if_needed();
    {
      Timer             t{times.wall};
      const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        if (P.kind[i] == fluid)
          P.p[i] = eos_.pressure(P.rho[i]);
      wall_pass();
    }
    {
      Timer t{times.fluid};
      fluid_pass();
    }
  }

  // Adami, Hu & Adams (2012), eqs. (27)-(28): the wall particle takes the
  // Shepard average of its fluid neighbours' pressure plus the hydrostatic
  // head between them (static walls, so the wall acceleration is zero), and
  // the mirrored (no-slip) velocity. Negative wall pressure is clipped to 0
  // so that fluid is not sucked onto the wall.
  template <int dim>
  void SphSystem<dim>::wall_pass()
  {
    const std::size_t n     = P.size();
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
            if (P.kind[j] != fluid)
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
            const double pw = std::max(0.0, (sp - g * sr) / sw);
            P.p[i]          = pw;
            P.rho[i]        = eos_.density(pw);
            for (int d = 0; d < dim; ++d)
              P.v[d][i] = -sv[d] / sw;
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
  void SphSystem<dim>::fluid_pass()
  {
    const std::size_t n      = P.size();
    const int         vert   = dim - 1;
    const double      g      = prm.gravity;
    const double      supp2  = W.support_squared;
    const double      inv_l  = W.inv_l;
    const double      alpha_g = W.alpha_g;
    const double      nu_k   = prm.kinematic_viscosity;
    const double      cs_l   = prm.smagorinsky_constant * W.l;
    const double      cs_l2  = cs_l * cs_l;
    const double      eta2_  = eta2;
    // delta-SPH (Fourtakas et al. 2019): D_i = delta l c0 sum_j psi_ij . grad W V_j with the
    // hydrostatic part of rho_j - rho_i removed (linearised Tait: rho0 g dz / c0^2).
    const double delta_term =
      prm.density_diffusion ? 2.0 * prm.density_diffusion_delta * W.l * prm.speed_of_sound : 0.0;
    const double hydro = eos_.rho0 * g / (prm.speed_of_sound * prm.speed_of_sound);
    if (nu_next.size() != n)
      nu_next.assign(n, 0.0);

    double             vmax = 0, amax = 0, numax = 0;
    unsigned long long n_int = 0, n_upd = 0;
    int                bad   = 0;
#pragma omp parallel for schedule(static) reduction(max : vmax, amax, numax) \
  reduction(+ : n_int, n_upd) reduction(| : bad)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (P.kind[i] != fluid)
          {
            nu_next[i] = 0;
            continue;
          }
        Vec<dim> xi, vi;
        for (int d = 0; d < dim; ++d)
          {
            xi[d] = P.x[d][i];
            vi[d] = P.v[d][i];
          }
        const double rhoi = P.rho[i];
        const double pr_i = P.p[i] / (rhoi * rhoi);
        const double nui  = nu_k + P.nu_les[i];
        Vec<dim>     acc{};
        double       drho = 0, G[dim][dim] = {};
        unsigned     nf = 0, cnt = 0;

        for (std::uint64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          {
            const std::uint32_t j  = list.neighbours[k];
            const std::uint8_t  kj = P.kind[j];
            Vec<dim>            r;
            double              r2 = 0;
            for (int d = 0; d < dim; ++d)
              {
                r[d] = xi[d] - P.x[d][j];
                r2 += r[d] * r[d];
              }
            if (r2 >= supp2 || kj == gone)
              continue;
            ++cnt;
            const double q   = std::sqrt(r2) * inv_l;
            const double t   = 0.5 * q - 1.0;
            const double F   = alpha_g * t * t * t; // grad_i W_ij = F r_ij, eq. (2)
            const double rhoj = P.rho[j];
            const double mj   = P.mass[j];
            const double Vj   = mj / rhoj;
            Vec<dim>     vij;
            double       vr = 0;
            for (int d = 0; d < dim; ++d)
              {
                vij[d] = vi[d] - P.v[d][j];
                vr += vij[d] * r[d];
              }
            // eq. (3), pressure term
            const double fp = -mj * (pr_i + P.p[j] / (rhoj * rhoj)) * F;
            // eq. (3), laminar + eddy viscous term (walls take the fluid's nu)
            const bool   jf  = kj == fluid;
            const double nuj = jf ? nu_k + P.nu_les[j] : nui;
            const double fv  = mj * (nui + nuj) / (rhoi + rhoj) * 2.0 * F * r2 / (r2 + eta2_);
            for (int d = 0; d < dim; ++d)
              acc[d] += fp * r[d] + fv * vij[d];
            if (jf)
              {
                // eq. (4) and delta-SPH
                drho += mj * F * vr;
                const double drho_t = P.rho[j] - rhoi - hydro * (xi[vert] - P.x[vert][j]);
                drho -= delta_term * F * Vj * drho_t * r2 / (r2 + eta2_);
                ++nf;
                // resolved velocity gradient sum_j V_j (v_j - v_i) (x) grad_i W_ij, from
                // fluid neighbours only: the mirrored no-slip ghost velocity would put
                // the whole wall jump u/dx into |S| and an eddy viscosity that stops
                // the thin front (no wall damping in plain Smagorinsky; docs/theory.md)
                for (int a = 0; a < dim; ++a)
                  for (int b = 0; b < dim; ++b)
                    G[a][b] -= Vj * vij[a] * F * r[b];
              }
            else
              {
                // eq. (4) against the wall's own (zero) velocity
                double vr_w = 0;
                for (int d = 0; d < dim; ++d)
                  vr_w += vi[d] * r[d];
                drho += mj * F * vr_w;
              }
          }
        acc[vert] -= g;

        double a2 = 0, v2 = 0;
        for (int d = 0; d < dim; ++d)
          {
            P.a[d][i] = acc[d];
            a2 += acc[d] * acc[d];
            v2 += vi[d] * vi[d];
          }
        P.drho[i]               = drho;
        P.n_fluid_neighbours[i] = static_cast<std::uint16_t>(std::min(nf, 65535u));
        // eq. (6): nu_LES = (Cs l)^2 |S|, |S| = sqrt(2 S:S), S = (G + G^T)/2
        double ss = 0;
        for (int a = 0; a < dim; ++a)
          for (int b = 0; b < dim; ++b)
            {
              const double s = 0.5 * (G[a][b] + G[b][a]);
              ss += s * s;
            }
        const double nu_les = cs_l2 * std::sqrt(2.0 * ss);
        nu_next[i]          = nu_les;
        vmax                = std::max(vmax, v2);
        amax                = std::max(amax, a2);
        numax               = std::max(numax, nu_k + nu_les);
        n_int += cnt;
        ++n_upd;
        bad |= !(std::isfinite(a2) && std::isfinite(drho));
      }
    P.nu_les.swap(nu_next);
    v_max  = std::sqrt(vmax);
    a_max  = std::sqrt(amax);
    nu_max = numax;
    interactions += n_int;
    last_fluid_count = n_upd;
    if (bad)
      throw NumericalFailure("SPH: non-finite acceleration or density rate (NaN/Inf)");
  }

  template <int dim>
  void SphSystem<dim>::drift(const double dt, const std::array<std::vector<double>, dim> &vel)
  {
    const std::size_t n       = P.size();
    double            gone_m  = 0;
    int               escaped = 0;
#pragma omp parallel for schedule(static) reduction(+ : gone_m) reduction(| : escaped)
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
            gone_m += P.mass[i];
          }
        else if (outside)
          escaped = 1;
      }
    outflow_mass += gone_m;
    if (escaped)
      throw NumericalFailure("SPH: fluid particles escaped the domain (through a wall or "
                             "beyond the walls' extent)");
  }

  template <int dim>
  void SphSystem<dim>::step(const double dt)
  {
    const std::size_t n = P.size();
    if (prm.integrator == TimeIntegrator::symplectic_euler)
      {
        {
          Timer t{times.integrate};
#pragma omp parallel for schedule(static)
          for (std::size_t i = 0; i < n; ++i)
            if (P.kind[i] == fluid)
              {
                for (int d = 0; d < dim; ++d)
                  P.v[d][i] += dt * P.a[d][i];
                P.rho[i] += dt * P.drho[i];
              }
          drift(dt, P.v);
        }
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
        }
        evaluate();
        {
          Timer        t{times.integrate};
          const double h  = 0.5 * dt;
          const auto   nn = P.size(); // the evaluation may have compacted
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
    put(o, outflow_mass);
    put(o, interactions);
    put(o, particle_updates);
    put(o, last_fluid_count);
    put(o, v_max);
    put(o, a_max);
    put(o, nu_max);
    put(o, times);
    for (int d = 0; d < dim; ++d)
      {
        put_vector(o, P.x[d]);
        put_vector(o, P.v[d]);
        put_vector(o, P.a[d]);
        put_vector(o, P.v_half[d]);
      }
    put_vector(o, P.rho);
    put_vector(o, P.rho_half);
    put_vector(o, P.drho);
    put_vector(o, P.p);
    put_vector(o, P.mass);
    put_vector(o, P.nu_les);
    put_vector(o, P.n_fluid_neighbours);
    put_vector(o, P.kind);
    put_vector(o, P.id);
    list.save(o);
  }

  template <int dim>
  void SphSystem<dim>::load(std::istream &in)
  {
    using namespace binary;
    get(in, outflow_mass);
    get(in, interactions);
    get(in, particle_updates);
    get(in, last_fluid_count);
    get(in, v_max);
    get(in, a_max);
    get(in, nu_max);
    get(in, times);
    for (int d = 0; d < dim; ++d)
      {
        get_vector(in, P.x[d]);
        get_vector(in, P.v[d]);
        get_vector(in, P.a[d]);
        get_vector(in, P.v_half[d]);
      }
    get_vector(in, P.rho);
    get_vector(in, P.rho_half);
    get_vector(in, P.drho);
    get_vector(in, P.p);
    get_vector(in, P.mass);
    get_vector(in, P.nu_les);
    get_vector(in, P.n_fluid_neighbours);
    get_vector(in, P.kind);
    get_vector(in, P.id);
    list.load(in);
    const std::size_t n = P.size();
    for (int d = 0; d < dim; ++d)
      if (P.x[d].size() != n || P.v[d].size() != n || P.a[d].size() != n)
        throw InputError("checkpoint: inconsistent particle arrays");
    if (P.kind.size() != n || P.mass.size() != n || list.offsets.size() != n + 1)
      throw InputError("checkpoint: inconsistent particle arrays");
  }

  template void SphSystem<2>::save(std::ostream &) const;
  template void SphSystem<3>::save(std::ostream &) const;
  template void SphSystem<2>::load(std::istream &);
  template void SphSystem<3>::load(std::istream &);
} // namespace tsunamix::sph
