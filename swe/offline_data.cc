// Mesh, DoFs, partitioner and the c_ij / lumped-mass graph (docs/swe.md §1, §4).
#include "swe/offline_data.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "common/errors.h"

namespace tsunamix::swe
{
  using namespace dealii;

  double bed_elevation(const SweParameters &swe, const double x, const double /*y*/)
  {
    if (swe.bathymetry == "flat")
      return 0.0;
    // "bump": a parabolic ridge across the channel (Goutal & Maurel / ryujin style)
    const double s = (x - swe.bump_center) / swe.bump_half_width;
    return swe.bump_height * std::max(0.0, 1.0 - s * s);
  }


  template <int dim>
  OfflineData<dim>::OfflineData(MPI_Comm comm, const RunParameters &prm, SolidFootprint solid)
    : comm(comm)
    , prm(prm)
    , fe(1)
    , solid(std::move(solid))
  {
    if (prm.geometry == Geometry::bathymetry)
      bed = coastal::Bed::read(prm.bathymetry.file, dim);
  }


  namespace
  {
    /// Boundary ids used by every mesh: 1 = left (x = -L), 2 = right (channel end), 0 = wall.
    constexpr types::boundary_id left_id = 1, right_id = 2;

    std::vector<double> steps(const double length_left, const double length_right,
                              const double h, unsigned &n_left)
    {
      if (length_right <= 0)
        {
          // a coupled SWE that ends inside the reservoir: one uniform run of cells
          n_left = 0;
          const double   length = length_left + length_right;
          const unsigned n      = std::max<unsigned>(1, std::lround(length / h));
          return std::vector<double>(n, length / n);
        }
      // no reservoir (an inlet at x = 0, Reservoir length = 0): no left cells
      n_left = length_left > 0 ? std::max<unsigned>(1, std::lround(length_left / h)) : 0;
      const unsigned n_right = std::max<unsigned>(1, std::lround(length_right / h));
      std::vector<double> s(n_left, n_left > 0 ? length_left / n_left : 0.0);
      s.insert(s.end(), n_right, length_right / n_right);
      return s;
    }

