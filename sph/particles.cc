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
    for_each_field([&](auto &field) {
      std::remove_reference_t<decltype(field)> tmp;
      apply(field, order, tmp);
    });
  }

  template struct ParticleSet<2>;
  template struct ParticleSet<3>;
} // namespace tsunamix::sph
