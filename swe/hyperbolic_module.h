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
#include <vector>

#include "swe/graph.h"

namespace tsunamix::swe
{
  /// Mass that crossed the boundary (local to this rank until reduced), m^dim.
  struct Ledger
  {
    double outflow = 0.0; ///< through outflow (and wall) boundaries, positive out
    double inflow  = 0.0; ///< through inflow / prescribed-state boundaries, positive in
  };

  /// Conserved state on the relevant (owned + ghost) DoFs.
  template <int dim>
  struct StateVectors
  {
    std::vector<double> h;      ///< depth, m
    std::vector<double> q[dim]; ///< discharge h v, m^2/s
    Ledger              ledger;

    void resize(unsigned n)
    {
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
    };

    /// Prescribed boundary data (docs/swe.md §3).
    struct BoundaryData
    {
      std::function<double(double)> inflow_discharge; ///< Q(t), m^3/s (1D: m^2/s)
      double                        inflow_width = 1.0; ///< sum |N_i| over inflow nodes (global), m
      double                        state_depth  = 0.0; ///< prescribed-state boundary h, m
      Vec<dim>                      state_velocity{};   ///< prescribed-state boundary v, m/s
    };

    HyperbolicModule(const Graph<dim> &graph, const Settings &settings);

    BoundaryData &boundary_data() { return boundary_data_; }

    /// Largest stable forward-Euler step tau_max for @p U (global, collective). Caches d_ij.
    double tau_max(const StateVectors<dim> &U);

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
                    bool reuse_viscosity);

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
    unsigned long long n_stages_ = 0;
  };
} // namespace tsunamix::swe