    /// make_mesh, 2D with structures: cut out of coarse every cell whose centre lies in
    /// a footprint and copy the holed mesh into tria; the faces this opens get their
    /// structure's boundary id.
    template <int dim>
    void cut_structures(Triangulation<dim> &coarse, parallel::distributed::Triangulation<dim> &tria,
                        const SolidFootprint &solid, const RunParameters &prm, const double h,
                        const double x_min, const double x_max, double &removed_area,
                        unsigned long &removed_cells)
    {
      // the structures are holes: leave out every cell whose centre lies in a
      // footprint; the faces this opens are structure k's walls (id 10 + k), the
      // ends keep theirs
      using Cell = typename Triangulation<dim>::active_cell_iterator;
      std::map<Cell, int>   out; // removed cell -> its structure
      std::vector<unsigned> per_body(solid.names.size(), 0);
      for (const auto &cell : coarse.active_cell_iterators())
        if (const int k = solid.body(cell->center()[0], cell->center()[1]); k >= 0)
          {
            out.emplace(cell, k);
            removed_area += cell->measure();
            ++per_body.at(k);
          }
      removed_cells = out.size();
      for (std::size_t k = 0; k < per_body.size(); ++k)
        if (per_body[k] == 0)
          throw InputError(prm.case_file + ": Structures/Files: structure '" +
                           solid.names[k] + "': no SWE cell centre lies inside its "
                           "base (SWE/Cell size = " + std::to_string(h) +
                           " m is too coarse for it)");
      if (out.size() == coarse.n_active_cells())
        throw InputError(prm.case_file + ": Structures/Files: the structures cover "
                         "the whole SWE domain");
      // the faces between a removed and a kept cell become structure k's walls;
      // keyed by their centre on a grid far below the cell size (the holed mesh
      // keeps the vertices, so the centres are the same numbers)
      const double q = 1e-6 * h;
      auto key = [q](const Point<dim> &c) {
        return std::make_pair(std::llround(c[0] / q), std::llround(c[1] / q));
      };
      std::map<std::pair<long long, long long>, int> wall_of;
      // per vertex of a removed cell: the removed cells around it (structure, centre)
      std::map<unsigned, std::vector<std::pair<int, Point<dim>>>> removed_at;
      for (const auto &[cell, k] : out)
        {
          for (const auto f : cell->face_indices())
            if (!cell->face(f)->at_boundary() && out.count(cell->neighbor(f)) == 0)
              wall_of[key(cell->face(f)->center())] = k;
          for (const auto v : cell->vertex_indices())
            removed_at[cell->vertex_index(v)].emplace_back(k, cell->center());
        }
      // refused at a vertex that a kept cell shares: two structures (their walls
      // would need two entries in one ledger slot), or two removed cells that touch
      // only at that corner (their wall normals cancel there)
      for (const auto &cell : coarse.active_cell_iterators())
        if (out.count(cell) == 0)
          for (const auto v : cell->vertex_indices())
            {
              const auto it = removed_at.find(cell->vertex_index(v));
              if (it == removed_at.end())
                continue;
              const auto &around = it->second;
              for (const auto &[k, c] : around)
                if (k != around.front().first)
                  throw InputError(prm.case_file + ": Structures/Files: structures '" +
                                   solid.names[around.front().first] + "' and '" +
                                   solid.names[k] + "' are less than a cell apart in "
                                   "the SWE mesh (SWE/Cell size = " + std::to_string(h) +
                                   " m): move them apart or refine");
              if (around.size() == 2 &&
                  std::abs(around[0].second[0] - around[1].second[0]) > 0.5 * h &&
                  std::abs(around[0].second[1] - around[1].second[1]) > 0.5 * h)
                throw InputError(prm.case_file + ": Structures/Files: structure '" +
                                 solid.names[around.front().first] + "': its base, cut "
                                 "to whole SWE cells, has two cells that touch only at "
                                 "a corner near (" + std::to_string(cell->vertex(v)[0]) +
                                 ", " + std::to_string(cell->vertex(v)[1]) +
                                 ") m (a wall thinner than about 1.4 cells): refine "
                                 "SWE/Cell size or thicken it");
            }
      std::set<Cell> removed;
      for (const auto &entry : out)
        removed.insert(entry.first);
      Triangulation<dim> holed;
      GridGenerator::create_triangulation_with_removed_cells(coarse, removed, holed);
      // the ends keep their ids, the hole's faces their structure's
      const double eps = 1e-9 * (x_max - x_min);
      for (auto &face : holed.active_face_iterators())
        if (face->at_boundary())
          {
            const auto c  = face->center();
            const auto it = wall_of.find(key(c));
            face->set_boundary_id(std::abs(c[0] - x_min) < eps ? left_id :
                                  std::abs(c[0] - x_max) < eps ? right_id :
                                  it != wall_of.end()          ? structure_boundary_id(it->second) :
                                                                 0);
          }
      tria.copy_triangulation(holed);
    }

    /// make_mesh, 2D from a Gmsh file: read it into tria, refine to the cell size h;
    /// x_min, x_max and y_centre from its bounding box.
    template <int dim>
    void read_gmsh_mesh(parallel::distributed::Triangulation<dim> &tria,
                        const SolidFootprint &solid, const RunParameters &prm, const double h,
                        double &x_min, double &x_max, double &y_centre)
    {
      const std::string &file = prm.swe.mesh_file;
      if (solid)
        throw InputError(prm.case_file + ": Structures/Files with SWE/Mesh file = '" + file +
                         "': cut the structures out of the Gmsh mesh itself (their "
                         "curves in a physical group other than 1 and 2 are walls), "
                         "and give no Structures in Mode = swe");
      if (!std::filesystem::exists(file))
        throw InputError("parameter SWE/Mesh file = '" + file +
                         "': file not found (give a Gmsh .msh file; physical curve 1 = "
                         "left boundary, 2 = right boundary, others = wall)");
      Triangulation<dim> coarse;
      GridIn<dim>        grid_in;
      grid_in.attach_triangulation(coarse);
      std::ifstream in(file);
      try
        {
          grid_in.read_msh(in);
        }
      catch (const std::exception &e)
        {
          throw InputError("parameter SWE/Mesh file = '" + file +
                           "': cannot read Gmsh mesh: " + e.what());
        }
      for (auto &face : coarse.active_face_iterators())
        if (face->at_boundary() && face->boundary_id() != left_id &&
            face->boundary_id() != right_id)
          face->set_boundary_id(0);
      tria.copy_triangulation(coarse);
      const auto bb = GridTools::compute_bounding_box(coarse);
      x_min         = bb.lower_bound(0);
      x_max         = bb.upper_bound(0);
      y_centre      = 0.5 * (bb.lower_bound(1) + bb.upper_bound(1));
      // refine until the requested cell size is reached
      double size = GridTools::maximal_cell_diameter(coarse) / std::sqrt(2.0);
      while (size > 1.01 * h)
        {
          tria.refine_global(1);
          size *= 0.5;
        }
    }
  } // namespace


