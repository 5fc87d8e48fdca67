// The explicit SWE update: low order + high order + limiter, SSPRK(3,3).
// docs/swe.md §2 gives every formula used below. Plain C++, hot loops at O3.
#pragma GCC optimize("O3", "no-math-errno")
#pragma GCC target("avx2")

#include "swe/hyperbolic_module.h"

#include <cmath>
#include <limits>

#include "common/errors.h"

namespace tsunamix::swe
{
  // ---------------------------------------------------------------- boundary kinds
  BoundaryKind parse_boundary_kind(const std::string &value, const std::string &parameter)
  {
    if (value == "wall")
      return BoundaryKind::wall;
    if (value == "outflow" || value == "open")
      return BoundaryKind::outflow;
    if (value == "inflow")
      return BoundaryKind::inflow;
    if (value == "state")
      return BoundaryKind::state;
    throw InputError("parameter " + parameter + " = '" + value +
                     "': unknown boundary type; allowed: wall | outflow (or open) | inflow | "
                     "state");
  }

  const char *to_string(const BoundaryKind kind)
  {
    switch (kind)
      {
        case BoundaryKind::wall:
          return "wall";
        case BoundaryKind::outflow:
          return "outflow";
        case BoundaryKind::inflow:
          return "inflow";
        case BoundaryKind::state:
          return "state";
      }
    return "?";
  }

  // ---------------------------------------------------------------- ghost exchange
  void GhostExchange::exchange(double *const *arrays, const unsigned n_arrays)
  {
    const unsigned n_send = send_ranks.size(), n_recv = recv_ranks.size();
    if (n_send + n_recv == 0)
      return;
    send_buffer.resize(n_send);
    recv_buffer.resize(n_recv);
    requests.resize(n_send + n_recv);
    for (unsigned r = 0; r < n_recv; ++r)
      {
        recv_buffer[r].resize(std::size_t(recv_count[r]) * n_arrays);
        MPI_Irecv(recv_buffer[r].data(), int(recv_buffer[r].size()), MPI_DOUBLE, recv_ranks[r],
                  77, comm, &requests[r]);
      }
    for (unsigned s = 0; s < n_send; ++s)
      {
        const auto &idx = send_indices[s];
        auto       &buf = send_buffer[s];
        buf.resize(idx.size() * n_arrays);
        std::size_t k = 0;
        for (unsigned a = 0; a < n_arrays; ++a)
          for (const unsigned i : idx)
            buf[k++] = arrays[a][i];
        MPI_Isend(buf.data(), int(buf.size()), MPI_DOUBLE, send_ranks[s], 77, comm,
                  &requests[n_recv + s]);
      }
    MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    for (unsigned r = 0; r < n_recv; ++r)
      {
        std::size_t k = 0;
        for (unsigned a = 0; a < n_arrays; ++a)
          for (unsigned i = 0; i < recv_count[r]; ++i)
            arrays[a][recv_begin[r] + i] = recv_buffer[r][k++];
      }
  }

  // ---------------------------------------------------------------- module
  template <int dim>
  HyperbolicModule<dim>::HyperbolicModule(const Graph<dim> &graph, const Settings &settings)
    : graph(graph)
    , settings(settings)
  {
    const std::size_t nnz = graph.column.size();
    d.assign(nnz, 0.0);
    transpose.assign(nnz, ~0u);
    for (unsigned i = 0; i < graph.n_owned; ++i)
      for (unsigned k = graph.row_start[i]; k < graph.row_start[i + 1]; ++k)
        {
          const unsigned j = graph.column[k];
          if (j < graph.n_owned)
            for (unsigned kt = graph.row_start[j]; kt < graph.row_start[j + 1]; ++kt)
              if (graph.column[kt] == i)
                transpose[k] = kt;
        }
    h_inverse.assign(graph.n_relevant, 0.0);
    for (int c = 0; c < dim; ++c)
      velocity[c].assign(graph.n_relevant, 0.0);
    p_h.assign(nnz, 0.0);
    for (int c = 0; c < dim; ++c)
      p_q[c].assign(nnz, 0.0);
    alpha.assign(graph.n_relevant, 0.0);
    r_plus.assign(graph.n_relevant, 1.0);
    r_minus.assign(graph.n_relevant, 1.0);
    h_low.assign(graph.n_owned, 0.0);
    bound_min.assign(graph.n_owned, 0.0);
    bound_max.assign(graph.n_owned, 0.0);
    sum_pos.assign(graph.n_owned, 0.0);
    sum_neg.assign(graph.n_owned, 0.0);
    for (int c = 0; c < dim; ++c)
      q_low[c].assign(graph.n_owned, 0.0);
    stage_1.resize(graph.n_relevant, graph.boundary.size());
    stage_2.resize(graph.n_relevant, graph.boundary.size());
    stage_e.resize(graph.n_relevant, graph.boundary.size());
    sum_d_node.assign(graph.n_owned, 0.0);
    exterior_h.assign(graph.boundary.size(), 0.0);
    for (int c = 0; c < dim; ++c)
      exterior_v[c].assign(graph.boundary.size(), 0.0);
  }


