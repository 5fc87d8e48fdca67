// SWE field output (HDF5 + XDMF) and 2D point location for the probes.
#include <deal.II/base/data_out_base.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/numerics/data_out.h>

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "swe/solver_impl.h"

namespace tsunamix::swe
{
  using namespace dealii;

  template <int dim>
  struct SweSolver<dim>::XdmfCache
  {
    std::vector<XDMFEntry>                 entries;
    std::unique_ptr<GridTools::Cache<dim>> cache;
  };

  namespace
  {
    std::string snapshot_name(const unsigned n)
    {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "swe_%05u.h5", n);
      return buf;
    }

    void write_dataset(hid_t file, const char *name, const std::vector<double> &v,
                       const hsize_t cols = 1)
    {
      hsize_t dims[2] = {v.size() / cols, cols};
      hid_t   space   = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
      hid_t   set = H5Dcreate2(file, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
      H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      H5Dclose(set);
      H5Sclose(space);
    }
  } // namespace


  template <int dim>
  void SweSolver<dim>::write_fields(const std::string &fields_dir)
  {
    const auto &g = offline.graph;
    if (rank == 0)
      std::filesystem::create_directories(fields_dir);
    MPI_Barrier(comm);
    if (!xdmf)
      xdmf = std::make_shared<XdmfCache>();
    const std::string h5 = snapshot_name(n_snapshots++);

    if constexpr (dim == 1)
      {
        // gather (x, h, u, eta, z) on rank 0, sort along x, write HDF5 + XDMF polyline
        std::vector<double> mine;
        for (unsigned i = 0; i < g.n_owned; ++i)
          {
            const double h = U.h[i];
            mine.insert(mine.end(), {g.x[0][i], h,
                                     h > prm.swe.dry_depth ? U.q[0][i] / h : 0.0, h + g.z[i],
                                     g.z[i]});
          }
        int              n = int(mine.size());
        std::vector<int> counts(n_ranks), displs(n_ranks, 0);
        MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
        std::vector<double> all;
        if (rank == 0)
          {
            for (int r = 1; r < n_ranks; ++r)
              displs[r] = displs[r - 1] + counts[r - 1];
            all.resize(displs.back() + counts.back());
          }
        MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                    MPI_DOUBLE, 0, comm);
        if (rank != 0)
          return;
        const std::size_t        N = all.size() / 5;
        std::vector<std::size_t> order(N);
        for (std::size_t k = 0; k < N; ++k)
          order[k] = k;
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return all[5 * a] < all[5 * b]; });
        std::vector<double> xy(2 * N), h(N), u(N), eta(N), z(N), conn(2 * (N - 1));
        for (std::size_t k = 0; k < N; ++k)
          {
            const double *r = &all[5 * order[k]];
            xy[2 * k]       = r[0];
            xy[2 * k + 1]   = 0.0;
            h[k]            = r[1];
            u[k]            = r[2];
            eta[k]          = r[3];
            z[k]            = r[4];
          }
        const std::string path = fields_dir + "/" + h5;
        hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        write_dataset(file, "xy", xy, 2);
        write_dataset(file, "depth", h);
        write_dataset(file, "velocity", u);
        write_dataset(file, "surface", eta);
        write_dataset(file, "bed", z);
        {
          std::vector<int> c(2 * (N - 1));
          for (std::size_t k = 0; k + 1 < N; ++k)
            {
              c[2 * k]     = int(k);
              c[2 * k + 1] = int(k + 1);
            }
          hsize_t dims[2] = {N - 1, 2};
          hid_t   space   = H5Screate_simple(2, dims, nullptr);
          hid_t   set = H5Dcreate2(file, "cells", H5T_NATIVE_INT, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT);
          H5Dwrite(set, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data());
          H5Dclose(set);
          H5Sclose(space);
        }
        H5Fclose(file);
        xdmf_entries_1d.emplace_back(t, h5);
        std::ofstream x(fields_dir + "/swe.xdmf");
        x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
          << "<Grid Name=\"swe\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (const auto &[time, file_name] : xdmf_entries_1d)
          {
            x << "<Grid Name=\"mesh\" GridType=\"Uniform\">\n<Time Value=\"" << time
              << "\"/>\n<Geometry GeometryType=\"XY\"><DataItem Dimensions=\"" << N
              << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file_name
              << ":/xy</DataItem></Geometry>\n<Topology TopologyType=\"Polyline\" "
                 "NumberOfElements=\""
              << N - 1 << "\" NodesPerElement=\"2\"><DataItem Dimensions=\"" << N - 1
              << " 2\" NumberType=\"Int\" Format=\"HDF\">" << file_name
              << ":/cells</DataItem></Topology>\n";
            for (const char *name : {"depth", "velocity", "surface", "bed"})
              x << "<Attribute Name=\"" << name
                << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << N
                << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file_name
                << ":/" << name << "</DataItem></Attribute>\n";
            x << "</Grid>\n";
          }
        x << "</Grid>\n</Domain>\n</Xdmf>\n";
        (void)conn;
      }
    else
      {
        using VectorType = LinearAlgebra::distributed::Vector<double>;
        std::vector<VectorType> v(5, VectorType(offline.partitioner));
        for (unsigned i = 0; i < g.n_owned; ++i)
          {
            const double h   = U.h[i];
            const double inv = h > prm.swe.dry_depth ? 1.0 / h : 0.0;
            v[0].local_element(i) = h;
            v[1].local_element(i) = U.q[0][i] * inv;
            v[2].local_element(i) = U.q[1][i] * inv;
            v[3].local_element(i) = h + g.z[i];
            v[4].local_element(i) = g.z[i];
          }
        for (auto &x : v)
          x.update_ghost_values();
        DataOut<dim> data_out;
        data_out.attach_dof_handler(offline.dof_handler);
        const char *names[5] = {"depth", "velocity_x", "velocity_y", "surface", "bed"};
        for (int k = 0; k < 5; ++k)
          data_out.add_data_vector(v[k], names[k]);
        data_out.build_patches();
        DataOutBase::DataOutFilter filter(DataOutBase::DataOutFilterFlags(true, true));
        data_out.write_filtered_data(filter);
        data_out.write_hdf5_parallel(filter, fields_dir + "/" + h5, comm);
        xdmf->entries.push_back(data_out.create_xdmf_entry(filter, h5, t, comm));
        data_out.write_xdmf_file(xdmf->entries, fields_dir + "/swe.xdmf", comm);
      }
  }


  template <int dim>
  std::vector<std::pair<unsigned, double>> SweSolver<dim>::locate(const double x) const
  {
    if constexpr (dim == 1)
      {
        (void)x;
        return {};
      }
    else
      {
        auto it = point_cache.find(x);
        if (it != point_cache.end())
          return it->second;
        auto &self = const_cast<SweSolver<dim> &>(*this);
        if (!self.xdmf)
          self.xdmf = std::make_shared<XdmfCache>();
        if (!self.xdmf->cache)
          self.xdmf->cache =
            std::make_unique<GridTools::Cache<dim>>(*offline.triangulation, offline.mapping);
        Point<dim> p;
        p[0] = x;
        p[1] = offline.y_centre;
        std::vector<std::pair<unsigned, double>> result;
        const auto first = GridTools::find_active_cell_around_point(*self.xdmf->cache, p);
        if (first.first.state() == IteratorState::valid)
          {
            const auto all = GridTools::find_all_active_cells_around_point(
              offline.mapping, *offline.triangulation, p, 1e-10, first);
            for (const auto &[cell, ref] : all)
              if (cell->is_locally_owned())
                {
                  typename DoFHandler<dim>::active_cell_iterator dof_cell(
                    &*offline.triangulation, cell->level(), cell->index(),
                    &offline.dof_handler);
                  std::vector<types::global_dof_index> dofs(offline.fe.n_dofs_per_cell());
                  dof_cell->get_dof_indices(dofs);
                  for (unsigned a = 0; a < dofs.size(); ++a)
                    result.emplace_back(offline.partitioner->global_to_local(dofs[a]),
                                        offline.fe.shape_value(a, ref));
                  break;
                }
          }
        point_cache[x] = result;
        return result;
      }
  }

  template void SweSolver<1>::write_fields(const std::string &);
  template void SweSolver<2>::write_fields(const std::string &);
  template std::vector<std::pair<unsigned, double>> SweSolver<1>::locate(double) const;
  template std::vector<std::pair<unsigned, double>> SweSolver<2>::locate(double) const;
} // namespace tsunamix::swe
