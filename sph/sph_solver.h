#pragma once
/**
 * @file sph_solver.h
 * The SPH solver behind the common Solver face: dam-break set-up, the SPH
 * system, probes (gauge depth, front, velocity profiles), field output and
 * checkpoints. The factory is the only thing the driver needs.
 */
#include <memory>

#include "common/run_parameters.h"
#include "common/solver.h"

namespace tsunamix::sph
{
  std::unique_ptr<Solver> make_solver(const RunParameters &prm);

  /**
   * Depth probe (documented in docs/theory.md, "Probes"): the free surface
   * above (x, y) is the highest z where the kernel-interpolated colour
   * function C(z) = sum_j V_j W(|r - r_j|), summed over fluid and wall
   * particles, reaches 1/2; found by scanning down from above the highest
   * nearby particle in steps of dx/8 and interpolating linearly. On a
   * lattice of n layers this gives n dx, the lattice's own depth.
   */
} // namespace tsunamix::sph
