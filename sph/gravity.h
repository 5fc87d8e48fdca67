#pragma once
/**
 * @file gravity.h
 * Gravity in the bed's frame. A bed of slope S = tan(theta) is modelled by
 * tilting gravity instead of the bed: x runs along the bed, the last
 * coordinate normal to it, and the gravity vector is
 * g (sin theta, -cos theta) (docs/theory.md, "Sloped bed"). S = 0 is the
 * horizontal bed of the dam-break cases, bitwise the same as before.
 */
#include <cmath>

#include "common/run_parameters.h"

namespace tsunamix::sph
{
  struct GravityComponents
  {
    double along;  ///< g sin theta, m/s^2, +x (down the slope)
    double normal; ///< g cos theta, m/s^2, towards the bed (-z)
  };

  inline GravityComponents gravity_components(const SphParameters &p)
  {
    if (p.bed_slope == 0.0)
      return {0.0, p.gravity}; // exactly the untilted gravity
    const double theta = std::atan(p.bed_slope);
    return {p.gravity * std::sin(theta), p.gravity * std::cos(theta)};
  }
} // namespace tsunamix::sph