  template <int dim>
  ExteriorState<dim> HyperbolicModule<dim>::exterior_state(const double h_i, const Vec<dim> &v_i,
                                                           const ExteriorState<dim> &data,
                                                           const Vec<dim> &n,
                                                           const double h_eps) const
  {
    const double gravity = settings.gravity;
    const bool   wet_i = h_i > h_eps, wet_d = data.h > h_eps;
    const double un_i = dot(v_i, n), c_i = std::sqrt(gravity * std::max(h_i, 0.0));
    const double un_d = dot(data.v, n), c_d = std::sqrt(gravity * std::max(data.h, 0.0));
    ExteriorState<dim> e;
    if (!wet_i && !wet_d)
      return e; // dry on both sides: nothing crosses
    if (wet_d && un_d + c_d <= 0.0)
      return data; // supercritical inflow: both invariants enter
    if (wet_i && un_i - c_i >= 0.0)
      {
        e.h = h_i; // supercritical outflow: both invariants leave
        e.v = v_i;
        return e;
      }
    // subcritical: the outgoing invariant from inside, the incoming from the data
    const double R_out = wet_i ? un_i + 2.0 * c_i : un_d + 2.0 * c_d;
    const double R_in  = un_d - 2.0 * c_d;
    const double un_e  = 0.5 * (R_out + R_in);
    const double c_e   = std::max(0.0, 0.25 * (R_out - R_in));
    e.h                = c_e * c_e / gravity;
    const Vec<dim> &up = un_e < 0.0 ? data.v : v_i; // tangential velocity from upstream
    const double    ut = dot(up, n);
    for (int c = 0; c < dim; ++c)
      e.v[c] = un_e * n[c] + (up[c] - ut * n[c]);
    return e;
  }


  template <int dim>
  typename HyperbolicModule<dim>::Exterior
  HyperbolicModule<dim>::exterior_at(const std::size_t k, const double h_i) const
  {
    const auto    &b = graph.boundary[k];
    Vec<dim>       v_i;
    for (int c = 0; c < dim; ++c)
      v_i[c] = velocity[c][b.index];
    ExteriorState<dim> data;
    data.h = exterior_h[k];
    for (int c = 0; c < dim; ++c)
      data.v[c] = exterior_v[c][k];
    Exterior x;
    x.state  = exterior_state(h_i, v_i, data, b.normal, settings.dry_depth);
    x.lambda = max_wave_speed(h_i, dot(v_i, b.normal), x.state.h, dot(x.state.v, b.normal),
                              settings.dry_depth, settings.gravity);
    return x;
  }


  template <int dim>
  void HyperbolicModule<dim>::evaluate_exterior(const double t)
  {
    for (std::size_t k = 0; k < graph.boundary.size(); ++k)
      {
        const auto &b = graph.boundary[k];
        if (b.kind != BoundaryKind::state)
          continue;
        ExteriorState<dim> data;
        if (boundary_data_.exterior)
          {
            Vec<dim> x;
            for (int c = 0; c < dim; ++c)
              x[c] = graph.x[c][b.index];
            data = boundary_data_.exterior(b.boundary_id, t, x);
          }
        exterior_h[k] = data.h;
        for (int c = 0; c < dim; ++c)
          exterior_v[c][k] = data.v[c];
      }
  }


  template <int dim>
  void HyperbolicModule<dim>::update_ghosts(StateVectors<dim> &U)
  {
    double *arrays[1 + dim];
    arrays[0] = U.h.data();
    for (int c = 0; c < dim; ++c)
      arrays[1 + c] = U.q[c].data();
    const_cast<GhostExchange &>(graph.exchange).exchange(arrays, 1 + dim);
  }


