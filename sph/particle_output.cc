#include "sph/particle_output.h"

#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tsunamix::sph
{
  namespace
  {
    void write_dataset(const hid_t file, const char *name, const std::vector<float> &data,
                       const hsize_t rows, const hsize_t cols)
    {
      hsize_t     dims[2] = {rows, cols};
      const hid_t space   = H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr);
      const hid_t set     = H5Dcreate2(file, name, H5T_IEEE_F32LE, space, H5P_DEFAULT,
                                       H5P_DEFAULT, H5P_DEFAULT);
      if (set < 0)
        throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
      if (rows > 0)
        H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      H5Dclose(set);
      H5Sclose(space);
    }
  } // namespace

  template <int dim>
  void ParticleFieldWriter::write(const std::string &directory, const double time,
                                  const ParticleSet<dim> &P)
  {
    std::filesystem::create_directories(directory);
    char name[64];
    std::snprintf(name, sizeof(name), "particles_%06zu.h5", series.size());
    const std::string path = directory + "/" + name;

    std::vector<std::size_t> live;
    live.reserve(P.size());
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] != gone)
        live.push_back(i);
    const std::size_t  n = live.size();
    std::vector<float> pos(3 * n), vel(3 * n), rho(n), p(n), kind(n), id(n), nu(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        const std::size_t i = live[k];
        // 2D: (x, z) -> (x, 0, z)
        pos[3 * k + 0] = static_cast<float>(P.x[0][i]);
        pos[3 * k + 1] = dim == 3 ? static_cast<float>(P.x[1][i]) : 0.f;
        pos[3 * k + 2] = static_cast<float>(P.x[dim - 1][i]);
        vel[3 * k + 0] = static_cast<float>(P.v[0][i]);
        vel[3 * k + 1] = dim == 3 ? static_cast<float>(P.v[1][i]) : 0.f;
        vel[3 * k + 2] = static_cast<float>(P.v[dim - 1][i]);
        rho[k]         = static_cast<float>(P.rho[i]);
        p[k]           = static_cast<float>(P.p[i]);
        kind[k]        = static_cast<float>(P.kind[i]);
        id[k]          = static_cast<float>(P.id[i]);
        nu[k]          = static_cast<float>(P.nu_les[i]);
      }
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
      throw std::runtime_error("HDF5: cannot create " + path);
    write_dataset(file, "/position", pos, n, 3);
    write_dataset(file, "/velocity", vel, n, 3);
    write_dataset(file, "/density", rho, n, 1);
    write_dataset(file, "/pressure", p, n, 1);
    write_dataset(file, "/kind", kind, n, 1);
    write_dataset(file, "/id", id, n, 1);
    write_dataset(file, "/eddy_viscosity", nu, n, 1);
    H5Fclose(file);

    series.push_back({time, name, n});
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
          auto item = [&](const char *set, const int cols) {
            x << "          <DataItem Dimensions=\"" << e.n;
            if (cols > 1)
              x << " " << cols;
            x << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << e.file << ":"
              << set << "</DataItem>\n";
          };
          x << "      <Grid Name=\"particles\" GridType=\"Uniform\">\n"
            << "        <Time Value=\"" << e.time << "\"/>\n"
            << "        <Topology TopologyType=\"Polyvertex\" Dimensions=\"" << e.n
            << "\" NodesPerElement=\"1\"/>\n"
            << "        <Geometry GeometryType=\"XYZ\">\n";
          item("/position", 3);
          x << "        </Geometry>\n";
          const char *vectors[] = {"velocity"};
          for (const char *v : vectors)
            {
              x << "        <Attribute Name=\"" << v
                << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
              item((std::string("/") + v).c_str(), 3);
              x << "        </Attribute>\n";
            }
          const char *scalars[] = {"density", "pressure", "kind", "id", "eddy_viscosity"};
          for (const char *s : scalars)
            {
              x << "        <Attribute Name=\"" << s
                << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
              item((std::string("/") + s).c_str(), 1);
              x << "        </Attribute>\n";
            }
          x << "      </Grid>\n";
        }
      x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    }
    std::filesystem::rename(tmp, path);
  }

  template void ParticleFieldWriter::write<2>(const std::string &, double, const ParticleSet<2> &);
  template void ParticleFieldWriter::write<3>(const std::string &, double, const ParticleSet<3> &);
} // namespace tsunamix::sph
