// MPI tests of the SPH domain decomposition (Zoltan RCB), run by ctest at 1,
// 2 and 3 ranks: balance, ownership, conservation of particles, halo
// completeness against brute force, through what the SPH system calls
// (partition, box, owner: sph/sph_distribution.cc).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <random>

#include "sph/decomposition.h"
#include "world.h"

using namespace tsunamix::sph;

namespace
{
  int rank() { return tsunamix::testing::world_rank(); }
  int n_ranks() { return tsunamix::testing::world_size(); }

  /// A dam-break-like cloud: a dense reservoir block, a thin layer downstream,
  /// all created on rank 0 (the worst start: everything on one rank).
  ParticleSet<2> dam_break_cloud(const std::size_t n_total)
  {
    ParticleSet<2> P;
    if (rank() != 0)
      return P;
    std::mt19937                           rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n_total; ++i)
      {
        const bool reservoir = i < 3 * n_total / 4;
        const double x = reservoir ? -2.0 + 2.0 * u(rng) : 4.0 * u(rng);
        const double z = reservoir ? 0.4 * u(rng) : 0.05 * u(rng);
        P.add({x, z}, 1000.0, 1.0, u(rng) < 0.1 ? wall : fluid);
      }
    return P;
  }

  std::vector<std::array<double, 3>> coordinates(const ParticleSet<2> &P)
  {
    std::vector<std::array<double, 3>> x(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
      x[i] = {P.x[0][i], P.x[1][i], 0.0};
    return x;
  }

  std::vector<float> weights(const ParticleSet<2> &P)
  {
    std::vector<float> w(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
      w[i] = P.kind[i] == fluid ? 1.0f : 0.25f;
    return w;
  }

  /// Is (x, z) within @p margin of the box of rank @p r? The test the SPH
  /// system makes of a part's box for ghosts and for migration between
  /// repartitions (sph/sph_distribution.cc). One rank has no cuts (Zoltan
  /// makes no boxes, and the system asks for none): everything is in.
  bool near_box(const Decomposition &dec, const int r, const double x, const double z,
                const double margin)
  {
    if (dec.n_ranks() == 1)
      return true;
    const auto [lo, hi] = dec.box(r);
    return x >= lo[0] - margin && x <= hi[0] + margin && z >= lo[1] - margin &&
           z <= hi[1] + margin;
  }
} // namespace

TEST(Decomposition, BalancesConservesAndAssignsOwners)
{
  const std::size_t N = 20000;
  auto              P = dam_break_cloud(N);
  Decomposition     dec(MPI_COMM_WORLD, 2, 1.05);
  const auto        dest = dec.partition(coordinates(P), weights(P), P.id);
  migrate(P, dest, MPI_COMM_WORLD);

  // every particle exactly once
  unsigned long long n_local = P.size(), n_global = 0;
  MPI_Allreduce(&n_local, &n_global, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(n_global, N);
  std::vector<int> counts(n_ranks());
  int              n_int = static_cast<int>(P.size());
  MPI_Allgather(&n_int, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(n_ranks() + 1, 0);
  for (int r = 0; r < n_ranks(); ++r)
    offsets[r + 1] = offsets[r] + counts[r];
  std::vector<std::uint64_t> all_ids(N);
  MPI_Allgatherv(P.id.data(), n_int, MPI_UINT64_T, all_ids.data(), counts.data(), offsets.data(),
                 MPI_UINT64_T, MPI_COMM_WORLD);
  std::sort(all_ids.begin(), all_ids.end());
  for (std::size_t i = 0; i < N; ++i)
    ASSERT_EQ(all_ids[i], i);

  // the fields travelled with their particle
  for (std::size_t i = 0; i < P.size(); ++i)
    ASSERT_EQ(P.rho[i], 1000.0);

  // each particle is inside its rank's box (the system keeps a particle that
  // is, and asks owner() for one that is not); owner() says the same but for
  // a particle exactly on an RCB cut (the cut passes through a particle
  // coordinate), which may be assigned to either side: then it must at
  // least touch this rank's box.
  // (collectives follow: count failures, don't return early)
  int wrong = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    {
      if (!near_box(dec, rank(), P.x[0][i], P.x[1][i], 0.0))
        {
          if (wrong < 3)
            std::printf("rank %d owns (%.17g, %.17g) outside its box\n", rank(), P.x[0][i],
                        P.x[1][i]);
          ++wrong;
        }
      else if (dec.owner({P.x[0][i], P.x[1][i], 0.0}) != rank() &&
               !near_box(dec, rank(), P.x[0][i], P.x[1][i], 1e-12))
        {
            std::printf("rank %d owns (%.17g, %.17g) but Point_Assign says %d\n", rank(), P.x[0][i],
                        P.x[1][i], dec.owner({P.x[0][i], P.x[1][i], 0.0}));
          ++wrong;
        }
    }
  EXPECT_EQ(wrong, 0);

  // weighted balance
  double w = 0;
  for (const float wi : weights(P))
    w += wi;
  const double imb = imbalance(w, MPI_COMM_WORLD);
  if (rank() == 0)
    std::printf("[ decomposition ] %d ranks: weight imbalance max/mean = %.4f\n", n_ranks(), imb);
  EXPECT_LT(imb, 1.1);
}

TEST(Decomposition, BoxesFindEveryRankThatNeedsAParticleAsAGhost)
{
  const std::size_t N = 6000;
  auto              P = dam_break_cloud(N);
  Decomposition     dec(MPI_COMM_WORLD, 2, 1.05);
  migrate(P, dec.partition(coordinates(P), weights(P), P.id), MPI_COMM_WORLD);
  const double h = 0.05; // halo width

  // Gather every particle with its owner to every rank (brute-force reference).
  int              n_int = static_cast<int>(P.size());
  std::vector<int> counts(n_ranks());
  MPI_Allgather(&n_int, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(n_ranks() + 1, 0);
  for (int r = 0; r < n_ranks(); ++r)
    offsets[r + 1] = offsets[r] + counts[r];
  std::vector<double> X(N), Z(N);
  MPI_Allgatherv(P.x[0].data(), n_int, MPI_DOUBLE, X.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  MPI_Allgatherv(P.x[1].data(), n_int, MPI_DOUBLE, Z.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  std::vector<int> owner(N);
  for (int r = 0; r < n_ranks(); ++r)
    for (int k = offsets[r]; k < offsets[r + 1]; ++k)
      owner[k] = r;

  // For my particles i: every rank that owns a particle within h of i must
  // have its box within h of i (the system sends i there as a ghost).
  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    {
      ASSERT_TRUE(near_box(dec, rank(), P.x[0][i], P.x[1][i], h));
      for (std::size_t j = 0; j < N; ++j)
        {
          const double dx = P.x[0][i] - X[j], dz = P.x[1][i] - Z[j];
          if (dx * dx + dz * dz < h * h && owner[j] != rank())
            {
              ASSERT_TRUE(near_box(dec, owner[j], P.x[0][i], P.x[1][i], h))
                << "rank " << owner[j] << " needs particle " << P.id[i] << " as a ghost";
              ++checked;
            }
        }
    }
  unsigned long long c = checked, total = 0;
  MPI_Allreduce(&c, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (n_ranks() > 1)
    EXPECT_GT(total, 100u); // particles near the cuts were actually checked
}