  template <int dim>
  double HyperbolicModule<dim>::compute_viscosity(const StateVectors<dim> &U)
  {
    const double  h_eps   = settings.dry_depth;
    const double  gravity = settings.gravity;
    const double *h     = U.h.data();
    const double *z     = graph.z.data();
    // canonical pair orientation: by support point (x, then y), the same on
    // any partition, so d_ij does not depend on the number of ranks
    auto before = [this](unsigned i, unsigned j) {
      for (int c = 0; c < dim; ++c)
        if (graph.x[c][i] != graph.x[c][j])
          return graph.x[c][i] < graph.x[c][j];
      return false;
    };
    double        local_tau = std::numeric_limits<double>::max();

    // node pass: regularised inverse depth and velocity (used by passes A and B)
    for (unsigned i = 0; i < graph.n_relevant; ++i)
      h_inverse[i] = inverse_depth(h[i], h_eps);
    for (int c = 0; c < dim; ++c)
      {
        const double *q = U.q[c].data();
        double       *v = velocity[c].data();
        for (unsigned i = 0; i < graph.n_relevant; ++i)
          v[i] = q[i] * h_inverse[i];
      }

    for (unsigned i = 0; i < graph.n_owned; ++i)
      {
        const double h_i   = h[i];
        const double z_i   = z[i];
        const double eta_i = h_i + z_i;

        double sum_d = 0.0, num = 0.0, den = 0.0;
        for (unsigned k = graph.row_start[i]; k < graph.row_start[i + 1]; ++k)
          {
            const unsigned j   = graph.column[k];
            const double   h_j = h[j];
            const double   z_j = z[j];
            double         d_ij;
            if (j < i) // owned pair already done from row j (ghosts have j >= n_owned > i)
              d_ij = d[k];
            else
              {
                const double an   = graph.a_norm[k];
                double       un_i = 0.0, un_j = 0.0;
                for (int c = 0; c < dim; ++c)
                  {
                    const double n_c = graph.a[c][k] / an;
                    un_i += velocity[c][i] * n_c;
                    un_j += velocity[c][j] * n_c;
                  }
                const double hs_ij = star_depth(h_i, z_i, z_j);
                const double hs_ji = star_depth(h_j, z_j, z_i);
                // canonical orientation (the point first in (x, y) order on the
                // left) makes d_ij == d_ji bitwise on every rank: exact conservation.
                const double lambda = before(i, j) ?
                                        max_wave_speed(hs_ij, un_i, hs_ji, un_j, h_eps, gravity) :
                                        max_wave_speed(hs_ji, -un_j, hs_ij, -un_i, h_eps, gravity);
                d_ij = lambda * an;
                d[k] = d_ij;
                if (transpose[k] != ~0u)
                  d[transpose[k]] = d_ij;
              }
            sum_d += d_ij;
            const double deta = (h_j + z_j) - eta_i;
            num += deta;
            den += std::abs(deta);
          }
        sum_d_node[i] = sum_d;
        const double ratio = den > 0.0 ? std::abs(num) / den : 0.0;
        alpha[i] = settings.smoothness_power == 1.0 ? ratio :
                                                      std::pow(ratio, settings.smoothness_power);
      }

    // the exterior-state boundaries add their own viscosity lambda |N|
    for (std::size_t k = 0; k < graph.boundary.size(); ++k)
      {
        const auto &b = graph.boundary[k];
        if (b.kind != BoundaryKind::state)
          continue;
        const unsigned i = b.index;
        sum_d_node[i] += exterior_at(k, h[i]).lambda * std::sqrt(dot(b.N, b.N));
      }
    for (unsigned i = 0; i < graph.n_owned; ++i)
      if (sum_d_node[i] > 0.0)
        local_tau = std::min(local_tau, 0.5 * graph.mass[i] / sum_d_node[i]);

    double *arrays[1] = {alpha.data()};
    const_cast<GhostExchange &>(graph.exchange).exchange(arrays, 1);

    double global_tau = local_tau;
    MPI_Allreduce(&local_tau, &global_tau, 1, MPI_DOUBLE, MPI_MIN, graph.exchange.comm);
    return global_tau;
  }


  template <int dim>
  double HyperbolicModule<dim>::tau_max(const StateVectors<dim> &U, const double t)
  {
    evaluate_exterior(t);
    tau_max_cached = compute_viscosity(U);
    cache_valid    = true;
    cache_state    = &U;
    return tau_max_cached;
  }