  template <int dim>
  void OfflineData<dim>::make_mesh()
  {
    const auto  &db = prm.dam_break;
    const double h  = prm.swe.cell_size;
    x_min           = -db.reservoir_length;
    x_max           = db.channel_length;
    if constexpr (dim == 1)
      if (bed)
        {
          // Geometry = bathymetry: the profile's extent (coupled: up to the
          // interface x_R) in uniform cells
          x_min = std::max(bed->x_min(), prm.bathymetry.x_begin);
          x_max = std::min(bed->x_max(), prm.bathymetry.x_end);
          auto tria = std::make_unique<parallel::shared::Triangulation<1>>(
            comm, Triangulation<1>::none, /*allow_artificial_cells=*/true,
            parallel::shared::Triangulation<1>::partition_zorder);
          const unsigned n = std::max<unsigned>(1, std::lround((x_max - x_min) / h));
          GridGenerator::subdivided_hyper_rectangle(*tria, {std::vector<double>(n, (x_max - x_min) / n)},
                                                    Point<1>(x_min), Point<1>(x_max), true);
          for (const auto &cell : tria->active_cell_iterators())
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                cell->face(f)->set_boundary_id(
                  cell->face(f)->center()[0] < 0.5 * (x_min + x_max) ? left_id : right_id);
          triangulation = std::move(tria);
          return;
        }
    if constexpr (dim == 1)
      {
        // deal.II 9.4 cannot distribute a 1D mesh over p4est: parallel::shared,
        // partitioned along the cell order (contiguous pieces of the channel).
        auto tria = std::make_unique<parallel::shared::Triangulation<1>>(
          comm, Triangulation<1>::none, /*allow_artificial_cells=*/true,
          parallel::shared::Triangulation<1>::partition_zorder);
        unsigned n_left = 0;
        GridGenerator::subdivided_hyper_rectangle(
          *tria, {steps(db.reservoir_length, db.channel_length, h, n_left)}, Point<1>(x_min),
          Point<1>(x_max), /*colorize=*/true);
        for (const auto &cell : tria->active_cell_iterators())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              cell->face(f)->set_boundary_id(cell->face(f)->center()[0] < 0.5 * (x_min + x_max) ?
                                               left_id :
                                               right_id);
        triangulation = std::move(tria);
      }
    else if (bed)
      {
        // Geometry = bathymetry: the raster's extent in cells of about the
        // cell size; x_min is the sea (id 1), x_max id 2, the sides walls
        x_min = std::max(bed->x_min(), prm.bathymetry.x_begin);
        x_max = std::min(bed->x_max(), prm.bathymetry.x_end);
        y_centre = bed->y_centre();
        const unsigned nx = std::max<unsigned>(1, std::lround((x_max - x_min) / h));
        const unsigned ny = std::max<unsigned>(1, std::lround((bed->y_max() - bed->y_min()) / h));
        Triangulation<dim> coarse;
        GridGenerator::subdivided_hyper_rectangle(coarse, {nx, ny}, Point<dim>(x_min, bed->y_min()),
                                                  Point<dim>(x_max, bed->y_max()), true);
        for (auto &face : coarse.active_face_iterators())
          if (face->at_boundary())
            {
              const auto id = face->boundary_id();
              face->set_boundary_id(id == 0 ? left_id : id == 1 ? right_id : 0);
            }
        auto tria = std::make_unique<parallel::distributed::Triangulation<dim>>(comm);
        tria->copy_triangulation(coarse);
        triangulation = std::move(tria);
      }
    else
      {
        auto tria = std::make_unique<parallel::distributed::Triangulation<dim>>(comm);
        if (prm.swe.mesh_file.empty())
          {
            // plan-view channel [-L, Lc] x [0, W]; dam on a mesh line.
            const double W = db.channel_width;
            unsigned     n_left = 0;
            auto         sx     = steps(db.reservoir_length, db.channel_length, h, n_left);
            const unsigned n_y  = std::max<unsigned>(1, std::lround(W / h));
            // p4est handles many trees, but keep the coarse mesh moderate:
            // merge cells into trees of 2^r x 2^r and refine r times.
            // (with structures, r = 0: the holes are cut at the cell size)
            unsigned r = 0;
            while (!solid && sx.size() * n_y / std::pow(4.0, r) > 4.0e4 && n_left % (2u << r) == 0 &&
                   (sx.size() - n_left) % (2u << r) == 0 && n_y % (2u << r) == 0)
              ++r;
            const unsigned m = 1u << r;
            std::vector<double> cx, cy(n_y / m, W / (n_y / m));
            for (unsigned k = 0; k < sx.size(); k += m)
              cx.push_back(sx[k] * m);
            Triangulation<dim> coarse;
            GridGenerator::subdivided_hyper_rectangle(coarse, {cx, cy}, Point<dim>(x_min, 0.0),
                                                      Point<dim>(x_max, W), true);
            for (auto &face : coarse.active_face_iterators())
              if (face->at_boundary())
                {
                  const auto id = face->boundary_id();
                  face->set_boundary_id(id == 0 ? left_id : id == 1 ? right_id : 0);
                }
            if (solid)
              {
                cut_structures(coarse, *tria, solid, prm, h, x_min, x_max, removed_area,
                               removed_cells);
              }
            else
              tria->copy_triangulation(coarse);
            tria->refine_global(r);
            y_centre = 0.5 * W;
          }
        else
          {
            read_gmsh_mesh(*tria, solid, prm, h, x_min, x_max, y_centre);
          }
        triangulation = std::move(tria);
      }
  }

