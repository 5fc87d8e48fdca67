// Unit tests of the SPH building blocks: Wendland kernel (eqs. 1-2), Tait EOS
// (eq. 5) and the Smagorinsky eddy viscosity (eq. 6) on a linear shear field.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/eos.h"
#include "sph/kernel.h"
#include "sph/sph_system.h"

using namespace tsunamix;
using namespace tsunamix::sph;

namespace
{
  template <int dim>
  double lattice_sum(const double ratio, const Vec<dim> &offset)
  {
    const double              dx = 1.0;
    const WendlandKernel<dim> W(ratio * dx);
    const int                 n = static_cast<int>(std::ceil(2 * ratio)) + 1;
    double                    s = 0;
    if constexpr (dim == 2)
      for (int i = -n; i <= n; ++i)
        for (int k = -n; k <= n; ++k)
          s += W.value(std::hypot(i * dx - offset[0], k * dx - offset[1])) * dx * dx;
    else
      for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
          for (int k = -n; k <= n; ++k)
            s += W.value(std::sqrt(std::pow(i - offset[0], 2) + std::pow(j - offset[1], 2) +
                                   std::pow(k - offset[2], 2))) *
                 dx * dx * dx;
    return s;
  }
} // namespace

TEST(Kernel, NormalisedOnLattice2D)
{
  // Pointwise the lattice sum at l = 2.1 dx is 1 + 1.04e-3 at a lattice
  // point (measured; a property of the discretisation, not of the kernel),
  // so the pointwise bound is 1.5e-3. Averaged over the offset, the lattice
  // sum is exactly the integral, so that must be 1 to round-off.
  EXPECT_NEAR(lattice_sum<2>(2.1, {0, 0}), 1.0, 1.5e-3);
  EXPECT_NEAR(lattice_sum<2>(2.1, {0.37, 0.81}), 1.0, 1.5e-3);
  EXPECT_NEAR(lattice_sum<2>(2.1, {0.5, 0.5}), 1.0, 1.5e-3);
  double    mean = 0;
  const int m    = 40;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      mean += lattice_sum<2>(2.1, {(a + 0.5) / m, (b + 0.5) / m});
  EXPECT_NEAR(mean / (m * m), 1.0, 1e-6);
}

TEST(Kernel, NormalisedOnLattice3D)
{
  EXPECT_NEAR(lattice_sum<3>(2.1, {0, 0, 0}), 1.0, 1e-3);
  EXPECT_NEAR(lattice_sum<3>(2.1, {0.3, 0.6, 0.1}), 1.0, 1e-3);
  double    mean = 0;
  const int m    = 12;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      for (int c = 0; c < m; ++c)
        mean += lattice_sum<3>(2.1, {(a + 0.5) / m, (b + 0.5) / m, (c + 0.5) / m});
  EXPECT_NEAR(mean / (m * m * m), 1.0, 1e-5);
}

TEST(Kernel, IntegralByQuadrature)
{
  // Radial integral: 2 pi int W r dr = 1 (2D), 4 pi int W r^2 dr = 1 (3D).
  const WendlandKernel<2> W2(0.7);
  const WendlandKernel<3> W3(0.7);
  double                  s2 = 0, s3 = 0;
  const int               n  = 20000;
  const double            h  = 2 * 0.7 / n;
  for (int i = 0; i < n; ++i)
    {
      const double r = (i + 0.5) * h;
      s2 += 2 * M_PI * r * W2.value(r) * h;
      s3 += 4 * M_PI * r * r * W3.value(r) * h;
    }
  EXPECT_NEAR(s2, 1.0, 1e-8);
  EXPECT_NEAR(s3, 1.0, 1e-8);
}

