/**
 * @file sph_periodic.cc
 * SphSystem, periodic x (docs/theory.md, "Periodic x"): the wrap of the
 * particles that left [x0, x1) at every pair-list rebuild and the periodic
 * images, copies of the particles within the list radius 2 l + skin of
 * either end, shifted by the period, after the halo ghosts. The passes are in
 * sph_system.cc, which calls wrap_periodic() (rebuild) and
 * refresh_periodic_images() (after the wall pass); sph_distribution.cc adds
 * the images before the list build and refreshes them with the ghosts.
 *
 * Why the wrap waits for the rebuild: a particle's pair list holds the
 * neighbours it had where it was built. Moved by -L between rebuilds, it
 * would meet them L away. Until the rebuild a particle beyond x1 (at most
 * skin/2, the rebuild criterion) still pairs correctly with its old
 * neighbours and, through its image beyond x0, with the particles near x0;
 * after it, its build position and its lists are on the other side.
 */
#include <omp.h>

#include <algorithm>
#include <string>

#include "common/errors.h"
#include "sph/sph_system.h"

namespace tsunamix::sph
{
  template <int dim>
  void SphSystem<dim>::check_periodic() const
  {
    if (!periodic_x.on)
      return;
    if (size > 1)
      throw InputError("Periodic channel/Enabled = true: periodic x needs 1 MPI rank (this run "
                       "has " + std::to_string(size) + "); run without mpirun, threads only");
    const double R = W.support + skin;
    if (!(periodic_x.length() >= 2.0 * R))
      throw InputError("Periodic channel/Length = " + std::to_string(periodic_x.length()) +
                       " m is shorter than twice the pair-list radius 2 (2 l + skin) = " +
                       std::to_string(2.0 * R) + " m: a particle would meet two copies of "
                       "another one");
    if (!boundaries.empty() || outflow_x < std::numeric_limits<double>::infinity())
      throw InputError("periodic x excludes open boundaries and an open channel end");
  }

  template <int dim>
  void SphSystem<dim>::wrap_periodic()
  {
    if (!periodic_x.on)
      return;
    const double x0 = periodic_x.x0, x1 = periodic_x.x1, L = periodic_x.length();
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
  void SphSystem<dim>::append_periodic_images()
  {
    images_begin = P.size();
    image_source.clear();
    image_shift.clear();
    wall_images.clear();
    if (!periodic_x.on)
      return;
    // Sources: the owned particles whose build position is within the list
    // radius of an end (all of them are in [x0, x1) after the wrap). With
    // L >= 2 R no particle has two images and no image shares a cell with
    // its source, so (cell, global id) orders the lists as before: an image
    // keeps its source's id.
    const double R = W.support + skin, L = periodic_x.length();
    for (std::size_t i = 0; i < owned; ++i)
      {
        if (P.kind[i] == gone)
          continue;
        const double xb = P.x_build[0][i];
        if (xb < periodic_x.x0 + R)
          {
            image_source.push_back(static_cast<std::uint32_t>(i));
            image_shift.push_back(L);
          }
        if (xb >= periodic_x.x1 - R)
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
  void SphSystem<dim>::refresh_periodic_images(const bool walls)
  {
    if (!periodic_x.on)
      return;
    const std::size_t b = images_begin;
    if (walls)
      {
        const std::size_t m             = wall_images.size();
        const bool        log_law_walls =
          prm.wall_condition == WallCondition::log_law && slow_now; // else held (wall_pass)
#pragma omp parallel for schedule(static)
        for (std::size_t n = 0; n < m; ++n)
          {
            const std::size_t k = wall_images[n], i = b + k, s = image_source[k];
            P.p[i]   = P.p[s];
            P.rho[i] = P.rho[s];
            for (int d = 0; d < dim; ++d)
              P.v[d][i] = P.v[d][s];
            if (log_law_walls)
              for (int d = 0; d < dim; ++d)
                traction[d][i] = traction[d][s];
          }
        return;
      }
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

  template void SphSystem<2>::check_periodic() const;
  template void SphSystem<3>::check_periodic() const;
  template void SphSystem<2>::wrap_periodic();
  template void SphSystem<3>::wrap_periodic();
  template void SphSystem<2>::append_periodic_images();
  template void SphSystem<3>::append_periodic_images();
  template void SphSystem<2>::refresh_periodic_images(bool);
  template void SphSystem<3>::refresh_periodic_images(bool);
} // namespace tsunamix::sph
