#include "sph/neighbour_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsunamix::sph
{
  template <int dim>
  void NeighbourList<dim>::build(ParticleSet<dim> &P, const double list_radius)
  {
    ++builds;
    cell_size = list_radius;
    const std::size_t n_all = P.size();

    // Bounding box of the live particles.
    Vec<dim> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    for (std::size_t i = 0; i < n_all; ++i)
      if (P.kind[i] != gone)
        for (int d = 0; d < dim; ++d)
          {
            lo[d] = std::min(lo[d], P.x[d][i]);
            hi[d] = std::max(hi[d], P.x[d][i]);
          }
    std::size_t n_cells_total = 1;
    for (int d = 0; d < dim; ++d)
      {
        if (lo[d] > hi[d])
          lo[d] = hi[d] = 0;
        origin[d]  = lo[d] - 1e-9;
        n_cells[d] = static_cast<long>(std::floor((hi[d] - origin[d]) / cell_size)) + 1;
        n_cells_total *= n_cells[d];
      }

    // Cell of every live particle; x is the slowest index.
    std::vector<std::uint32_t> cell(n_all);
    const std::uint32_t        dead = std::numeric_limits<std::uint32_t>::max();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n_all; ++i)
      {
        if (P.kind[i] == gone)
          {
            cell[i] = dead;
            continue;
          }
        std::size_t c = 0;
        for (int d = 0; d < dim; ++d)
          {
            long k = static_cast<long>((P.x[d][i] - origin[d]) / cell_size);
            k      = std::clamp(k, 0L, n_cells[d] - 1);
            c      = c * n_cells[d] + k;
          }
        cell[i] = static_cast<std::uint32_t>(c);
      }

    // Counting sort by cell (stable: keeps the previous order inside a cell).
    cell_start.assign(n_cells_total + 1, 0);
    for (std::size_t i = 0; i < n_all; ++i)
      if (cell[i] != dead)
        ++cell_start[cell[i] + 1];
    for (std::size_t c = 0; c < n_cells_total; ++c)
      cell_start[c + 1] += cell_start[c];
    const std::size_t          n = cell_start[n_cells_total];
    std::vector<std::uint32_t> order(n);
    {
      std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
      for (std::size_t i = 0; i < n_all; ++i)
        if (cell[i] != dead)
          order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
    P.permute(order);

    for (int d = 0; d < dim; ++d)
      x_at_build[d] = P.x[d];

    // Pair lists, built in per-thread blocks then concatenated (deterministic).
    const double r2_max    = list_radius * list_radius;
    const int    n_threads = omp_get_max_threads();
    std::vector<std::vector<std::uint32_t>> local(n_threads);
    std::vector<std::uint64_t>              count(n + 1, 0);
#pragma omp parallel num_threads(n_threads)
    {
      const int         t     = omp_get_thread_num();
      const int         nt    = omp_get_num_threads();
      const std::size_t begin = n * t / nt, end = n * (t + 1) / nt;
      auto             &list  = local[t];
      list.clear();
      list.reserve((end - begin) * (dim == 2 ? 64 : 400));
      for (std::size_t i = begin; i < end; ++i)
        {
          const bool           want_all = P.kind[i] == fluid;
          std::array<long, dim> ci;
          for (int d = 0; d < dim; ++d)
            ci[d] = std::clamp(static_cast<long>((P.x[d][i] - origin[d]) / cell_size), 0L,
                               n_cells[d] - 1);
          const std::size_t before = list.size();
          // Loop over the 3^(dim-1) neighbouring columns; along the fastest
          // (vertical) index three cells are one contiguous particle range.
          const long zlo = std::max(ci[dim - 1] - 1, 0L);
          const long zhi = std::min(ci[dim - 1] + 1, n_cells[dim - 1] - 1);
          auto       scan = [&](const std::size_t c_base) {
            const std::uint32_t jb = cell_start[c_base + zlo], je = cell_start[c_base + zhi + 1];
            for (std::uint32_t j = jb; j < je; ++j)
              {
                if (j == i || (!want_all && P.kind[j] != fluid))
                  continue;
                double r2 = 0;
                for (int d = 0; d < dim; ++d)
                  {
                    const double dx = P.x[d][i] - P.x[d][j];
                    r2 += dx * dx;
                  }
                if (r2 < r2_max)
                  list.push_back(j);
              }
          };
          for (long ix = std::max(ci[0] - 1, 0L); ix <= std::min(ci[0] + 1, n_cells[0] - 1); ++ix)
            {
              if constexpr (dim == 2)
                scan(static_cast<std::size_t>(ix) * n_cells[1]);
              else
                for (long iy = std::max(ci[1] - 1, 0L); iy <= std::min(ci[1] + 1, n_cells[1] - 1);
                     ++iy)
                  scan((static_cast<std::size_t>(ix) * n_cells[1] + iy) * n_cells[2]);
            }
          count[i + 1] = list.size() - before;
        }
    }
    offsets.resize(n + 1);
    offsets[0] = 0;
    for (std::size_t i = 0; i < n; ++i)
      offsets[i + 1] = offsets[i] + count[i + 1];
    neighbours.resize(offsets[n]);
#pragma omp parallel num_threads(n_threads)
    {
      const int         t     = omp_get_thread_num();
      const int         nt    = omp_get_num_threads();
      const std::size_t begin = n * t / nt;
      if (t < static_cast<int>(local.size()) && !local[t].empty())
        std::copy(local[t].begin(), local[t].end(), neighbours.begin() + offsets[begin]);
      (void)nt;
    }
  }

  template <int dim>
  bool NeighbourList<dim>::needs_rebuild(const ParticleSet<dim> &P, const double skin) const
  {
    if (x_at_build[0].size() != P.size())
      return true;
    const double limit2 = 0.25 * skin * skin;
    const std::size_t n = P.size();
    int               moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
    for (std::size_t i = 0; i < n; ++i)
      {
        if (P.kind[i] != fluid)
          continue;
        double r2 = 0;
        for (int d = 0; d < dim; ++d)
          {
            const double dx = P.x[d][i] - x_at_build[d][i];
            r2 += dx * dx;
          }
        moved |= (r2 > limit2);
      }
    return moved != 0;
  }

  template <int dim>
  std::pair<std::size_t, std::size_t> NeighbourList<dim>::x_range(const double x_low,
                                                                  const double x_high) const
  {
    if (cell_start.empty())
      return {0, 0};
    long a = static_cast<long>(std::floor((x_low - origin[0]) / cell_size)) - 1;
    long b = static_cast<long>(std::floor((x_high - origin[0]) / cell_size)) + 1;
    a      = std::clamp(a, 0L, n_cells[0] - 1);
    b      = std::clamp(b, 0L, n_cells[0] - 1);
    std::size_t per_column = 1;
    for (int d = 1; d < dim; ++d)
      per_column *= n_cells[d];
    return {cell_start[a * per_column], cell_start[(b + 1) * per_column]};
  }

  template class NeighbourList<2>;
  template class NeighbourList<3>;
} // namespace tsunamix::sph

#include "common/binary_io.h"

namespace tsunamix::sph
{
  template <int dim>
  void NeighbourList<dim>::save(std::ostream &o) const
  {
    using namespace binary;
    put(o, cell_size);
    put(o, origin);
    put(o, n_cells);
    put(o, builds);
    put_vector(o, cell_start);
    put_vector(o, offsets);
    put_vector(o, neighbours);
    for (int d = 0; d < dim; ++d)
      put_vector(o, x_at_build[d]);
  }

  template <int dim>
  void NeighbourList<dim>::load(std::istream &in)
  {
    using namespace binary;
    get(in, cell_size);
    get(in, origin);
    get(in, n_cells);
    get(in, builds);
    get_vector(in, cell_start);
    get_vector(in, offsets);
    get_vector(in, neighbours);
    for (int d = 0; d < dim; ++d)
      get_vector(in, x_at_build[d]);
  }

  template void NeighbourList<2>::save(std::ostream &) const;
  template void NeighbourList<3>::save(std::ostream &) const;
  template void NeighbourList<2>::load(std::istream &);
  template void NeighbourList<3>::load(std::istream &);
} // namespace tsunamix::sph
