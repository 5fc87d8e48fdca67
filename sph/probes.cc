#include "sph/probes.h"

#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/sph_system.h"

namespace tsunamix::sph
{
  ProbeSettings ProbeSettings::from(const RunParameters &prm)
  {
    ProbeSettings s;
    s.particle_spacing = prm.sph.particle_spacing;
    s.channel_width    = prm.dam_break.channel_width;
    s.gravity          = prm.sph.gravity;
    s.front_when_dry   = -prm.dam_break.reservoir_length;
    return s;
  }

  template <int dim>
  Probes<dim>::Probes(const SphSystem<dim> &system, const ProbeSettings &settings)
    : system(system)
    , settings(settings)
    , dx(settings.particle_spacing)
  {}

  template <int dim>
  bool Probes<dim>::probe_candidate(const std::size_t i, const unsigned min_neighbours) const
  {
    const auto &P = system.particles();
    return P.kind[i] == fluid && P.n_fluid_neighbours[i] >= min_neighbours;
  }

  template <int dim>
  typename Probes<dim>::MainBody Probes<dim>::main_body(const unsigned min_neighbours) const
  {
    auto probe_candidate = [&](const std::size_t i) {
      return this->probe_candidate(i, min_neighbours);
    };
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

  template <int dim>
  std::vector<typename Probes<dim>::Near> Probes<dim>::gather_near(std::vector<double> xs,
                                                                    const bool fluid_only,
                                                                    const bool all_y) const
  {
    const MainBody body = main_body();
    const auto  &P    = system.particles();
    const double supp = system.kernel().support;
    const double yc   = settings.y_centre();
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
            const bool in_body = system.periodic_x().on || body.contains(xj);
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

  template <int dim>
  std::pair<std::size_t, std::size_t> Probes<dim>::line_range(const std::vector<Near> &near,
                                                               const double x, const double supp)
  {
    auto lo = std::lower_bound(near.begin(), near.end(), x - supp,
                               [](const Near &a, const double v) { return a.x[0] < v; });
    auto hi = std::upper_bound(near.begin(), near.end(), x + supp,
                               [](const double v, const Near &a) { return v < a.x[0]; });
    return {static_cast<std::size_t>(lo - near.begin()),
            static_cast<std::size_t>(hi - near.begin())};
  }

  template <int dim>
  double Probes<dim>::weight(const Vec<dim> &point, const Near &q) const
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

  template <int dim>
  std::pair<double, double> Probes<dim>::shepard_u(const Vec<dim> &point,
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

  template <int dim>
  double Probes<dim>::depth_at(const double x, const std::vector<Near> &gathered) const
  {
    return depth_at(x, settings.y_centre(), gathered);
  }

  template <int dim>
  double Probes<dim>::depth_at(const double x, const double y,
                               const std::vector<Near> &gathered) const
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
    const double z_bed   = settings.bed_z(x, y);
    double       z       = z_top + supp;
    double       c_above = colour(z);
    while (z > z_bed)
      {
        const double z_below = std::max(z_bed, z - step);
        const double c_below = colour(z_below);
        if (c_below >= 0.5)
          {
            // linear interpolation of the 1/2 crossing
            const double w = (c_below - 0.5) / std::max(c_below - c_above, 1e-300);
            return std::max(0.0, z_below + w * (z - z_below) - z_bed);
          }
        z       = z_below;
        c_above = c_below;
        if (z <= z_bed)
          break;
      }
    return 0.0;
  }

  template <int dim>
  std::vector<double> Probes<dim>::depths(const std::vector<double> &xs) const
  {
    const double start    = omp_get_wtime();
    const auto   gathered = gather_near(xs, false);
    std::vector<double> h(xs.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (std::size_t k = 0; k < xs.size(); ++k)
      h[k] = depth_at(xs[k], gathered);
    seconds_ += omp_get_wtime() - start;
    return h;
  }

  template <int dim>
  std::array<double, 2> Probes<dim>::section_at(const double x, const double y,
                                                const std::vector<Near> &gathered) const
  {
    const auto  &K = system.kernel();
    const double h     = depth_at(x, y, gathered);
    const double z_bed = settings.bed_z(x, y);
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
        point[dim - 1] = z_bed + (m + 0.5) * h / nz;
        if constexpr (dim == 3)
          point[1] = y;
        const auto [su, sw] = shepard_u(point, near);
        if (sw > 0)
          q += su / sw * h / nz;
      }
    return {h, q};
  }

  template <int dim>
  std::vector<std::array<double, 2>> Probes<dim>::sections(const std::vector<double> &xs) const
  {
    const double start    = omp_get_wtime();
    const auto   gathered = gather_near(xs, false, dim == 3);
    std::vector<double> ys{settings.y_centre()};
    if constexpr (dim == 3)
      {
        const double W = settings.channel_width, l = system.kernel().l, y0 = settings.y_min;
        const int    n = std::max(1, static_cast<int>(std::lround((W - 2 * l) / l)) + 1);
        ys.clear();
        for (int m = 0; m < n; ++m)
          ys.push_back(y0 + (n == 1 ? 0.5 * W : l + m * (W - 2 * l) / (n - 1)));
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
    seconds_ += omp_get_wtime() - start;
    return out;
  }

  template <int dim>
  std::vector<double> Probes<dim>::discharges(const std::vector<double> &xs) const
  {
    std::vector<double> q;
    for (const auto &s : sections(xs))
      q.push_back(s[1]);
    return q;
  }

  template <int dim>
  double Probes<dim>::front_position() const
  {
    const MainBody body = main_body();
    return body.any ? body.x_hi : settings.front_when_dry;
  }

  template <int dim>
  double Probes<dim>::shoreline_position() const
  {
    const MainBody body = main_body(shoreline_min_neighbours);
    return body.any ? body.x_hi : settings.front_when_dry;
  }

  template <int dim>
  std::vector<std::array<double, 2>> Probes<dim>::velocity_profile(const double x) const
  {
    const auto  &K        = system.kernel();
    const auto   gathered = gather_near({x}, false);
    const double h        = depth_at(x, gathered);
    const double z_bed    = settings.bed_z(x, settings.y_centre());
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
        point[dim - 1] = z_bed + z;
        if constexpr (dim == 3)
          point[1] = settings.y_centre();
        const auto [su, sw] = shepard_u(point, near);
        if (sw > 0.2)
          profile.push_back({z, su / sw});
      }
    return profile;
  }

  template <int dim>
  std::vector<Vec<dim>>
  Probes<dim>::face_normals(const std::vector<std::array<double, 3>> &points) const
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
            if (nn == 0 || on <= 0.25 * settings.particle_spacing || r2 > b[0] ||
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

  template <int dim>
  std::vector<std::array<double, 3>>
  Probes<dim>::normals(const std::vector<std::array<double, 3>> &points) const
  {
    if (normal_cache.size() != points.size()) // else those pressures() found
      normal_cache = face_normals(points);
    std::vector<std::array<double, 3>> out;
    for (const auto &n : normal_cache)
      out.push_back(dim == 3 ? std::array<double, 3>{n[0], n[1], n[dim - 1]} :
                               std::array<double, 3>{n[0], 0.0, n[dim - 1]});
    return out;
  }

  template <int dim>
  std::vector<double> Probes<dim>::pressures(const std::vector<std::array<double, 3>> &points) const
  {
    const double        start = omp_get_wtime();
    if (normal_cache.size() != points.size())
      normal_cache = face_normals(points);
    std::vector<double> xs;
    for (const auto &q : points)
      xs.push_back(q[0]);
    const auto          gathered = gather_near(xs, true, true);
    const double        supp     = system.kernel().support;
    const double        g        = settings.gravity;
    std::vector<double> out(points.size(), 0.0);
    for (std::size_t k = 0; k < points.size(); ++k)
      {
        Vec<dim> point;
        point[0]       = points[k][0];
        point[dim - 1] = points[k][2];
        if constexpr (dim == 3)
          point[1] = points[k][1];
        const auto [b, e] = line_range(gathered, point[0], supp);
        const Vec<dim> &nk = normal_cache[k];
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
    seconds_ += omp_get_wtime() - start;
    return out;
  }
  template class Probes<2>;
  template class Probes<3>;
} // namespace tsunamix::sph
