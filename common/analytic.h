#pragma once
/**
 * @file analytic.h
 * Exact and semi-analytic solutions of the one-dimensional dam-break problem
 * used to verify the SPH and shallow-water solvers and to build the
 * validation plots.
 *
 * Geometry (docs/user_guide.md, Parameters): the dam (gate) is at x = 0, the reservoir of depth
 * d0 occupies x < 0, the channel x > 0 holds still water of depth h0 (0 for
 * a dry bed); horizontal bed; the dam is removed instantaneously at t = 0.
 * Units are SI; g is a parameter everywhere (default 9.81 m/s^2).
 *
 * Equation numbers "seed eq. (n)" refer to Nishiura et al., "Numerical
 * approach in the study of tsunami-like waves and comparison with
 * experimental data" (the project's seed paper). docs/analytic.md gives the
 * formulas, their derivation where it is ours, and the references.
 *
 * Everything here is plain C++17, header-light and allocation-free: safe to
 * call inside probes and tests, and fast (the Stoker states are solved once,
 * in the constructor).
 */

#include <limits>

namespace tsunamix
{
  namespace analytic
  {
    /// Gravitational acceleration used unless the caller gives another, m/s^2;
    /// also the default of SPH/Gravity (SphParameters::gravity), the one
    /// gravity every solver of a run reads (RunParameters::gravity()).
    constexpr double default_gravity = 9.81;

    /// Depth-averaged state of a 1D shallow-water flow.
    struct State
    {
      double h = 0.0; ///< water depth above the bed, m
      double u = 0.0; ///< depth-averaged velocity, m/s (0 where dry)

      /// Unit discharge q = h u, m^2/s.
      double discharge() const { return h * u; }
    };

    /// Shallow-water wave celerity sqrt(g h), m/s (c0 = sqrt(g d0) in the seed paper).
    double wave_celerity(double depth, double g = default_gravity);

    /**
     * Equivalent impoundment depth of a vertical-release experiment from the
     * initial discharge, seed eq. (8):  d0 = (9/4) (Q0^2 / (g W^2))^(1/3).
     * @param discharge    Q0, m^3/s (>= 0)
     * @param channel_width W, m (> 0)
     * @throws std::invalid_argument for Q0 < 0 or W <= 0
     */
    double impoundment_depth_from_discharge(double discharge,
                                            double channel_width,
                                            double g = default_gravity);

    /**
     * Bore celerity from the plateau depth behind it, seed eq. (11)
     * (Bélanger's momentum balance across a moving hydraulic jump):
     *   U / sqrt(g h0) = sqrt( ((2 h2/h0 + 1)^2 - 1) / 8 ).
     * @param plateau_depth     h2, m (>= h0)
     * @param still_water_depth h0, m (> 0)
     * @throws std::invalid_argument for h0 <= 0 or h2 < h0
     */
    double bore_celerity_from_plateau(double plateau_depth,
                                      double still_water_depth,
                                      double g = default_gravity);

    /**
     * Montes (1998) fit of the Stoker bore celerity, as given by Chanson
     * (2004), seed eq. (12), r = h0/d0:
     *   U / sqrt(g h0) = (0.63545 + 0.3286 r^0.65167) / (0.00251 + r^0.65167).
     * Within 0.4 % of Stoker for the seed's wet-bed cases; it diverges as
     * h0 -> 0 (U ~ 253 sqrt(g h0)), so it is not a dry-bed formula.
     * @throws std::invalid_argument unless 0 < h0 < d0
     */
    double montes_bore_celerity(double impoundment_depth,
                                double still_water_depth,
                                double g = default_gravity);

    /**
     * Ritter (1892) ideal dry-bed dam break, seed eq. (9):
     *   h = d0                              x <= -c0 t
     *   h = (2 c0 - x/t)^2 / (9 g)          -c0 t < x < 2 c0 t   (h/d0 = (2 - x/(t c0))^2 / 9)
     *   u = (2/3) (c0 + x/t)                same range
     *   h = 0                               x >= 2 c0 t
     * A stateless value type: construct with d0 (and g), evaluate anywhere.
     */
    class Ritter
    {
    public:
      /// @throws std::invalid_argument for d0 <= 0 or g <= 0
      explicit Ritter(double impoundment_depth, double g = default_gravity);

