#include "sph/neighbour_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tsunamix::sph
{
  namespace
  {
    /// Uniform grid of cells over a set of points; x is the slowest index.
    /// The cells are those of one global lattice (cell k covers
    /// [k cell, (k+1) cell) in every direction), so a particle's cell does
    /// not depend on which other particles a rank holds.
    template <int dim>
    struct Grid
    {
      double                cell = 1;
      std::array<long, dim> k0{}, n{};

      std::size_t total() const
      {
        std::size_t t = 1;
        for (int d = 0; d < dim; ++d)
          t *= n[d];
        return t;
      }

      long index(const int d, const double x) const
      {
        return std::clamp(static_cast<long>(std::floor(x / cell)) - k0[d], 0L, n[d] - 1);
      }

      template <typename Live>
      void fit(const ParticleSet<dim> &P, const std::size_t count, const double cell_size,
               Live &&live)
      {
        cell = cell_size;
        Vec<dim> lo, hi;
        lo.fill(std::numeric_limits<double>::max());
        hi.fill(std::numeric_limits<double>::lowest());
        for (std::size_t i = 0; i < count; ++i)
          if (live(i))
            for (int d = 0; d < dim; ++d)
              {
                lo[d] = std::min(lo[d], P.x_build[d][i]);
                hi[d] = std::max(hi[d], P.x_build[d][i]);
              }
        for (int d = 0; d < dim; ++d)
          {
            if (lo[d] > hi[d])
              lo[d] = hi[d] = 0;
            k0[d] = static_cast<long>(std::floor(lo[d] / cell));
            n[d]  = static_cast<long>(std::floor(hi[d] / cell)) - k0[d] + 1;
          }
      }

      std::uint32_t cell_of(const ParticleSet<dim> &P, const std::size_t i) const
      {
        std::size_t c = 0;
        for (int d = 0; d < dim; ++d)
          c = c * n[d] + index(d, P.x_build[d][i]);
        return static_cast<std::uint32_t>(c);
      }
    };

    constexpr std::uint32_t dead = std::numeric_limits<std::uint32_t>::max();

    /// Counting sort of particles [0, count) by cell; returns the particle
    /// order and fills cell_start (particles of cell c: [start[c], start[c+1])).
    template <int dim, typename Live>
    std::vector<std::uint32_t> counting_sort(const ParticleSet<dim> &P, const std::size_t count,
                                             const Grid<dim> &G, Live &&live,
                                             std::vector<std::uint32_t> &start)
    {
      std::vector<std::uint32_t> cell(count);
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < count; ++i)
        cell[i] = live(i) ? G.cell_of(P, i) : dead;
      const std::size_t nc = G.total();
      start.assign(nc + 1, 0);
      for (std::size_t i = 0; i < count; ++i)
        if (cell[i] != dead)
          ++start[cell[i] + 1];
      for (std::size_t c = 0; c < nc; ++c)
        start[c + 1] += start[c];
      std::vector<std::uint32_t> order(start[nc]);
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t i = 0; i < count; ++i)
        if (cell[i] != dead)
          order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
      return order;
    }
  } // namespace

  template <int dim>
  void NeighbourList<dim>::sort(ParticleSet<dim> &P, const double cell_size, const bool compact)
  {
    const std::size_t n_all = P.size();
    auto live = [&](const std::size_t i) { return !compact || P.kind[i] != gone; };
    Grid<dim> G;
    G.fit(P, n_all, cell_size, live);
    std::vector<std::uint32_t> start;
    const auto                 order = counting_sort(P, n_all, G, live, start);
    P.permute(order);
    std::size_t per_column = 1;
    for (int d = 1; d < dim; ++d)
      per_column *= G.n[d];
    column_width  = G.cell;
    column_k0     = G.k0[0];
    column_start.resize(G.n[0] + 1);
    for (long c = 0; c <= G.n[0]; ++c)
      column_start[c] = start[c * per_column];
  }

  template <int dim>
  void NeighbourList<dim>::build(const ParticleSet<dim> &P, const std::size_t n_owned,
                                 const double list_radius)
  {
    ++builds;
    const std::size_t n_all = P.size();
    auto              all   = [](std::size_t) { return true; };
    Grid<dim>         G;
    G.fit(P, n_all, list_radius, all);
    std::vector<std::uint32_t> cell_start;
    auto                       in_cell = counting_sort(P, n_all, G, all, cell_start);
    // inside every cell, by global id: the scan below then meets the
    // neighbours of a particle in (global cell, id) order, the same on any
    // rank and for any storage order, so the pair sums are too
    const std::size_t n_cells = G.total();
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < n_cells; ++c)
      std::sort(in_cell.begin() + cell_start[c], in_cell.begin() + cell_start[c + 1],
                [&](const std::uint32_t a, const std::uint32_t b) { return P.id[a] < P.id[b]; });

    const double r2_max    = list_radius * list_radius;
    const auto  &X         = P.x_build;
    const int    n_threads = omp_get_max_threads();
    std::vector<std::vector<std::uint32_t>> local(n_threads);
    std::vector<std::uint64_t>              count(n_owned + 1, 0);
