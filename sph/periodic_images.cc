#include "sph/periodic_images.h"

#include <omp.h>

#include <string>

#include "common/errors.h"

namespace tsunamix::sph
{
  template <int dim>
  void PeriodicImages<dim>::check(const int n_ranks, const double radius,
                                  const bool open_ends) const
  {
    if (!period_.on)
      return;
    if (n_ranks > 1)
      throw InputError("Periodic channel/Enabled = true: periodic x needs 1 MPI rank (this run "
                       "has " + std::to_string(n_ranks) + "); run without mpirun, threads only");
    const double R = radius;
    if (!(period_.length() >= 2.0 * R))
      throw InputError("Periodic channel/Length = " + std::to_string(period_.length()) +
                       " m is shorter than twice the pair-list radius 2 (2 l + skin) = " +
                       std::to_string(2.0 * R) + " m: a particle would meet two copies of "
                       "another one");
    if (open_ends)
      throw InputError("periodic x excludes open boundaries and an open channel end");
  }

  template <int dim>
  void PeriodicImages<dim>::wrap(ParticleSet<dim> &P, const std::size_t owned) const
  {
    if (!period_.on)
      return;
    const double x0 = period_.x0, x1 = period_.x1, L = period_.length();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < owned; ++i)
      {
        if (P.kind[i] == wall || P.kind[i] == gone)
          continue;
        // x and x_build together: the displacement x - x_build stays what it was
        const double shift = P.x[0][i] >= x1 ? -L : P.x[0][i] < x0 ? L : 0.0;
        if (shift != 0.0)
          {
            P.x[0][i] += shift;
            P.x_build[0][i] += shift;
          }
      }
  }

  template <int dim>
  void PeriodicImages<dim>::append(ParticleSet<dim> &P, const std::size_t owned,
                                   const double radius)
  {
    images_begin = P.size();
    image_source.clear();
    image_shift.clear();
    wall_images.clear();
    if (!period_.on)
      return;
    // Sources: the owned particles whose build position is within the list
    // radius of an end (all of them are in [x0, x1) after the wrap). With
    // L >= 2 R no particle has two images and no image shares a cell with
    // its source, so (cell, global id) orders the lists as before: an image
    // keeps its source's id.
    const double R = radius, L = period_.length();
    for (std::size_t i = 0; i < owned; ++i)
      {
        if (P.kind[i] == gone)
          continue;
        const double xb = P.x_build[0][i];
        if (xb < period_.x0 + R)
          {
            image_source.push_back(static_cast<std::uint32_t>(i));
            image_shift.push_back(L);
          }
        if (xb >= period_.x1 - R)
          {
            image_source.push_back(static_cast<std::uint32_t>(i));
            image_shift.push_back(-L);
          }
      }
    const std::size_t m = image_source.size();
    P.for_each_field([&](auto &f) {
      f.resize(images_begin + m);
      for (std::size_t k = 0; k < m; ++k)
        f[images_begin + k] = f[image_source[k]];
    });
    for (std::size_t k = 0; k < m; ++k)
      {
        P.x[0][images_begin + k] = P.x[0][image_source[k]] + image_shift[k];
        P.x_build[0][images_begin + k] += image_shift[k];
        if (P.kind[image_source[k]] == wall)
          wall_images.push_back(static_cast<std::uint32_t>(k));
      }
  }

  template <int dim>
  void PeriodicImages<dim>::refresh_walls(ParticleSet<dim>                     &P,
                                          std::array<std::vector<double>, dim> *traction) const
  {
    if (!period_.on)
      return;
    const std::size_t b = images_begin;
    const std::size_t m = wall_images.size();
#pragma omp parallel for schedule(static)
    for (std::size_t n = 0; n < m; ++n)
      {
        const std::size_t k = wall_images[n], i = b + k, s = image_source[k];
        P.p[i]   = P.p[s];
        P.rho[i] = P.rho[s];
        for (int d = 0; d < dim; ++d)
          P.v[d][i] = P.v[d][s];
        if (traction)
          for (int d = 0; d < dim; ++d)
            (*traction)[d][i] = (*traction)[d][s];
      }
  }

  template <int dim>
  void PeriodicImages<dim>::refresh(ParticleSet<dim> &P) const
  {
    if (!period_.on)
      return;
    const std::size_t b = images_begin;
    const std::size_t m = image_source.size();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < m; ++k)
      {
        const std::size_t i = b + k, s = image_source[k];
        P.x[0][i] = P.x[0][s] + image_shift[k];
        for (int d = 1; d < dim; ++d)
          P.x[d][i] = P.x[d][s];
        for (int d = 0; d < dim; ++d)
          P.v[d][i] = P.v[d][s];
        P.rho[i]    = P.rho[s];
        P.nu_les[i] = P.nu_les[s];
        P.wall_distance[i]    = P.wall_distance[s];
        P.surface_distance[i] = P.surface_distance[s];
        P.kind[i]   = P.kind[s];
      }
  }

  template <int dim>
  void PeriodicImages<dim>::copy_neighbour_counts(ParticleSet<dim> &P) const
  {
    if (!period_.on)
      return;
    for (std::size_t k = 0; k < image_source.size(); ++k)
      P.n_fluid_neighbours[images_begin + k] = P.n_fluid_neighbours[image_source[k]];
  }

  template class PeriodicImages<2>;
  template class PeriodicImages<3>;
} // namespace tsunamix::sph
