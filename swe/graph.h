#pragma once
/**
 * @file graph.h
 * The discretisation as the explicit step sees it: the stencil graph of the
 * continuous Q1 space with the lumped mass m_i, the antisymmetric part a_ij
 * of the c_ij = int phi_i grad phi_j matrix, the lumped boundary normals
 * N_i = int_{dOmega} phi_i n, the bathymetry z_i and the ghost-exchange
 * lists. Plain arrays (structure of arrays), no deal.II: offline_data.cc
 * fills it from deal.II objects once, hyperbolic_module.cc loops over it.
 *
 * Local numbering: 0 .. n_owned-1 are the locally owned DoFs, n_owned ..
 * n_relevant-1 the ghosts, grouped by owning rank in the order of
 * GhostExchange::recv_ranks (deal.II's Utilities::MPI::Partitioner layout).
 */
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "swe/hyperbolic_system.h"

namespace tsunamix::swe
{
  /// Boundary conditions (docs/swe.md §3).
  enum class BoundaryKind : int
  {
    wall    = 0, ///< reflecting (slip) wall: q . n = 0
    outflow = 1, ///< free outflow ("do nothing"): the natural flux f(U) . n leaves
    inflow  = 2, ///< prescribed discharge Q(t), depth free
    state   = 3  ///< prescribed state (h, v): the SPH coupling drives it
  };

  /// Parse "wall | outflow | open | inflow | state"; throws InputError naming @p parameter.
  BoundaryKind parse_boundary_kind(const std::string &value, const std::string &parameter);
  const char *to_string(BoundaryKind kind);

  /**
   * Ghost-value exchange between ranks for any number of nodal arrays at
   * once (one message per neighbour, components packed).
   */
  struct GhostExchange
  {
    MPI_Comm                           comm = MPI_COMM_SELF;
    std::vector<int>                   send_ranks;
    std::vector<std::vector<unsigned>> send_indices; ///< owned local indices, per rank
    std::vector<int>                   recv_ranks;
    std::vector<unsigned>              recv_begin; ///< first ghost local index, per rank
    std::vector<unsigned>              recv_count;

    /// Overwrite the ghost entries of every array in @p arrays with the owners' values.
    void exchange(double *const *arrays, unsigned n_arrays);

  private:
    std::vector<std::vector<double>> send_buffer, recv_buffer;
    std::vector<MPI_Request>         requests;
  };

  template <int dim>
  struct BoundaryNode
  {
    unsigned     index;  ///< local (owned) index
    BoundaryKind kind;
    int          boundary_id;
    Vec<dim>     N;      ///< int_{dOmega} phi_i n ds (lumped boundary normal), m^(dim-1)
    Vec<dim>     normal; ///< N / |N|
  };

  template <int dim>
  struct Graph
  {
    unsigned n_owned    = 0;
    unsigned n_relevant = 0;
    unsigned long long n_global_dofs = 0;
    unsigned long long n_global_cells = 0;

    std::vector<unsigned> row_start; ///< n_owned + 1 offsets into the entry arrays
    std::vector<unsigned> column;    ///< local index j of entry k (j != i)
    std::vector<double>   a[dim];    ///< a_ij = (c_ij - c_ji) / 2, per entry, m^(dim-1)
    std::vector<double>   a_norm;    ///< |a_ij|

    std::vector<double>   mass;      ///< lumped m_i = int phi_i, owned
    std::vector<double>   mass_inverse;
    std::vector<double>   z;         ///< bed elevation, relevant, m
    std::vector<double>   x[dim];    ///< support points, relevant, m
    std::vector<std::uint64_t> global_index; ///< relevant

    std::vector<BoundaryNode<dim>> boundary;

    GhostExchange exchange;
  };
} // namespace tsunamix::swe