      /// h and u at (x, t); for t <= 0 the initial state (d0 for x < 0, dry for x >= 0).
      State state(double x, double t) const;
      double depth(double x, double t) const { return state(x, t).h; }
      double velocity(double x, double t) const { return state(x, t).u; }

      double impoundment_depth() const { return d0; }
      double gravity() const { return g; }
      /// c0 = sqrt(g d0), m/s: speed of the negative (upstream) wave.
      double c0() const { return c0_; }
      /// 2 c0, m/s: celerity of the ideal (frictionless) dry-bed front.
      double front_celerity() const { return 2.0 * c0_; }
      /// Front position 2 c0 t, m.
      double front_position(double t) const { return 2.0 * c0_ * t; }
      /// Head of the rarefaction (negative wave), -c0 t, m.
      double negative_wave_position(double t) const { return -c0_ * t; }
      /// Depth at the dam site for t > 0: 4 d0 / 9 (critical flow).
      double dam_depth() const { return 4.0 * d0 / 9.0; }
      /// Unit discharge at the dam site for t > 0: (8/27) d0 c0, m^2/s.
      double dam_discharge() const { return 8.0 / 27.0 * d0 * c0_; }

      /**
       * Arrival time at x, s. x > 0: the ideal front, x / (2 c0), or, with
       * depth_threshold > 0, the first time h(x, t) > depth_threshold (the
       * seed's gauge definition), x / (2 c0 - 3 sqrt(g threshold));
       * +infinity when the threshold is never exceeded at x (threshold >=
       * 4 d0/9). x < 0: the negative wave, -x / c0 (threshold ignored).
       * x = 0: 0.
       */
      double arrival_time(double x, double depth_threshold = 0.0) const;

    private:
      double d0;
      double g;
      double c0_;
    };

    /**
     * Stoker (1957) ideal wet-bed dam break (h0 > 0), seed eq. (11) and the
     * relations of docs/analytic.md §8:
     *   U^2 = g h2 (h2 + h0) / (2 h0)      (Bélanger, = seed eq. 11)
     *   u2  = U (1 - h0/h2)                 (mass across the bore)
     *   u2 + 2 sqrt(g h2) = 2 sqrt(g d0)    (Riemann invariant through the fan)
     * Profile: reservoir d0 for x <= -c0 t, Ritter fan up to the fan tail
     * x = (u2 - c2) t (c2 = sqrt(g h2)), plateau (h2, u2) up to the bore at
     * x = U t, still water h0 beyond.
     *
     * h0 = 0 is accepted and gives Ritter exactly (h2 = 0, u2 = U = 2 c0);
     * as h0 -> 0 the solution tends to Ritter continuously.
     * The states are solved once in the constructor by bisection on
     * c2/c0 (the residual is strictly monotone, so the root is unique and
     * bracketed), to full double precision.
     */
    class Stoker
    {
    public:
      /**
       * @param impoundment_depth d0, m (> 0)
       * @param still_water_depth h0, m (0 <= h0 < d0)
       * @throws std::invalid_argument for d0 <= 0, h0 < 0, h0 >= d0 (no
       *         dam break towards x > 0; the mirrored problem is not handled) or g <= 0
       */
      Stoker(double impoundment_depth, double still_water_depth, double g = default_gravity);

      State state(double x, double t) const;
      double depth(double x, double t) const { return state(x, t).h; }
      double velocity(double x, double t) const { return state(x, t).u; }

      double impoundment_depth() const { return d0; }
      double still_water_depth() const { return h0; }
      double gravity() const { return g; }
      double c0() const { return c0_; }
      /// h2, m: plateau depth between the fan and the bore (0 for a dry bed).
      double plateau_depth() const { return h2; }
      /// u2, m/s: plateau velocity.
      double plateau_velocity() const { return u2; }
      /// U, m/s: bore celerity (2 c0 for a dry bed).
      double bore_celerity() const { return U; }
      /// True when the dam section is in the fan (u2 >= c2): h(0) = 4 d0/9, h0/d0 < 0.1383.
      bool critical_at_dam() const { return u2 >= c2; }

      /// -c0 t: head of the rarefaction fan (negative wave), m.
      double negative_wave_position(double t) const { return -c0_ * t; }
      /// (u2 - c2) t: tail of the fan, start of the plateau, m.
      double fan_tail_position(double t) const { return (u2 - c2) * t; }
      /// U t: bore (front), m.
      double bore_position(double t) const { return U * t; }

