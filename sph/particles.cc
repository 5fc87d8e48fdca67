#include "sph/particles.h"

namespace tsunamix::sph
{
  namespace
  {
    template <typename T>
    void apply(std::vector<T> &data, const std::vector<std::uint32_t> &order, std::vector<T> &tmp)
    {
      tmp.resize(order.size());
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < order.size(); ++i)
        tmp[i] = data[order[i]];
      data.swap(tmp);
    }
  } // namespace

  template <int dim>
  void ParticleSet<dim>::permute(const std::vector<std::uint32_t> &order)
  {
    std::vector<double> tmp;
    for (int d = 0; d < dim; ++d)
      {
        apply(x[d], order, tmp);
        apply(v[d], order, tmp);
        apply(a[d], order, tmp);
        apply(v_half[d], order, tmp);
      }
    apply(rho, order, tmp);
    apply(rho_half, order, tmp);
    apply(drho, order, tmp);
    apply(p, order, tmp);
    apply(mass, order, tmp);
    apply(nu_les, order, tmp);
    std::vector<std::uint16_t> t16;
    apply(n_fluid_neighbours, order, t16);
    std::vector<std::uint8_t> t8;
    apply(kind, order, t8);
    std::vector<std::uint64_t> t64;
    apply(id, order, t64);
  }

  template struct ParticleSet<2>;
  template struct ParticleSet<3>;
} // namespace tsunamix::sph
