// The cached cell-list pair lists hold exactly the pairs of brute force N^2
// (within the list radius; fluid: all neighbours, wall: fluid neighbours).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "sph/neighbour_list.h"

using namespace tsunamix::sph;

namespace
{
  template <int dim>
  void compare_with_brute_force(ParticleSet<dim> P, const double radius)
  {
    NeighbourList<dim> list;
    list.sort(P, radius, true);
    list.build(P, P.size(), radius);
    const std::size_t n = P.size();
    std::size_t       total = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        std::set<std::uint64_t> fast, brute;
        for (auto k = list.offsets[i]; k < list.offsets[i + 1]; ++k)
          {
            const bool inserted = fast.insert(P.id[list.neighbours[k]]).second;
            EXPECT_TRUE(inserted) << "duplicate neighbour";

          }
        for (std::size_t j = 0; j < n; ++j)
          {
            if (j == i || (P.kind[i] == wall && P.kind[j] != fluid))
              continue;
            double r2 = 0;
            for (int d = 0; d < dim; ++d)
              r2 += (P.x[d][i] - P.x[d][j]) * (P.x[d][i] - P.x[d][j]);
            if (r2 < radius * radius)
              brute.insert(P.id[j]);
          }
        ASSERT_EQ(fast, brute) << "particle " << P.id[i];
        total += brute.size();
      }
    EXPECT_GT(total, n); // the test is not vacuous
  }

  template <int dim>
  ParticleSet<dim> random_particles(const std::size_t n, const unsigned seed)
  {
    std::mt19937                           rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    ParticleSet<dim>                       P;
    for (std::size_t i = 0; i < n; ++i)
      {
        Vec<dim> x;
        for (int d = 0; d < dim; ++d)
          x[d] = u(rng) * (d == 0 ? 2.0 : 1.0) - 0.3;
        P.add(x, 1000, 1, u(rng) < 0.25 ? wall : fluid);
      }
    return P;
  }

  template <int dim>
  ParticleSet<dim> lattice_particles(const int n, const double dx)
  {
    ParticleSet<dim> P;
    if constexpr (dim == 2)
      for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k)
          P.add({i * dx, k * dx}, 1000, 1, k < 3 ? wall : fluid);
    else
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < n; ++k)
            P.add({i * dx, j * dx, k * dx}, 1000, 1, k < 3 ? wall : fluid);
    return P;
  }
} // namespace

TEST(NeighbourList, RandomMatchesBruteForce2D)
{
  compare_with_brute_force(random_particles<2>(3000, 1), 0.05);
  compare_with_brute_force(random_particles<2>(500, 2), 0.3);
}

TEST(NeighbourList, RandomMatchesBruteForce3D)
{
  compare_with_brute_force(random_particles<3>(3000, 3), 0.12);
}

TEST(NeighbourList, LatticeMatchesBruteForce)
{
  // Lattice points sit exactly at multiples of the radius / spacing ratio: the
  // boundary cases r = radius are excluded by both.
  compare_with_brute_force(lattice_particles<2>(40, 0.01), 0.0483);
  compare_with_brute_force(lattice_particles<2>(30, 0.01), 0.03);
  compare_with_brute_force(lattice_particles<3>(14, 0.01), 0.0483);
}

TEST(NeighbourList, CompactsGoneAndKeepsIds)
{
  auto P = random_particles<2>(1000, 7);
  for (std::size_t i = 0; i < P.size(); i += 3)
    P.kind[i] = gone;
  const auto         n_live = P.size() - P.count(gone);
  std::set<std::uint64_t> ids_before;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] != gone)
      ids_before.insert(P.id[i]);
  NeighbourList<2> list;
  list.sort(P, 0.05, true);
  EXPECT_EQ(P.size(), n_live);
  std::set<std::uint64_t> ids_after(P.id.begin(), P.id.end());
  EXPECT_EQ(ids_before, ids_after);
  compare_with_brute_force(P, 0.05);
}

TEST(NeighbourList, RebuildCriterion)
{
  auto             P = lattice_particles<2>(20, 0.01);
  NeighbourList<2> list;
  list.sort(P, 0.05, true);
  list.build(P, P.size(), 0.05);
  EXPECT_FALSE(list.moved_beyond(P, P.size(), 0.01));
  // a fluid particle moves by 0.6 * skin/2 ... still fine; by 1.1 * skin/2: rebuild
  std::size_t f = 0;
  while (P.kind[f] != fluid)
    ++f;
  P.x[0][f] += 0.003;
  EXPECT_FALSE(list.moved_beyond(P, P.size(), 0.01));
  P.x[0][f] += 0.0025;
  EXPECT_TRUE(list.moved_beyond(P, P.size(), 0.01));
  // ... unless it is not owned (a ghost's owner decides)
  EXPECT_FALSE(list.moved_beyond(P, f, 0.01));
}

TEST(NeighbourList, ListsDependOnBuildPositionsOnly)
{
  // The same particles stored in another order, with current positions
  // scrambled: the lists (as id sequences) are identical, because they are
  // built from x_build and sorted by id.
  auto P = random_particles<2>(2000, 11);
  auto Q = P;
  std::vector<std::uint32_t> order(Q.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = static_cast<std::uint32_t>(order.size() - 1 - i);
  Q.permute(order);
  for (std::size_t i = 0; i < Q.size(); ++i)
    Q.x[0][i] += 0.01 * std::sin(double(i));
  NeighbourList<2> lp, lq;
  lp.build(P, P.size(), 0.05);
  lq.build(Q, Q.size(), 0.05);
  std::vector<std::vector<std::uint64_t>> a(P.size()), b(Q.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    for (auto k = lp.offsets[i]; k < lp.offsets[i + 1]; ++k)
      a[P.id[i]].push_back(P.id[lp.neighbours[k]]);
  for (std::size_t i = 0; i < Q.size(); ++i)
    for (auto k = lq.offsets[i]; k < lq.offsets[i + 1]; ++k)
      b[Q.id[i]].push_back(Q.id[lq.neighbours[k]]);
  EXPECT_EQ(a, b);
}

TEST(NeighbourList, GhostsAreNeighboursButHaveNoLists)
{
  // particles [0, n_owned) are owned; the rest are ghosts: they appear in
  // the owned particles' lists and get none of their own
  auto              P       = random_particles<2>(1500, 5);
  const std::size_t n_owned = 900;
  NeighbourList<2>  list;
  list.build(P, n_owned, 0.08);
  ASSERT_EQ(list.offsets.size(), n_owned + 1);
  std::size_t to_ghosts = 0;
  for (std::size_t k = 0; k < list.neighbours.size(); ++k)
    to_ghosts += list.neighbours[k] >= n_owned;
  EXPECT_GT(to_ghosts, 0u);
}