  namespace
  {
    /// assemble_graph: the ghost exchange lists in the partitioner's layout and the
    /// local-to-global index map.
    template <int dim>
    void fill_ghost_lists(Graph<dim>                                                &g,
                          const std::shared_ptr<const Utilities::MPI::Partitioner> &partitioner,
                          const MPI_Comm                                            comm)
    {
      g.exchange.comm = comm;
      {
        unsigned k = 0;
        std::vector<unsigned> flat;
        for (const auto &range : partitioner->import_indices())
          for (unsigned i = range.first; i < range.second; ++i)
            flat.push_back(i);
        for (const auto &t : partitioner->import_targets())
          {
            g.exchange.send_ranks.push_back(t.first);
            g.exchange.send_indices.emplace_back(flat.begin() + k, flat.begin() + k + t.second);
            k += t.second;
          }
        unsigned begin = g.n_owned;
        for (const auto &t : partitioner->ghost_targets())
          {
            g.exchange.recv_ranks.push_back(t.first);
            g.exchange.recv_begin.push_back(begin);
            g.exchange.recv_count.push_back(t.second);
            begin += t.second;
          }
      }

      g.global_index.resize(g.n_relevant);
      for (unsigned i = 0; i < g.n_relevant; ++i)
        g.global_index[i] = partitioner->local_to_global(i);
    }

    /// assemble_graph: the support points and the bed elevation there.
    template <int dim>
    void fill_support_points(Graph<dim> &g, const DoFHandler<dim> &dof_handler,
                             const FE_Q<dim> &fe,
                             const std::shared_ptr<const Utilities::MPI::Partitioner> &partitioner,
                             const RunParameters &prm, const coastal::Bed *bed)
    {
      for (int d = 0; d < dim; ++d)
        g.x[d].assign(g.n_relevant, 0.0);
      g.z.assign(g.n_relevant, 0.0);
      {
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() || cell->is_ghost())
            {
              cell->get_dof_indices(dofs);
              for (unsigned v = 0; v < cell->n_vertices(); ++v)
                {
                  // Q1: DoF v sits on vertex v
                  const unsigned li = partitioner->global_to_local(dofs[v]);
                  const auto     p  = cell->vertex(v);
                  for (int d = 0; d < dim; ++d)
                    g.x[d][li] = p[d];
                  g.z[li] = bed ? bed->z(p[0], dim > 1 ? p[1] : 0.0) :
                                  bed_elevation(prm.swe, p[0], dim > 1 ? p[dim - 1] : 0.0);
                }
            }
      }
    }

    /// A row entry of the graph being assembled: column j, c_ij and c_ji.
    template <int dim>
    struct GraphEntry
    {
      unsigned                j;
      std::array<double, dim> c_ij{}, c_ji{};
    };