TEST(Kernel, GradientMatchesFiniteDifferences)
{
  const WendlandKernel<2> W(0.021);
  const WendlandKernel<3> W3(0.021);
  for (double r = 0.001; r < 0.042; r += 0.0017)
    {
      const double e  = 1e-7;
      const double fd = (W.value(r + e) - W.value(r - e)) / (2 * e);
      // grad W = F r_vec  =>  dW/dr = F r
      EXPECT_NEAR(W.gradient_factor(r) * r, fd, 1e-6 * std::abs(fd) + 1e-6) << "r = " << r;
      const double fd3 = (W3.value(r + e) - W3.value(r - e)) / (2 * e);
      EXPECT_NEAR(W3.gradient_factor(r) * r, fd3, 1e-6 * std::abs(fd3) + 1e-4) << "r = " << r;
    }
  EXPECT_NEAR(W.value(0.042), 0.0, 1e-30);
  EXPECT_EQ(W.value(0.043), 0.0);
  EXPECT_EQ(W.gradient_factor(0.05), 0.0);
  EXPECT_LE(W.gradient_factor(0.01), 0.0);
}

TEST(EOS, RoundTripAndReference)
{
  const TaitEOS eos(1000.0, 125.0, 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  for (double p : {-1e4, 0.0, 1.0, 3924.0, 1e5, 2e6})
    EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * std::max(1.0, std::abs(p)));
  for (double rho : {990.0, 1000.0, 1003.2, 1050.0})
    EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10 * rho);
  // Linearised: dP/drho at rho0 is c0^2.
  EXPECT_NEAR((eos.pressure(1000.001) - eos.pressure(999.999)) / 0.002, 125.0 * 125.0, 1e-2);
  const TaitEOS eos5(1000.0, 20.0, 5.0); // non-integer-7 path uses pow
  EXPECT_NEAR(eos5.pressure(eos5.density(777.0)), 777.0, 1e-8);
}

TEST(Smagorinsky, LinearShearGivesCsDeltaSquaredS)
{
  // A 2D block of fluid at rest density with u = gamma z: |S| = gamma.
  SphParameters prm;
  prm.particle_spacing = 0.01;
  prm.speed_of_sound   = 20;
  const double    dx = prm.particle_spacing, gamma = 3.0;
  ParticleSet<2>  P;
  const int       n = 40;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      P.add({(i + 0.5) * dx, (k + 0.5) * dx}, 1000.0, 1000.0 * dx * dx, fluid);
  for (std::size_t i = 0; i < P.size(); ++i)
    P.v[0][i] = gamma * P.x[1][i];
  SphSystem<2> system(prm, dx);
  system.initialise(P);
  const auto  &Q     = system.particles();
  const double l     = prm.smoothing_length_ratio * dx;
  const double exact = std::pow(prm.smagorinsky_constant * l, 2) * gamma;
  int          checked = 0;
  for (std::size_t i = 0; i < Q.size(); ++i)
    {
      const double x = Q.x[0][i], z = Q.x[1][i];
      if (x < 2.5 * l || x > n * dx - 2.5 * l || z < 2.5 * l || z > n * dx - 2.5 * l)
        continue;
      EXPECT_NEAR(Q.nu_les[i], exact, 0.01 * exact);
      ++checked;
    }
  EXPECT_GT(checked, 300);

  // 3D: u = gamma z as well.
  ParticleSet<3> P3;
  const int      m = 16;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k)
        P3.add({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx}, 1000.0, 1000.0 * dx * dx * dx,
               fluid);
  for (std::size_t i = 0; i < P3.size(); ++i)
    P3.v[0][i] = gamma * P3.x[2][i];
  SphSystem<3> s3(prm, dx);
  s3.initialise(P3);
  checked = 0;
  for (std::size_t i = 0; i < s3.particles().size(); ++i)
    {
      const auto &R = s3.particles();
      bool        inside = true;
      for (int d = 0; d < 3; ++d)
        inside &= R.x[d][i] > 2.5 * l && R.x[d][i] < m * dx - 2.5 * l;
      if (!inside)
        continue;
      EXPECT_NEAR(R.nu_les[i], exact, 0.01 * exact);
      ++checked;
    }
  EXPECT_GT(checked, 10);
}
