// SphSystem: the loads on the structures (docs/theory.md, "Structures and loads").
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "sph/pair_physics.h"
#include "sph/sph_system.h"

namespace tsunamix::sph
{
  template <int dim>
  void SphSystem<dim>::set_structures(const std::vector<std::array<double, 3>> &reference)
  {
    structures.set_reference(reference);
  }

  // One pass over the owned structure wall particles, after the fluid pass:
  // their lists hold every non-wall particle within 2 l + skin, so every
  // fluid neighbour f of a wall particle w is there. The pair factors (pr,
  // m_eff, nu_eff) are the ones the fluid pass used, and the force on f
  // because of w is m_f times w's term of eq. (3):
  //   m_f [fp r_fw + fv v_fw] (+ F T_w / s_f, the log-law traction share)
  // with fp = -m_w (p_f/rho_f^2 + p_w/rho_w^2) F, fv the viscous factor with
  // nu_w = nu_f. The wall takes minus that (Newton's third law). Each
  // particle's force is a sum in list order (the same on any rank), the
  // per-structure totals are ExactSums (independent of the order).
  template <int dim>
  void SphSystem<dim>::structure_pass()
  {
    const std::size_t n_s = structures.size();
    const std::size_t n   = owned;
    const int         vert = dim - 1;
    const double      inv_l = W.inv_l, alpha_g = W.alpha_g, supp2 = W.support_squared;
    const double      eta2_ = eta2;
    const bool        log_law = prm.wall_condition == WallCondition::log_law;
    const int         n_threads = omp_get_max_threads();
    // dual time stepping: mode 1 (advection step) sums the pressure part and
    // the slow part (viscous + wall law) apart and keeps the slow one; mode 2
    // (acoustic sub-step) sums the pressure part and adds the held slow one,
    // as the fluid does with a_slow, so the balance stays exact
    const int mode = !dual() ? 0 : slow_now ? 1 : 2;
    std::vector<std::vector<std::array<ExactSum, 6>>> partial(
      n_threads, std::vector<std::array<ExactSum, 6>>(n_s));
    std::vector<std::vector<std::array<ExactSum, 6>>> partial_slow(
      mode == 1 ? n_threads : 0, std::vector<std::array<ExactSum, 6>>(n_s));
    auto add_load = [&](std::array<ExactSum, 6> &acc, const Vec<dim> &f, const std::size_t w,
                        const std::array<double, 3> &ref) {
      // (x, y, z) components; 2D has no y
      const double F3[3] = {f[0], dim == 3 ? f[1 % dim] : 0.0, f[vert]};
      const double r3[3] = {P.x[0][w] - ref[0], dim == 3 ? P.x[1 % dim][w] - ref[1] : 0.0,
                            P.x[vert][w] - ref[2]};
      for (int d = 0; d < 3; ++d)
        acc[d].add(F3[d]);
      if constexpr (dim == 3)
        {
          acc[3].add(r3[1] * F3[2] - r3[2] * F3[1]);
          acc[4].add(r3[2] * F3[0] - r3[0] * F3[2]);
          acc[5].add(r3[0] * F3[1] - r3[1] * F3[0]);
        }
    };
#pragma omp parallel
    {
      auto &mine = partial[omp_get_thread_num()];
#pragma omp for schedule(static)
      for (std::size_t w = 0; w < n; ++w)
        {
          if (P.kind[w] != wall || P.body[w] <= 0)
            continue;
          const std::size_t s = static_cast<std::size_t>(P.body[w] - 1);
          if (s >= n_s)
            continue;
          Vec<dim> f{}, fs{};
          for (std::uint64_t k = list.offsets[w]; k < list.offsets[w + 1]; ++k)
            {
              const std::uint32_t j = list.neighbours[k];
              if (P.kind[j] != fluid)
                continue; // buffer particles move as prescribed: no force on them
              Vec<dim> r, v;
              double   r2 = 0;
              for (int d = 0; d < dim; ++d)
                {
                  r[d] = P.x[d][j] - P.x[d][w];
                  v[d] = P.v[d][j] - P.v[d][w];
                  r2 += r[d] * r[d];
                }
              if (!(r2 < supp2))
                continue;
              const double q   = std::sqrt(r2) * inv_l;
              const double F   = pair::gradient_factor(q, alpha_g);
              const double reg = r2 / (r2 + eta2_);
              const double fp  = pair::pressure_factor(m_eff[w], pr[j], pr[w], F);
              const double mf = m_eff[j];
              if (mode == 2)
                {
                  for (int d = 0; d < dim; ++d)
                    f[d] -= mf * (fp * r[d]);
                  continue;
                }
              const double nuj = pair::neighbour_viscosity(nu_eff[j], nu_eff[w], 0.0);
              const double fv  = pair::viscous_factor(pair::viscous_mass(m_eff[w], 0.0, log_law),
                                                      nu_eff[j], nuj, P.rho[j], P.rho[w], F, reg);
              for (int d = 0; d < dim; ++d)
                {
                  if (mode == 1)
                    {
                      f[d] -= mf * (fp * r[d]);
                      double on_s = mf * (fv * v[d]);
                      if (log_law)
                        on_s += F * traction[d][w];
                      fs[d] -= on_s;
                      continue;
                    }
                  double on_f = mf * (fp * r[d] + fv * v[d]);
                  if (log_law)
                    on_f += F * traction[d][w];
                  f[d] -= on_f;
                }
            }
          const auto &ref = structures.reference(s);
          add_load(mine[s], f, w, ref);
          if (mode == 1)
            add_load(partial_slow[omp_get_thread_num()][s], fs, w, ref);
        }
    }
    structures.store(partial, partial_slow, mode != 0);
  }

  template void SphSystem<2>::set_structures(const std::vector<std::array<double, 3>> &);
  template void SphSystem<3>::set_structures(const std::vector<std::array<double, 3>> &);
  template void SphSystem<2>::structure_pass();
  template void SphSystem<3>::structure_pass();
} // namespace tsunamix::sph
