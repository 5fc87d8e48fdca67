#include "sph/particle_output.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tsunamix::sph
{
  namespace
  {
    template <typename T>
    struct HdfType;
    template <>
    struct HdfType<float>
    {
      static hid_t file() { return H5T_IEEE_F32LE; }
      static hid_t memory() { return H5T_NATIVE_FLOAT; }
    };
    template <>
    struct HdfType<std::int64_t>
    {
      static hid_t file() { return H5T_STD_I64LE; }
      static hid_t memory() { return H5T_NATIVE_INT64; }
    };

    /// One dataset of @p global_rows x @p cols; this rank writes its
    /// @p rows rows at @p offset (collective transfer).
    template <typename T>
    void write_dataset(const hid_t file, const char *name, const std::vector<T> &data,
                       const hsize_t rows, const hsize_t offset, const hsize_t global_rows,
                       const hsize_t cols)
    {
      const int   rank_n   = cols == 1 ? 1 : 2;
      hsize_t     gdims[2] = {global_rows, cols};
      const hid_t fspace   = H5Screate_simple(rank_n, gdims, nullptr);
      const hid_t set      = H5Dcreate2(file, name, HdfType<T>::file(), fspace, H5P_DEFAULT,
                                        H5P_DEFAULT, H5P_DEFAULT);
      if (set < 0)
        throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
      hsize_t     ldims[2] = {std::max<hsize_t>(rows, 1), cols};
      const hid_t mspace   = H5Screate_simple(rank_n, ldims, nullptr);
      if (rows > 0)
        {
          hsize_t start[2] = {offset, 0}, count[2] = {rows, cols};
          H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
        }
      else
        {
          H5Sselect_none(fspace);
          H5Sselect_none(mspace);
        }
      const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
#ifdef H5_HAVE_PARALLEL
      H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
#endif
      const T      dummy = 0;
      const herr_t rc    = H5Dwrite(set, HdfType<T>::memory(), mspace, fspace, xfer,
                                    rows > 0 ? data.data() : &dummy);
      H5Pclose(xfer);
      H5Sclose(mspace);
      H5Dclose(set);
      H5Sclose(fspace);
      if (rc < 0)
        throw std::runtime_error(std::string("HDF5: cannot write dataset ") + name);
    }
  } // namespace

  template <int dim>
  void ParticleFieldWriter::write(const std::string &directory, const double time,
                                  const ParticleSet<dim> &P, const std::size_t n_owned,
                                  MPI_Comm comm)
  {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    if (rank == 0)
      std::filesystem::create_directories(directory);
    MPI_Barrier(comm);
    char name[64];
    std::snprintf(name, sizeof(name), "particles_%06zu.h5", series.size());
    const std::string path = directory + "/" + name;

    std::vector<std::size_t> live;
    live.reserve(n_owned);
    for (std::size_t i = 0; i < n_owned; ++i)
      if (P.kind[i] != gone)
        live.push_back(i);
    const std::size_t  n = live.size();
    std::vector<float>        pos(3 * n), vel(3 * n), rho(n), p(n), nu(n), dw(n), ds(n);
    std::vector<std::int64_t> kind(n), id(n), cells(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t i = live[k];
        // 2D: (x, z) -> (x, z, 0): ParaView's default view (along -z) then
        // shows the vertical plane; 3D as it is (z up)
        for (int d = 0; d < 3; ++d)
          {
            pos[3 * k + d] = d < dim ? static_cast<float>(P.x[d][i]) : 0.f;
            vel[3 * k + d] = d < dim ? static_cast<float>(P.v[d][i]) : 0.f;
          }
        rho[k]  = static_cast<float>(P.rho[i]);
        p[k]    = static_cast<float>(P.p[i]);
        kind[k] = P.kind[i];
        id[k]   = static_cast<std::int64_t>(P.id[i]);
        nu[k]   = static_cast<float>(P.nu_les[i]);
        dw[k]   = static_cast<float>(P.wall_distance[i]);
        ds[k]   = static_cast<float>(P.surface_distance[i]);
      }
    unsigned long long local = n, offset = 0, total = 0;
    MPI_Exscan(&local, &offset, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    if (rank == 0)
      offset = 0;
    MPI_Allreduce(&local, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);

    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
#ifdef H5_HAVE_PARALLEL
    H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
#else
    if (size > 1)
      throw std::runtime_error("HDF5 is not the MPI-parallel build: install libhdf5-openmpi-dev");
#endif
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
    H5Pclose(access);
    if (file < 0)
      throw std::runtime_error("HDF5: cannot create " + path);
    write_dataset(file, "/position", pos, n, offset, total, 3);
    write_dataset(file, "/velocity", vel, n, offset, total, 3);
    write_dataset(file, "/density", rho, n, offset, total, 1);
    write_dataset(file, "/pressure", p, n, offset, total, 1);
    write_dataset(file, "/kind", kind, n, offset, total, 1);
    write_dataset(file, "/id", id, n, offset, total, 1);
    // one vertex cell per particle (the Polyvertex connectivity)
    for (std::size_t k = 0; k < n; ++k)
      cells[k] = static_cast<std::int64_t>(offset + k);
    write_dataset(file, "/cells", cells, n, offset, total, 1);
    write_dataset(file, "/eddy_viscosity", nu, n, offset, total, 1);
    write_dataset(file, "/wall_distance", dw, n, offset, total, 1);
    write_dataset(file, "/surface_distance", ds, n, offset, total, 1);
    H5Fclose(file);

    series.push_back({time, name, static_cast<std::size_t>(total)});
    if (rank == 0)
      write_xdmf(directory);
  }

  void ParticleFieldWriter::write_xdmf(const std::string &directory) const
  {
    const std::string path = directory + "/particles.xmf";
    const std::string tmp  = path + ".tmp";
    {
      std::ofstream x(tmp);
      x << "<?xml version=\"1.0\" ?>\n"
        << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
        << "<Xdmf Version=\"3.0\">\n"
        << "  <Domain>\n"
        << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
      for (const auto &e : series)
        {
          auto item = [&](const char *set, const int cols, const bool integer = false) {
            x << "          <DataItem Dimensions=\"" << e.n;
            if (cols > 1)
              x << " " << cols;
            x << "\" NumberType=\"" << (integer ? "Int\" Precision=\"8" : "Float\" Precision=\"4")
              << "\" Format=\"HDF\">" << e.file << ":" << set << "</DataItem>\n";
          };
          x << "      <Grid Name=\"particles\" GridType=\"Uniform\">\n"
            << "        <Time Value=\"" << e.time << "\"/>\n"
            // with its connectivity and NumberOfElements ParaView's XDMF 3
            // reader makes one vertex cell per particle (with only
            // Dimensions it made none, and the default view drew nothing)
            << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n
            << "\" NodesPerElement=\"1\">\n";
          item("/cells", 1, true);
          x << "        </Topology>\n"
            << "        <Geometry GeometryType=\"XYZ\">\n";
          item("/position", 3);
          x << "        </Geometry>\n";
          // name, type, columns, unit
          const char *attributes[][3] = {{"velocity", "Vector", "m/s"},
                                         {"density", "Scalar", "kg/m^3"},
                                         {"pressure", "Scalar", "Pa"},
                                         {"kind", "Scalar",
                                          "0 fluid, 1 wall, 3 inlet, 4 outlet, 5 dormant inlet"},
                                         {"id", "Scalar", "1"},
                                         {"eddy_viscosity", "Scalar", "m^2/s"},
                                         // W6 (Outer layer model = mixing-length)
                                         {"wall_distance", "Scalar", "m; 1e30 = not known"},
                                         {"surface_distance", "Scalar", "m; 1e30 = not known"}};
          for (const auto &a : attributes)
            {
              x << "        <Attribute Name=\"" << a[0] << "\" AttributeType=\"" << a[1]
                << "\" Center=\"Node\">\n"
                << "          <Information Name=\"units\" Value=\"" << a[2] << "\"/>\n";
              const std::string name = a[0];
              item(("/" + name).c_str(), std::string(a[1]) == "Vector" ? 3 : 1,
                   name == "kind" || name == "id");
              x << "        </Attribute>\n";
            }
          x << "      </Grid>\n";
        }
      x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    }
    std::filesystem::rename(tmp, path);
  }

  template void ParticleFieldWriter::write<2>(const std::string &, double, const ParticleSet<2> &,
                                             std::size_t, MPI_Comm);
  template void ParticleFieldWriter::write<3>(const std::string &, double, const ParticleSet<3> &,
                                             std::size_t, MPI_Comm);
} // namespace tsunamix::sph