    /// assemble_graph: the cell loop, c_ij and c_ji into rows, the lumped mass into
    /// g.mass, the boundary faces' weighted normals into boundary_normals.
    template <int dim>
    void assemble_cell_terms(
      Graph<dim> &g, std::vector<std::vector<GraphEntry<dim>>> &rows,
      std::map<std::pair<unsigned, int>, std::array<double, dim>> &boundary_normals,
      const DoFHandler<dim> &dof_handler, const FE_Q<dim> &fe, const MappingQ1<dim> &mapping,
      const std::shared_ptr<const Utilities::MPI::Partitioner> &partitioner)
    {
      using Entry = GraphEntry<dim>;
      const QGauss<dim>     quadrature(2);
      const QGauss<dim - 1> face_quadrature(2);
      FEValues<dim>         fe_values(mapping, fe, quadrature,
                                      update_values | update_gradients | update_JxW_values);
      FEFaceValues<dim>     fe_face_values(mapping, fe, face_quadrature,
                                           update_values | update_normal_vectors |
                                             update_JxW_values);
      const unsigned n_dofs = fe.n_dofs_per_cell();
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<unsigned>                local(n_dofs);
      std::vector<std::array<double, dim>> C(n_dofs * n_dofs);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!(cell->is_locally_owned() || cell->is_ghost()))
            continue;
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          for (unsigned a = 0; a < n_dofs; ++a)
            local[a] = partitioner->global_to_local(dofs[a]);
          for (auto &c : C)
            c.fill(0.0);
          std::vector<double> m(n_dofs, 0.0);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            for (unsigned a = 0; a < n_dofs; ++a)
              {
                const double phi_a = fe_values.shape_value(a, q) * fe_values.JxW(q);
                m[a] += phi_a;
                for (unsigned b = 0; b < n_dofs; ++b)
                  {
                    const auto grad_b = fe_values.shape_grad(b, q);
                    for (int d = 0; d < dim; ++d)
                      C[a * n_dofs + b][d] += phi_a * grad_b[d];
                  }
              }
          for (unsigned a = 0; a < n_dofs; ++a)
            {
              const unsigned i = local[a];
              if (i >= g.n_owned)
                continue;
              g.mass[i] += m[a];
              for (unsigned b = 0; b < n_dofs; ++b)
                {
                  if (b == a)
                    continue;
                  const unsigned j  = local[b];
                  auto          &row = rows[i];
                  auto           it  = std::find_if(row.begin(), row.end(),
                                                    [j](const Entry &e) { return e.j == j; });
                  if (it == row.end())
                    {
                      row.push_back(Entry{j, {}, {}});
                      it = row.end() - 1;
                    }
                  for (int d = 0; d < dim; ++d)
                    {
                      it->c_ij[d] += C[a * n_dofs + b][d];
                      it->c_ji[d] += C[b * n_dofs + a][d];
                    }
                }
            }
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                fe_face_values.reinit(cell, f);
                const int id = cell->face(f)->boundary_id();
                for (unsigned a = 0; a < n_dofs; ++a)
                  {
                    const unsigned i = local[a];
                    if (i >= g.n_owned)
                      continue;
                    std::array<double, dim> N{};
                    for (unsigned q = 0; q < face_quadrature.size(); ++q)
                      for (int d = 0; d < dim; ++d)
                        N[d] += fe_face_values.shape_value(a, q) * fe_face_values.normal_vector(q)[d] *
                                fe_face_values.JxW(q);
                    double norm = 0;
                    for (int d = 0; d < dim; ++d)
                      norm += N[d] * N[d];
                    if (norm == 0.0)
                      continue;
                    auto &acc = boundary_normals[{i, id}];
                    for (int d = 0; d < dim; ++d)
                      acc[d] += N[d];
                  }
              }
        }
    }

    /// assemble_graph: the CSR rows (columns in support-point order), the
    /// antisymmetric a_ij with their norms, and the inverse lumped mass.
    template <int dim>
    void build_csr(Graph<dim> &g, std::vector<std::vector<GraphEntry<dim>>> &rows)
    {
      using Entry = GraphEntry<dim>;
      // CSR with the antisymmetric part a_ij = (c_ij - c_ji)/2 (docs/swe.md §2.1)
      g.row_start.assign(g.n_owned + 1, 0);
      for (unsigned i = 0; i < g.n_owned; ++i)
        {
          auto &row = rows[i];
          // columns in support-point order (x, then y): every row sum of the
          // explicit step then runs in the same order on any partition
          std::sort(row.begin(), row.end(), [&](const Entry &p, const Entry &q) {
            for (int d = 0; d < dim; ++d)
              if (g.x[d][p.j] != g.x[d][q.j])
                return g.x[d][p.j] < g.x[d][q.j];
            return false;
          });
          g.row_start[i + 1] = g.row_start[i] + row.size();
          for (const auto &e : row)
            {
              g.column.push_back(e.j);
              double n2 = 0;
              for (int d = 0; d < dim; ++d)
                {
                  const double a = 0.5 * (e.c_ij[d] - e.c_ji[d]);
                  g.a[d].push_back(a);
                  n2 += a * a;
                }
              g.a_norm.push_back(std::sqrt(n2));
            }
        }
      g.mass_inverse.resize(g.n_owned);
      for (unsigned i = 0; i < g.n_owned; ++i)
        g.mass_inverse[i] = 1.0 / g.mass[i];
    }

    /// assemble_graph: the boundary nodes, one per (node, boundary id), walls first.
    template <int dim>
    void add_boundary_nodes(
      Graph<dim> &g,
      const std::map<std::pair<unsigned, int>, std::array<double, dim>> &boundary_normals,
      const RunParameters &prm)
    {
      // boundary nodes: one entry per (node, boundary id), walls first
      const BoundaryKind left_kind =
        parse_boundary_kind(prm.swe.left_boundary, "SWE/Left boundary");
      const std::string right =
        prm.swe.right_boundary == "auto" ? (prm.dam_break.open_end ? "outflow" : "wall") :
                                           prm.swe.right_boundary;
      const BoundaryKind right_kind = parse_boundary_kind(right, "SWE/Right boundary");
      for (const auto &[key, N] : boundary_normals)
        {
          BoundaryNode<dim> b;
          b.index       = key.first;
          b.boundary_id = key.second;
          b.kind        = key.second == left_id ?
                            left_kind :
                            (key.second == right_id ? right_kind : BoundaryKind::wall);
          double norm = 0;
          for (int d = 0; d < dim; ++d)
            norm += N[d] * N[d];
          norm = std::sqrt(norm);
          for (int d = 0; d < dim; ++d)
            {
              b.N[d]      = N[d];
              b.normal[d] = N[d] / norm;
            }
          g.boundary.push_back(b);
        }
      std::stable_sort(g.boundary.begin(), g.boundary.end(),
                       [](const auto &x, const auto &y) { return int(x.kind) < int(y.kind); });
    }
  } // namespace


  template <int dim>
  void OfflineData<dim>::assemble_graph()
  {
    dof_handler.reinit(*triangulation);
    dof_handler.distribute_dofs(fe);

    const IndexSet owned = dof_handler.locally_owned_dofs();
    IndexSet       relevant;
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    partitioner = std::make_shared<Utilities::MPI::Partitioner>(owned, relevant, comm);

    auto &g         = graph;
    g.n_owned       = partitioner->locally_owned_size();
    g.n_relevant    = g.n_owned + partitioner->n_ghost_indices();
    g.n_global_dofs = dof_handler.n_dofs();
    g.n_global_cells = triangulation->n_global_active_cells();

    // ghost lists in the partitioner's layout
    fill_ghost_lists(g, partitioner, comm);

    // support points and bathymetry
    fill_support_points(g, dof_handler, fe, partitioner, prm, bed ? &*bed : nullptr);

    // c_ij, lumped mass, boundary normals
    std::vector<std::vector<GraphEntry<dim>>> rows(g.n_owned);
    g.mass.assign(g.n_owned, 0.0);
    std::map<std::pair<unsigned, int>, std::array<double, dim>> boundary_normals;
    assemble_cell_terms<dim>(g, rows, boundary_normals, dof_handler, fe, mapping, partitioner);
    build_csr(g, rows);
    add_boundary_nodes<dim>(g, boundary_normals, prm);
  }


  template <int dim>
  void OfflineData<dim>::setup()
  {
    make_mesh();
    assemble_graph();
  }

  template class OfflineData<1>;
  template class OfflineData<2>;
} // namespace tsunamix::swe
