#pragma once
/**
 * @file hyperbolic_module.h
 * The explicit update of the shallow-water system on a Graph (docs/swe.md §2):
 * one forward-Euler step = low-order invariant-domain-preserving update with
 * graph viscosity d_ij on hydrostatically reconstructed states, high-order
 * well-balanced Galerkin update with smoothness-weighted viscosity, and the
 * convex (FCT-form) limiter on the depth that blends them; then friction,
 * the wet/dry cutoff and the boundary conditions. Three such steps make the
 * SSP Runge-Kutta(3,3) step of Shu & Osher.
 *
 * No deal.II here: plain loops over structure-of-arrays data, MPI only
 * through GhostExchange and one MPI_Allreduce per stage (the time-step
 * bound), so the hot loop is compiled at -O3 with vectorisation.
 */
#include <functional>
#include <limits>
#include <vector>

#include "swe/graph.h"

namespace tsunamix::swe
{
  /// Mass that crossed the boundary, m^dim (1D: m^2), positive out: one
  /// entry per Graph::boundary node, combined by the Runge-Kutta weights
  /// like the state, and summed exactly (order-independent) when asked, so
  /// the ledger does not depend on the number of ranks.
  struct Ledger
  {
    std::vector<double> flux;
  };

  /// Exterior state of a "state" boundary (docs/swe.md §3): depth and velocity.
  template <int dim>
  struct ExteriorState
  {
    double   h = 0.0;
    Vec<dim> v{};
  };

  /// Conserved state on the relevant (owned + ghost) DoFs.
  template <int dim>
  struct StateVectors
  {
    std::vector<double> h;      ///< depth, m
    std::vector<double> q[dim]; ///< discharge h v, m^2/s
    Ledger              ledger;

    void resize(unsigned n, std::size_t n_boundary)
    {
      ledger.flux.assign(n_boundary, 0.0);
      h.assign(n, 0.0);
      for (int d = 0; d < dim; ++d)
        q[d].assign(n, 0.0);
    }
  };

  template <int dim>
  class HyperbolicModule
  {
  public:
    struct Settings
    {
      double cfl_number       = 0.5;  ///< tau = cfl * tau_max (tau_max: low-order IDP bound)
      double dry_depth        = 1e-6; ///< wet/dry cutoff h_eps, m
      double friction_factor  = 0.0;  ///< Darcy-Weisbach f
      bool   second_order     = true;
      double smoothness_power = 1.0;  ///< p in alpha_i = (|sum (eta_j-eta_i)| / sum |eta_j-eta_i|)^p
      /// g, m/s^2: the run's (RunParameters::gravity()); no default, so that
      /// no second value of it exists (NaN shows a caller that forgot it)
      double gravity = std::numeric_limits<double>::quiet_NaN();
    };

    /// Prescribed boundary data (docs/swe.md §3).
    struct BoundaryData
    {
      std::function<double(double)> inflow_discharge; ///< Q(t), m^3/s (1D: m^2/s)
      double                        inflow_width = 1.0; ///< sum |N_i| over inflow nodes (global), m
      /// Exterior state of the "state" boundaries: per boundary id, a
      /// function of time and position, evaluated at the start of every
      /// Runge-Kutta stage. Only its incoming characteristic enters the
      /// numerical flux (exterior_state()).
      std::function<ExteriorState<dim>(int boundary_id, double t, const Vec<dim> &x)> exterior;
    };

    /**
     * The state outside a "state" boundary node with outward unit normal
     * @p n, interior state (h_i, v_i) and data @p data: supercritical inflow
     * takes the data, supercritical outflow the interior; subcritical flow
     * takes the outgoing Riemann invariant v.n + 2 sqrt(g h) from the
     * interior and the incoming v.n - 2 sqrt(g h) from the data, the
     * tangential velocity from upstream (docs/swe.md §3).
     */
    ExteriorState<dim> exterior_state(double h_i, const Vec<dim> &v_i,
                                      const ExteriorState<dim> &data, const Vec<dim> &n,
                                      double h_eps) const;

    HyperbolicModule(const Graph<dim> &graph, const Settings &settings);

    BoundaryData &boundary_data() { return boundary_data_; }

    /// Largest stable forward-Euler step tau_max for @p U at time @p t (global,
    /// collective; the exterior states are evaluated at @p t). Caches d_ij.
    double tau_max(const StateVectors<dim> &U, double t);

    /**
     * One SSPRK(3,3) step of size @p tau from time @p t (collective).
     * Returns false, with @p U untouched, when a stage violates the
     * invariant-domain bound tau <= tau_max(stage) (the caller then halves).
     */
    bool step(StateVectors<dim> &U, double t, double tau);

    /// Enforce the boundary conditions at time @p t on the owned DoFs and refresh ghosts.
    void apply_boundary_conditions(StateVectors<dim> &U, double t);

    /// Refresh the ghost entries of @p U.
    void update_ghosts(StateVectors<dim> &U);

    /// Invalidate the d_ij cache (after the state was changed from outside).
    void invalidate_cache() { cache_valid = false; }

    unsigned long long n_stages() const { return n_stages_; }

  private:
    /// Pass A: d_ij, smoothness alpha_i, local tau_max; returns global tau_max.
    double compute_viscosity(const StateVectors<dim> &U);

    /// One limited forward-Euler step U -> V (owned part of V); returns false if tau > tau_max.
    bool euler_step(const StateVectors<dim> &U, StateVectors<dim> &V, double tau,
                    bool reuse_viscosity, double t_stage);
    /// euler_step's parts after pass B: the boundary terms into h_low, q_low
    /// and V's ledger; the limiter factors r_plus, r_minus (second order); pass C,
    /// the limited update into V with friction and the wet/dry cutoff.
    void add_boundary_terms(const StateVectors<dim> &U, StateVectors<dim> &V, double tau);
    void compute_limiter();
    void limited_update(const StateVectors<dim> &U, StateVectors<dim> &V, double tau);

    /// The exterior state of boundary node @p k (kind state) against depth
    /// @p h_i and the cached velocity there, and the wave-speed bound between them.
    struct Exterior
    {
      ExteriorState<dim> state;
      double             lambda = 0;
    };
    Exterior exterior_at(std::size_t k, double h_i) const;

    /// Exterior state of every "state" node at time @p t (into exterior_h, exterior_v).
    void evaluate_exterior(double t);

    const Graph<dim> &graph;
    Settings          settings;
    BoundaryData      boundary_data_;

    std::vector<double> d;     ///< d_ij per entry
    std::vector<unsigned> transpose; ///< entry of (j, i) for owned j, else ~0u
    std::vector<double> h_inverse, velocity[dim]; ///< regularised 1/h and v, relevant
    std::vector<double> alpha; ///< smoothness indicator, relevant
    std::vector<double> p_h, p_q[dim]; ///< limiter increments per entry
    std::vector<double> r_plus, r_minus; ///< Zalesak ratios, relevant
    std::vector<double> h_low, q_low[dim]; ///< low-order update, owned
    std::vector<double> bound_min, bound_max, sum_pos, sum_neg; ///< limiter data, owned
    double              tau_max_cached = 0.0;
    bool                cache_valid    = false;
    bool                local_failure  = false;
    const StateVectors<dim> *cache_state = nullptr;

    StateVectors<dim> stage_1, stage_2, stage_e;
    std::vector<double> sum_d_node; ///< sum_j d_ij (+ boundary lambda |N|), owned
    std::vector<double> exterior_h, exterior_v[dim]; ///< per boundary node (state kind)
    unsigned long long n_stages_ = 0;
  };
} // namespace tsunamix::swe