  template <int dim>
  bool HyperbolicModule<dim>::euler_step(const StateVectors<dim> &U, StateVectors<dim> &V,
                                         const double tau, const bool reuse_viscosity,
                                         const double t_stage)
  {
    evaluate_exterior(t_stage); // the data may have changed since the last stage
    ++n_stages_;
    const double stage_tau_max =
      reuse_viscosity && cache_valid ? tau_max_cached : compute_viscosity(U);
    cache_valid = false;
    if (tau > stage_tau_max * (1.0 + 1e-12))
      return false;

    const double  gravity = settings.gravity;
    const double *h     = U.h.data();
    const double *z     = graph.z.data();
    const bool    high  = settings.second_order;

    // ---- pass B: low-order update, limiter increments, local bounds --------
    for (unsigned i = 0; i < graph.n_owned; ++i)
      {
        const double h_i    = h[i];
        const double z_i    = z[i];
        Vec<dim>     q_i, v_i;
        for (int c = 0; c < dim; ++c)
          {
            q_i[c] = U.q[c][i];
            v_i[c] = velocity[c][i];
          }
        const double alpha_i = alpha[i];
        const double factor  = tau * graph.mass_inverse[i];

        double   F_h = 0.0; // sum_j low-order pair fluxes
        Vec<dim> F_q{};
        double   h_min = std::numeric_limits<double>::max(), h_max = 0.0;
        double   p_pos = 0.0, p_neg = 0.0;

        for (unsigned k = graph.row_start[i]; k < graph.row_start[i + 1]; ++k)
          {
            const unsigned j      = graph.column[k];
            const double   h_j    = h[j];
            const double   z_j    = z[j];
            Vec<dim>       q_j, v_j, a;
            for (int c = 0; c < dim; ++c)
              {
                q_j[c] = U.q[c][j];
                v_j[c] = velocity[c][j];
                a[c]   = graph.a[c][k];
              }
            const double d_ij  = d[k];
            const double hs_ij = star_depth(h_i, z_i, z_j);
            const double hs_ji = star_depth(h_j, z_j, z_i);
            Vec<dim>     qs_ij, qs_ji;
            for (int c = 0; c < dim; ++c)
              {
                qs_ij[c] = hs_ij * v_i[c];
                qs_ji[c] = hs_ji * v_j[c];
              }
            const double vi_a = dot(v_i, a), vj_a = dot(v_j, a);

            // low order, docs/swe.md eq. (2.4)
            const double low_h = -(dot(qs_ij, a) + dot(qs_ji, a)) + d_ij * (hs_ji - hs_ij);
            const double p_low = gravity * (0.5 * (hs_ji * hs_ji - hs_ij * hs_ij) + h_i * h_i);
            Vec<dim>     low_q;
            for (int c = 0; c < dim; ++c)
              low_q[c] = -(qs_ij[c] * vi_a + qs_ji[c] * vj_a) - p_low * a[c] +
                         d_ij * (qs_ji[c] - qs_ij[c]);
            F_h += low_h;
            for (int c = 0; c < dim; ++c)
              F_q[c] += low_q[c];

            // bar state of the low-order update: its bounds, docs/swe.md eq. (2.7)
            const double h_bar =
              d_ij > 0.0 ? 0.5 * (hs_ij + hs_ji) - 0.5 * (dot(qs_ji, a) - dot(qs_ij, a)) / d_ij :
                           0.5 * (hs_ij + hs_ji);
            h_min = std::min(h_min, h_bar);
            h_max = std::max(h_max, h_bar);

            if (high)
              {
                // high order (well-balanced Galerkin + smoothness viscosity), eq. (2.5)
                const double a_ij   = std::max(alpha_i, alpha[j]) * d_ij;
                const double high_h = -(dot(q_i, a) + dot(q_j, a)) + a_ij * (hs_ji - hs_ij);
                const double p_high = gravity * h_i * (hs_ji - hs_ij + h_i);
                const double ph     = factor * (high_h - low_h);
                p_h[k]              = ph;
                for (int c = 0; c < dim; ++c)
                  {
                    const double high_q = -(q_i[c] * vi_a + q_j[c] * vj_a) - p_high * a[c] +
                                          a_ij * (qs_ji[c] - qs_ij[c]);
                    p_q[c][k] = factor * (high_q - low_q[c]);
                  }
                p_pos += std::max(ph, 0.0);
                p_neg += std::min(ph, 0.0);
              }
          }
        h_low[i] = h_i + factor * F_h;
        for (int c = 0; c < dim; ++c)
          q_low[c][i] = q_i[c] + factor * F_q[c];
        bound_min[i] = h_min;
        bound_max[i] = h_max;
        sum_pos[i]   = p_pos;
        sum_neg[i]   = p_neg;
      }

    add_boundary_terms(U, V, tau);
    if (high)
      compute_limiter();
    limited_update(U, V, tau);
    return true;
  }