#pragma omp parallel num_threads(n_threads)
    {
      const int         t     = omp_get_thread_num();
      const int         nt    = omp_get_num_threads();
      const std::size_t begin = n_owned * t / nt, end = n_owned * (t + 1) / nt;
      auto             &list  = local[t];
      list.clear();
      list.reserve((end - begin) * (dim == 2 ? 64 : 400));
      for (std::size_t i = begin; i < end; ++i)
        {
          const std::size_t before = list.size();
          if (P.kind[i] != gone)
            {
              const bool            is_wall = P.kind[i] == wall;
              std::array<long, dim> ci;
              for (int d = 0; d < dim; ++d)
                ci[d] = G.index(d, X[d][i]);
              // 3^(dim-1) neighbouring columns; along the fastest (vertical)
              // index three cells are one contiguous range of in_cell.
              const long zlo  = std::max(ci[dim - 1] - 1, 0L);
              const long zhi  = std::min(ci[dim - 1] + 1, G.n[dim - 1] - 1);
              auto       scan = [&](const std::size_t c_base) {
                for (std::uint32_t k = cell_start[c_base + zlo]; k < cell_start[c_base + zhi + 1];
                     ++k)
                  {
                    const std::uint32_t j = in_cell[k];
                    if (j == i || (is_wall && P.kind[j] == wall))
                      continue;
                    double r2 = 0;
                    for (int d = 0; d < dim; ++d)
                      {
                        const double dd = X[d][i] - X[d][j];
                        r2 += dd * dd;
                      }
                    if (r2 < r2_max)
                      list.push_back(j);
                  }
              };
              for (long ix = std::max(ci[0] - 1, 0L); ix <= std::min(ci[0] + 1, G.n[0] - 1); ++ix)
                {
                  if constexpr (dim == 2)
                    scan(static_cast<std::size_t>(ix) * G.n[1]);
                  else
                    for (long iy = std::max(ci[1] - 1, 0L); iy <= std::min(ci[1] + 1, G.n[1] - 1);
                         ++iy)
                      scan((static_cast<std::size_t>(ix) * G.n[1] + iy) * G.n[2]);
                }
            }
          count[i + 1] = list.size() - before;
        }
    }
    offsets.resize(n_owned + 1);
    offsets[0] = 0;
    for (std::size_t i = 0; i < n_owned; ++i)
      offsets[i + 1] = offsets[i] + count[i + 1];
    neighbours.resize(offsets[n_owned]);
#pragma omp parallel num_threads(n_threads)
    {
      const int         t     = omp_get_thread_num();
      const int         nt    = omp_get_num_threads();
      const std::size_t begin = n_owned * t / nt;
      if (!local[t].empty())
        std::copy(local[t].begin(), local[t].end(), neighbours.begin() + offsets[begin]);
    }
  }

  template <int dim>
  bool NeighbourList<dim>::moved_beyond(const ParticleSet<dim> &P, const std::size_t n_owned,
                                        const double skin) const
  {
    const double limit2 = 0.25 * skin * skin;
    int          moved  = 0;
#pragma omp parallel for schedule(static) reduction(| : moved)
    for (std::size_t i = 0; i < n_owned; ++i)
      {
        if (P.kind[i] != fluid && !is_buffer(P.kind[i]))
          continue;
        double r2 = 0;
        for (int d = 0; d < dim; ++d)
          {
            const double dd = P.x[d][i] - P.x_build[d][i];
            r2 += dd * dd;
          }
        moved |= (r2 > limit2);
      }
    return moved != 0;
  }

  template <int dim>
  std::pair<std::size_t, std::size_t> NeighbourList<dim>::x_range(const double x_low,
                                                                  const double x_high) const
  {
    if (column_start.size() < 2)
      return {0, 0};
    const long n = static_cast<long>(column_start.size()) - 1;
    long       a = static_cast<long>(std::floor(x_low / column_width)) - column_k0 - 1;
    long       b = static_cast<long>(std::floor(x_high / column_width)) - column_k0 + 1;
    a            = std::clamp(a, 0L, n - 1);
    b            = std::clamp(b, 0L, n - 1);
    return {column_start[a], column_start[b + 1]};
  }

  template class NeighbourList<2>;
  template class NeighbourList<3>;
} // namespace tsunamix::sph
