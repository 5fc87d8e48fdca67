/// @file analytic.cc  Exact dam-break solutions (see analytic.h and docs/analytic.md).
#include "common/analytic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tsunamix
{
  namespace analytic
  {
    namespace
    {
      constexpr double infinity = std::numeric_limits<double>::infinity();

      void require(const bool condition, const std::string &what)
      {
        if (!condition)
          throw std::invalid_argument("tsunamix::analytic: " + what);
      }

      void require_gravity(const double g)
      {
        require(std::isfinite(g) && g > 0.0, "gravity must be > 0, got " + std::to_string(g));
      }

      void require_depth(const double d0)
      {
        require(std::isfinite(d0) && d0 > 0.0,
                "impoundment depth d0 must be > 0 m, got " + std::to_string(d0));
      }

      /// Root of a function that is > 0 at lo and < 0 at hi (strictly decreasing),
      /// by bisection to the resolution of double. Robust and, at ~60
      /// iterations, cheap enough for constructors and per-sample calls.
      template <typename Function>
      double bisect_decreasing(const Function &F, double lo, double hi)
      {
        for (int i = 0; i < 200; ++i)
          {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi)
              break;
            if (F(mid) > 0.0)
              lo = mid;
            else
              hi = mid;
          }
        return 0.5 * (lo + hi);
      }

      /// The ideal (Ritter) state at x, t > 0 from a reservoir of celerity c0;
      /// valid for -c0 t <= x <= 2 c0 t (seed eq. 9).
      State fan_state(const double x, const double t, const double c0, const double g)
      {
        const double xi = x / t;
        const double c  = (2.0 * c0 - xi) / 3.0; // local celerity sqrt(g h)
        return {c * c / g, 2.0 / 3.0 * (c0 + xi)};
      }
    } // namespace

    double wave_celerity(const double depth, const double g)
    {
      require_gravity(g);
      require(depth >= 0.0, "depth must be >= 0 m, got " + std::to_string(depth));
      return std::sqrt(g * depth);
    }

    double impoundment_depth_from_discharge(const double discharge,
                                            const double channel_width,
                                            const double g)
    {
      require_gravity(g);
      require(discharge >= 0.0, "discharge Q0 must be >= 0 m^3/s, got " + std::to_string(discharge));
      require(channel_width > 0.0,
              "channel width W must be > 0 m, got " + std::to_string(channel_width));
      // seed eq. (8): the critical depth of Q0/W is 4 d0 / 9 (Ritter, at the dam).
      return 9.0 / 4.0 * std::cbrt(discharge * discharge / (g * channel_width * channel_width));
    }

    double bore_celerity_from_plateau(const double plateau_depth,
                                      const double still_water_depth,
                                      const double g)
    {
      require_gravity(g);
      require(still_water_depth > 0.0,
              "still water depth h0 must be > 0 m for a bore, got " +
                std::to_string(still_water_depth));
      require(plateau_depth >= still_water_depth,
              "plateau depth h2 must be >= h0, got h2 = " + std::to_string(plateau_depth) +
                ", h0 = " + std::to_string(still_water_depth));
      // seed eq. (11)
      const double a = 2.0 * plateau_depth / still_water_depth + 1.0;
      return std::sqrt(g * still_water_depth) * std::sqrt((a * a - 1.0) / 8.0);
    }

    double montes_bore_celerity(const double impoundment_depth,
                                const double still_water_depth,
                                const double g)
    {
      require_gravity(g);
      require_depth(impoundment_depth);
      require(still_water_depth > 0.0 && still_water_depth < impoundment_depth,
              "Montes fit needs 0 < h0 < d0, got h0 = " + std::to_string(still_water_depth) +
                ", d0 = " + std::to_string(impoundment_depth));
      // seed eq. (12)
      const double r = std::pow(still_water_depth / impoundment_depth, 0.65167);
      return std::sqrt(g * still_water_depth) * (0.63545 + 0.3286 * r) / (0.00251 + r);
    }

    // ---------------------------------------------------------------- Ritter

    Ritter::Ritter(const double impoundment_depth, const double gravity)
      : d0(impoundment_depth)
      , g(gravity)
    {
      require_gravity(g);
      require_depth(d0);
      c0_ = std::sqrt(g * d0);
    }

    State Ritter::state(const double x, const double t) const
    {
      if (t <= 0.0)
        return x < 0.0 ? State{d0, 0.0} : State{0.0, 0.0};
      if (x <= -c0_ * t)
        return {d0, 0.0};
      if (x >= 2.0 * c0_ * t)
        return {0.0, 0.0};
      return fan_state(x, t, c0_, g);
    }

    double Ritter::arrival_time(const double x, const double depth_threshold) const
    {
      if (x < 0.0)
        return -x / c0_;
      if (x == 0.0)
        return 0.0;
      const double speed = 2.0 * c0_ - 3.0 * std::sqrt(g * std::max(depth_threshold, 0.0));
      return speed > 0.0 ? x / speed : infinity;
    }

    // ---------------------------------------------------------------- Stoker

    Stoker::Stoker(const double impoundment_depth, const double still_water_depth, const double gravity)
      : d0(impoundment_depth)
      , h0(still_water_depth)
      , g(gravity)
    {
      require_gravity(g);
      require_depth(d0);
      require(std::isfinite(h0) && h0 >= 0.0,
              "still water depth h0 must be >= 0 m, got " + std::to_string(h0));
      require(h0 < d0,
              "Stoker dam break needs h0 < d0 (water flowing towards x > 0), got h0 = " +
                std::to_string(h0) + " m, d0 = " + std::to_string(d0) + " m");
      c0_ = std::sqrt(g * d0);

      if (h0 == 0.0)
        {
          // Dry bed: the "plateau" shrinks to the Ritter front.
          h2 = 0.0;
          c2 = 0.0;
          u2 = 2.0 * c0_;
          U  = 2.0 * c0_;
          return;
        }

      // Unknown y = c2/c0 in (sqrt(r), 1), r = h0/d0. With the fan invariant
      // u2 = 2 (c0 - c2) and Bélanger U/c0 = y sqrt((y^2 + r) / (2 r)), the
      // residual u2 - U (1 - h0/h2), divided by c0, is
      //   F(y) = 2 (1 - y) - y sqrt((y^2 + r)/(2 r)) (1 - r/y^2),
      // strictly decreasing, F(sqrt r) = 2 (1 - sqrt r) > 0, F(1) < 0.
      const double r = h0 / d0;
      const auto   F = [r](const double y) {
        const double bore = y * std::sqrt((y * y + r) / (2.0 * r));
        return 2.0 * (1.0 - y) - bore * (1.0 - r / (y * y));
      };
      const double y = bisect_decreasing(F, std::sqrt(r), 1.0);
      c2             = y * c0_;
      h2             = y * y * d0;
      u2             = 2.0 * (c0_ - c2);
      U              = c0_ * y * std::sqrt((y * y + r) / (2.0 * r));
    }

    State Stoker::state(const double x, const double t) const
    {
      if (t <= 0.0)
        return x < 0.0 ? State{d0, 0.0} : State{h0, 0.0};
      if (x <= -c0_ * t)
        return {d0, 0.0};
      if (x >= U * t)
        return {h0, 0.0};
      if (x >= (u2 - c2) * t)
        return {h2, u2};
      return fan_state(x, t, c0_, g);
    }

    double Stoker::arrival_time(const double x, const double depth_threshold) const
    {
      if (x < 0.0)
        return -x / c0_;
      if (x == 0.0)
        return 0.0;
      const double threshold = std::max(depth_threshold, 0.0);
      if (h2 - h0 > threshold)
        return x / U;
      // The bore is too low to register: the depth exceeds h0 + threshold
      // only inside the fan, behind the plateau.
      const double speed = 2.0 * c0_ - 3.0 * std::sqrt(g * (h0 + threshold));
      return speed > 0.0 ? x / speed : infinity;
    }

    double arrival_time(const double x,
                        const double impoundment_depth,
                        const double still_water_depth,
                        const double depth_threshold,
                        const double g)
    {
      return Stoker(impoundment_depth, still_water_depth, g).arrival_time(x, depth_threshold);
    }

    // ---------------------------------------------------- Chanson, friction

    ChansonFrictionFront::ChansonFrictionFront(const double impoundment_depth,
                                               const double darcy_friction_factor,
                                               const double gravity)
      : d0(impoundment_depth)
      , f(darcy_friction_factor)
      , g(gravity)
    {
      require_gravity(g);
      require_depth(d0);
      require(std::isfinite(f) && f >= 0.0,
              "Darcy friction factor f must be >= 0, got " + std::to_string(f));
      c0_ = std::sqrt(g * d0);
    }

    double ChansonFrictionFront::dimensionless_celerity(const double T, const double f)
    {
      const double a = 3.0 * f * std::max(T, 0.0);
      if (a == 0.0)
        return 2.0;
      // (2 - u)^3 - a u^2 is 8 at u = 0, -4a at u = 2, strictly decreasing between.
      const auto G = [a](const double u) {
        const double w = 2.0 - u;
        return w * w * w - a * u * u;
      };
      return bisect_decreasing(G, 0.0, 2.0);
    }

    double ChansonFrictionFront::celerity(const double t) const
    {
      return c0_ * dimensionless_celerity(t * std::sqrt(g / d0), f);
    }

    double ChansonFrictionFront::front_position_of_celerity(const double u, const double t) const
    {
      // x_s = x1 + L = (3/2 u - 1) c0 t + 4 d0 (1 - u/2)^4 / (f u^2); with the
      // cubic, 4 d0 (1 - u/2)^4 / (f u^2) = (3/4)(2 - u) c0 t, hence
      // x_s = (1/2 + 3u/4) c0 t, free of the 0/0 as f -> 0.
      return (0.5 + 0.75 * u) * c0_ * t;
    }

    double ChansonFrictionFront::front_position(const double t) const
    {
      if (t <= 0.0)
        return 0.0;
      return front_position_of_celerity(celerity(t) / c0_, t);
    }

    double ChansonFrictionFront::front_speed(const double t) const
    {
      // d x_s/dt = c0 (3u^2 + 4u + 4) / (2 (u + 4)), from differentiating
      // x_s = (1/2 + 3u/4) c0 t along (2 - u)^3 = 3 f T u^2.
      const double u = celerity(t) / c0_;
      return c0_ * (3.0 * u * u + 4.0 * u + 4.0) / (2.0 * (u + 4.0));
    }

    double ChansonFrictionFront::tip_start_position(const double t) const
    {
      if (t <= 0.0)
        return 0.0;
      return (1.5 * celerity(t) - c0_) * t;
    }

    State ChansonFrictionFront::state(const double x, const double t) const
    {
      if (t <= 0.0)
        return x < 0.0 ? State{d0, 0.0} : State{0.0, 0.0};
      if (x <= -c0_ * t)
        return {d0, 0.0};
      const double U  = celerity(t);
      const double u  = U / c0_;
      const double xs = front_position_of_celerity(u, t);
      if (x >= xs)
        return {0.0, 0.0};
      const double x1 = (1.5 * U - c0_) * t;
      if (x < x1 || f == 0.0)
        return fan_state(x, t, c0_, g);
      // Tip region: quasi-steady friction balance, flow moving as a block at U.
      return {std::sqrt(0.25 * f * U * U / g * (xs - x)), U};
    }

    double ChansonFrictionFront::arrival_time(const double x, const double depth_threshold) const
    {
      if (x <= 0.0)
        return 0.0;
      if (depth_threshold > 0.0)
        {
          if (f == 0.0)
            return Ritter(d0, g).arrival_time(x, depth_threshold);
          // The depth at x is 0 when the front arrives and then rises; bracket
          // the crossing by doubling, then bisect.
          const double t_front = arrival_time(x);
          double       lo = t_front, hi = 2.0 * t_front;
          int          n_doublings = 0;
          while (depth(x, hi) <= depth_threshold)
            {
              lo = hi;
              hi *= 2.0;
              if (++n_doublings > 60)
                return infinity;
            }
          return bisect_decreasing([&](const double t) { return depth_threshold - depth(x, t); },
                                   lo, hi);
        }
      if (f == 0.0)
        return x / (2.0 * c0_);
      // Parametrise by u: T(u) = (2 - u)^3 / (3 f u^2), X(u) = (1/2 + 3u/4) T(u),
      // X decreasing from +inf (u -> 0) to 0 (u = 2).
      const double X      = x / d0;
      const auto   T_of_u = [this](const double u) {
        const double w = 2.0 - u;
        return w * w * w / (3.0 * f * u * u);
      };
      const auto residual = [&](const double u) { return (0.5 + 0.75 * u) * T_of_u(u) - X; };
      const double u      = bisect_decreasing(residual, 0.0, 2.0);
      return T_of_u(u) * std::sqrt(d0 / g);
    }

  } // namespace analytic
} // namespace tsunamix