  template <int dim>
  void HyperbolicModule<dim>::add_boundary_terms(const StateVectors<dim> &U, StateVectors<dim> &V,
                                                 const double tau)
  {
    const double  h_eps   = settings.dry_depth;
    const double  gravity = settings.gravity;
    const double *h       = U.h.data();

    // ---- boundary terms: the lumped natural flux -f(U_i) . N_i, eq. (2.6);
    //      on "state" boundaries the local Lax-Friedrichs flux against the
    //      exterior state (weak, conservative), eq. (3.2) ---------------------
    for (std::size_t kb = 0; kb < graph.boundary.size(); ++kb)
      {
        const auto    &b      = graph.boundary[kb];
        const unsigned i      = b.index;
        const double   h_i    = h[i];
        const double   factor = tau * graph.mass_inverse[i];
        const double   hinv_i = inverse_depth(h_i, h_eps);
        Vec<dim>       q_i;
        for (int c = 0; c < dim; ++c)
          q_i[c] = U.q[c][i];
        const double qN = dot(q_i, b.N); // m^3/s leaving through this node's share
        const double vN = qN * hinv_i;
        if (b.kind == BoundaryKind::state)
          {
            const auto   x     = exterior_at(kb, h_i);
            const auto  &e     = x.state;
            const double lam   = x.lambda * std::sqrt(dot(b.N, b.N));
            const double veN   = dot(e.v, b.N);
            const double F_h   = 0.5 * (qN + e.h * veN) - 0.5 * lam * (e.h - h_i);
            h_low[i] -= factor * F_h;
            for (int c = 0; c < dim; ++c)
              {
                const double fi = q_i[c] * vN + 0.5 * gravity * h_i * h_i * b.N[c];
                const double fe = e.h * e.v[c] * veN + 0.5 * gravity * e.h * e.h * b.N[c];
                q_low[c][i] -= factor * (0.5 * (fi + fe) - 0.5 * lam * (e.h * e.v[c] - q_i[c]));
              }
            V.ledger.flux[kb] = U.ledger.flux[kb] + tau * F_h;
            continue;
          }
        h_low[i] -= factor * qN;
        for (int c = 0; c < dim; ++c)
          q_low[c][i] -= factor * (q_i[c] * vN + 0.5 * gravity * h_i * h_i * b.N[c]);
        V.ledger.flux[kb] = U.ledger.flux[kb] + tau * qN;
      }
  }


  template <int dim>
  void HyperbolicModule<dim>::compute_limiter()
  {
    // ---- limiter: Zalesak-form convex limiting of the depth, eq. (2.8) -------
    for (unsigned i = 0; i < graph.n_owned; ++i)
      {
        const double hl   = h_low[i];
        const double hmax = std::max(bound_max[i], hl);
        const double hmin = std::min(bound_min[i], hl);
        const double room_up = hmax - hl, room_down = hmin - hl;
        r_plus[i]  = sum_pos[i] > room_up ? room_up / sum_pos[i] : 1.0;
        r_minus[i] = sum_neg[i] < room_down ? room_down / sum_neg[i] : 1.0;
      }
    double *arrays[2] = {r_plus.data(), r_minus.data()};
    const_cast<GhostExchange &>(graph.exchange).exchange(arrays, 2);
  }


  template <int dim>
  void HyperbolicModule<dim>::limited_update(const StateVectors<dim> &U, StateVectors<dim> &V,
                                             const double tau)
  {
    const double  h_eps = settings.dry_depth;
    const double *h     = U.h.data();
    const bool    high  = settings.second_order;

    // ---- pass C: limited update, friction, wet/dry cutoff -------------------
    const double f = settings.friction_factor;
    for (unsigned i = 0; i < graph.n_owned; ++i)
      {
        double   h_new = h_low[i];
        Vec<dim> q_new;
        for (int c = 0; c < dim; ++c)
          q_new[c] = q_low[c][i];
        if (high)
          {
            const double rp_i = r_plus[i], rm_i = r_minus[i];
            for (unsigned k = graph.row_start[i]; k < graph.row_start[i + 1]; ++k)
              {
                const unsigned j  = graph.column[k];
                const double   ph = p_h[k];
                const double   l  = ph >= 0.0 ? std::min(rp_i, r_minus[j]) :
                                                std::min(rm_i, r_plus[j]);
                h_new += l * ph;
                for (int c = 0; c < dim; ++c)
                  q_new[c] += l * p_q[c][k];
              }
          }
        if (!(h_new >= 0.0))
          {
            // round-off below zero is clipped; anything else is a failure
            if (!(h_new > -1e-13 * (1.0 + std::abs(h[i]))))
              local_failure = true; // decided collectively at the end of step()
            h_new = 0.0;
          }
        if (h_new < h_eps)
          for (int c = 0; c < dim; ++c)
            q_new[c] = 0.0;
        else if (f > 0.0)
          {
            const double s = friction_factor(q_new, h_new, tau, f, h_eps);
            for (int c = 0; c < dim; ++c)
              q_new[c] *= s;
          }
        V.h[i] = h_new;
        for (int c = 0; c < dim; ++c)
          V.q[c][i] = q_new[c];
      }
  }