      /**
       * Arrival time at x, s. x > 0: the bore, x / U, or, with
       * depth_threshold > 0, the first time h(x, t) > h0 + depth_threshold
       * (the seed's gauge definition): x / U when the bore height h2 - h0
       * exceeds the threshold, else when the fan depth does
       * (x / (2 c0 - 3 sqrt(g (h0 + threshold))), +infinity if never).
       * x < 0: the negative wave, -x / c0. x = 0: 0.
       */
      double arrival_time(double x, double depth_threshold = 0.0) const;

    private:
      double d0;
      double h0;
      double g;
      double c0_;
      double h2;
      double c2;
      double u2;
      double U;
    };

    /**
     * Arrival time at x > 0 of the ideal front: Ritter x / (2 c0) for h0 = 0,
     * Stoker bore x / U for h0 > 0; for x < 0 the negative wave, -x / c0.
     * See Stoker::arrival_time for depth_threshold.
     */
    double arrival_time(double x,
                        double impoundment_depth,
                        double still_water_depth,
                        double depth_threshold = 0.0,
                        double g = default_gravity);

    /**
     * Dry-bed dam-break wave with bed friction: the Whitham (1955) /
     * Chanson (2005, 2006, 2009) method. Darcy–Weisbach friction acts only in
     * the wave-tip region, where the flow moves as a block at the front
     * celerity U and the depth follows the quasi-steady friction balance
     *   h = sqrt( (f/4) (U^2/g) (x_s - x) ),
     * behind the tip the flow is Ritter's ideal fan. With u = U/c0 and
     * T = t sqrt(g/d0), mass conservation of the tip (it holds the volume the
     * ideal solution has beyond x1) gives Chanson's cubic
     *   u^3 - 8 (3/4 - 3 f T / 8) u^2 + 12 u - 8 = 0   <=>   (2 - u)^3 = 3 f T u^2,
     * whose root in (0, 2] is unique. The tip starts where the fan velocity
     * equals U, x1 = (3/2 U - c0) t, at depth d1 = d0 (1 - u/2)^2, and its
     * length follows from the momentum balance (pressure g d1^2/2 against
     * friction f U^2 L / 8):
     *   x_s = x1 + 4 d0 (1 - u/2)^4 / (f u^2).
     * f = 0 gives Ritter (U = 2 c0, x_s = 2 c0 t). See docs/analytic.md.
     */
    class ChansonFrictionFront
    {
    public:
      /**
       * @param impoundment_depth d0, m (> 0)
       * @param darcy_friction_factor f (>= 0); the seed's flume has f ~ 0.02
       * @throws std::invalid_argument for d0 <= 0, f < 0 or g <= 0
       */
      ChansonFrictionFront(double impoundment_depth,
                           double darcy_friction_factor,
                           double g = default_gravity);

      double impoundment_depth() const { return d0; }
      double friction_factor() const { return f; }
      double gravity() const { return g; }
      double c0() const { return c0_; }

      /// Front celerity U(t), m/s (Chanson's cubic); 2 c0 at t = 0, decreasing.
      double celerity(double t) const;
      /// Front (tip) position x_s(t), m.
      double front_position(double t) const;
      /// Kinematic front speed d x_s / dt, m/s (differs slightly from U: the model is approximate).
      double front_speed(double t) const;
      /// Start of the friction-dominated tip region x1(t) = (3/2 U - c0) t, m.
      double tip_start_position(double t) const;
      /// h and u at (x, t): reservoir, Ritter fan, tip (h as above, u = U), dry.
      State state(double x, double t) const;
      double depth(double x, double t) const { return state(x, t).h; }

      /**
       * Arrival time at x > 0, s (0 for x <= 0): when the front x_s reaches
       * x, or, with depth_threshold > 0, the first time h(x, t) exceeds it
       * (found by bisection after the front has passed; +infinity if the
       * depth never gets there).
       */
      double arrival_time(double x, double depth_threshold = 0.0) const;

      /**
       * Dimensionless celerity u = U / c0 for T = t sqrt(g/d0) and f: the
       * root in (0, 2] of (2 - u)^3 = 3 f T u^2.
       */
      static double dimensionless_celerity(double dimensionless_time, double f);

    private:
      double d0;
      double f;
      double g;
      double c0_;
      /// Front position x_s, m, at time t given u = U/c0 on the cubic's root curve.
      double front_position_of_celerity(double u, double t) const;
    };

  } // namespace analytic
} // namespace tsunamix