  template <int dim>
  void HyperbolicModule<dim>::apply_boundary_conditions(StateVectors<dim> &U, const double t)
  {
    for (const auto &b : graph.boundary)
      {
        const unsigned i = b.index;
        switch (b.kind)
          {
            case BoundaryKind::wall:
              {
                double qn = 0.0;
                for (int c = 0; c < dim; ++c)
                  qn += U.q[c][i] * b.normal[c];
                for (int c = 0; c < dim; ++c)
                  U.q[c][i] -= qn * b.normal[c];
                break;
              }
            case BoundaryKind::outflow:
              break;
            case BoundaryKind::inflow:
              {
                const double Q = boundary_data_.inflow_discharge ?
                                   boundary_data_.inflow_discharge(t) :
                                   0.0;
                const double qn = -Q / boundary_data_.inflow_width; // into the domain
                for (int c = 0; c < dim; ++c)
                  U.q[c][i] = qn * b.normal[c];
                break;
              }
            case BoundaryKind::state:
              break; // weak: the exterior state entered through the flux
          }
      }
    update_ghosts(U);
  }


  template <int dim>
  bool HyperbolicModule<dim>::step(StateVectors<dim> &U, const double t, const double tau)
  {
    const unsigned n = graph.n_owned;
    const bool reuse = cache_valid && cache_state == &U;
    cache_valid   = reuse;
    local_failure = false;

    // stage 1: U1 = E(U)
    if (!euler_step(U, stage_1, tau, reuse, t))
      return false;
    apply_boundary_conditions(stage_1, t + tau);

    // stage 2: U2 = 3/4 U + 1/4 E(U1)
    if (!euler_step(stage_1, stage_e, tau, false, t + tau))
      return false;
    for (unsigned i = 0; i < n; ++i)
      {
        stage_2.h[i] = 0.75 * U.h[i] + 0.25 * stage_e.h[i];
        for (int c = 0; c < dim; ++c)
          stage_2.q[c][i] = 0.75 * U.q[c][i] + 0.25 * stage_e.q[c][i];
      }
    for (std::size_t k = 0; k < U.ledger.flux.size(); ++k)
      stage_2.ledger.flux[k] = 0.75 * U.ledger.flux[k] + 0.25 * stage_e.ledger.flux[k];
    apply_boundary_conditions(stage_2, t + 0.5 * tau);

    // stage 3: U_new = 1/3 U + 2/3 E(U2)
    if (!euler_step(stage_2, stage_e, tau, false, t + 0.5 * tau))
      return false;
    {
      int bad = local_failure ? 1 : 0, any_bad = 0;
      MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, graph.exchange.comm);
      local_failure = false;
      if (any_bad)
        return false;
    }
    for (unsigned i = 0; i < n; ++i)
      {
        U.h[i] = (1.0 / 3.0) * U.h[i] + (2.0 / 3.0) * stage_e.h[i];
        for (int c = 0; c < dim; ++c)
          U.q[c][i] = (1.0 / 3.0) * U.q[c][i] + (2.0 / 3.0) * stage_e.q[c][i];
      }
    for (std::size_t k = 0; k < U.ledger.flux.size(); ++k)
      U.ledger.flux[k] = (1.0 / 3.0) * U.ledger.flux[k] + (2.0 / 3.0) * stage_e.ledger.flux[k];
    apply_boundary_conditions(U, t + tau);
    cache_valid = false;
    return true;
  }

  template class HyperbolicModule<1>;
  template class HyperbolicModule<2>;
} // namespace tsunamix::swe
