#include "sph/decomposition.h"

#include <zoltan.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tsunamix::sph
{
  namespace
  {
    struct QueryData
    {
      const std::vector<std::array<double, 3>> *x;
      const std::vector<float>                 *w;
      const std::vector<std::uint64_t>         *id;
      int                                       dim;
    };

    int n_objects(void *data, int *ierr)
    {
      *ierr = ZOLTAN_OK;
      return static_cast<int>(static_cast<QueryData *>(data)->x->size());
    }

    void object_list(void *data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int wdim,
                     float *weights, int *ierr)
    {
      const auto &q = *static_cast<QueryData *>(data);
      for (std::size_t i = 0; i < q.x->size(); ++i)
        {
          gids[i] = static_cast<ZOLTAN_ID_TYPE>((*q.id)[i]);
          lids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
          if (wdim > 0)
            weights[i] = (*q.w)[i];
        }
      *ierr = ZOLTAN_OK;
    }

    int n_geometry(void *data, int *ierr)
    {
      *ierr = ZOLTAN_OK;
      return static_cast<QueryData *>(data)->dim;
    }

    void geometry(void *data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int n_dim,
                  double *out, int *ierr)
    {
      const auto &q = *static_cast<QueryData *>(data);
      for (int k = 0; k < n; ++k)
        for (int d = 0; d < n_dim; ++d)
          out[k * n_dim + d] = (*q.x)[lids[k]][d];
      *ierr = ZOLTAN_OK;
    }

    void check(const int rc, const char *what)
    {
      if (rc != ZOLTAN_OK && rc != ZOLTAN_WARN)
        throw std::runtime_error(std::string("Zoltan: ") + what + " failed");
    }
  } // namespace

  Decomposition::Decomposition(MPI_Comm c, const int d, const double tolerance)
    : comm(c)
    , dim(d)
  {
    MPI_Comm_rank(comm, &my_rank);
    MPI_Comm_size(comm, &size);
    float version = 0;
    check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    zz = Zoltan_Create(comm);
    Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
    Zoltan_Set_Param(zz, "LB_METHOD", "RCB");
    Zoltan_Set_Param(zz, "NUM_GID_ENTRIES", "1");
    Zoltan_Set_Param(zz, "NUM_LID_ENTRIES", "1");
    Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", "1");
    Zoltan_Set_Param(zz, "RETURN_LISTS", "EXPORT");
    Zoltan_Set_Param(zz, "KEEP_CUTS", "1"); // for box and point queries
    Zoltan_Set_Param(zz, "RCB_REUSE", "1"); // incremental: start from the last cuts
    Zoltan_Set_Param(zz, "IMBALANCE_TOL", std::to_string(tolerance).c_str());
  }

  Decomposition::~Decomposition()
  {
    Zoltan_Destroy(&zz);
  }

  std::vector<int> Decomposition::partition(const std::vector<std::array<double, 3>> &x,
                                            const std::vector<float> &w,
                                            const std::vector<std::uint64_t> &id)
  {
    QueryData q{&x, &w, &id, dim};
    Zoltan_Set_Num_Obj_Fn(zz, n_objects, &q);
    Zoltan_Set_Obj_List_Fn(zz, object_list, &q);
    Zoltan_Set_Num_Geom_Fn(zz, n_geometry, &q);
    Zoltan_Set_Geom_Multi_Fn(zz, geometry, &q);
    int           changes = 0, n_gid = 0, n_lid = 0, n_import = 0, n_export = 0;
    ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr,
                  export_lids = nullptr;
    int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr,
        *export_parts = nullptr;
    check(Zoltan_LB_Partition(zz, &changes, &n_gid, &n_lid, &n_import, &import_gids,
                              &import_lids, &import_procs, &import_parts, &n_export,
                              &export_gids, &export_lids, &export_procs, &export_parts),
          "Zoltan_LB_Partition");
    std::vector<int> destination(x.size(), my_rank);
    for (int k = 0; k < n_export; ++k)
      destination[export_lids[k]] = export_procs[k];
    Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
    Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
    return destination;
  }

  int Decomposition::owner(const std::array<double, 3> &x) const
  {
    double p[3] = {x[0], x[1], x[2]};
    int    proc = -1;
    check(Zoltan_LB_Point_Assign(zz, p, &proc), "Zoltan_LB_Point_Assign");
    return proc;
  }

  void Decomposition::set_part_sizes(const std::vector<float> &fractions)
  {
    std::vector<int>   ids(fractions.size()), idx(fractions.size(), 0);
    std::vector<float> f(fractions);
    std::iota(ids.begin(), ids.end(), 0);
    check(Zoltan_LB_Set_Part_Sizes(zz, 1, static_cast<int>(f.size()), ids.data(), idx.data(),
                                   f.data()),
          "Zoltan_LB_Set_Part_Sizes");
  }

  std::pair<std::array<double, 3>, std::array<double, 3>> Decomposition::box(const int r) const
  {
    std::array<double, 3> lo, hi;
    int                   nd = 0;
    check(Zoltan_RCB_Box(zz, r, &nd, &lo[0], &lo[1], &lo[2], &hi[0], &hi[1], &hi[2]),
          "Zoltan_RCB_Box");
    return {lo, hi};
  }

  namespace
  {
    /// Bytes of one particle's full state (every field).
    template <int dim>
    std::size_t record_size(const ParticleSet<dim> &P)
    {
      std::size_t b = 0;
      P.for_each_field([&](const auto &field) {
        b += sizeof(typename std::remove_reference_t<decltype(field)>::value_type);
      });
      return b;
    }

    /// Full state of the particles @p order[k], one record after another.
    template <int dim>
    std::vector<char> pack(const ParticleSet<dim> &P, const std::vector<std::uint32_t> &order)
    {
      const std::size_t rec = record_size(P);
      std::vector<char> out(order.size() * rec);
      std::size_t       offset = 0;
      P.for_each_field([&](const auto &field) {
        using T                 = typename std::remove_reference_t<decltype(field)>::value_type;
        const std::size_t n     = order.size();
        char *const       base  = out.data() + offset;
        for (std::size_t k = 0; k < n; ++k)
          std::memcpy(base + k * rec, &field[order[k]], sizeof(T));
        offset += sizeof(T);
      });
      return out;
    }

    /// Append @p n records of @p in to @p P, starting at index @p at.
    template <int dim>
    void unpack(ParticleSet<dim> &P, const char *in, const std::size_t n, const std::size_t at)
    {
      const std::size_t rec    = record_size(P);
      std::size_t       offset = 0;
      P.for_each_field([&](auto &field) {
        using T = typename std::remove_reference_t<decltype(field)>::value_type;
        field.resize(at + n);
        for (std::size_t k = 0; k < n; ++k)
          std::memcpy(&field[at + k], in + k * rec + offset, sizeof(T));
        offset += sizeof(T);
      });
    }

    /// Whole particle records: @p count[r] records of @p out go to rank r;
    /// returns the received records (in source-rank order) and their counts.
    /// With @p neighbours (non-null) only those ranks may send or receive
    /// (point-to-point, O(neighbours)); else one MPI_Alltoall(v) (O(P)).
    std::vector<char> exchange_records(const std::vector<char> &out, const std::vector<int> &count,
                                       std::vector<int> &received, const std::size_t rec,
                                       MPI_Comm comm, const std::vector<int> *neighbours)
    {
      const int size = static_cast<int>(count.size());
      received.assign(size, 0);
      std::vector<int> so(size), ro(size);
      int me = 0;
      MPI_Comm_rank(comm, &me);
      if (neighbours)
        {
          received[me] = count[me]; // what stays here
          std::vector<MPI_Request> req;
          for (const int r : *neighbours)
            {
              req.emplace_back();
              MPI_Irecv(&received[r], 1, MPI_INT, r, 78, comm, &req.back());
            }
          for (const int r : *neighbours)
            {
              req.emplace_back();
              MPI_Isend(&count[r], 1, MPI_INT, r, 78, comm, &req.back());
            }
          MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
        }
      else
        MPI_Alltoall(count.data(), 1, MPI_INT, received.data(), 1, MPI_INT, comm);
      int s_off = 0, r_off = 0;
      std::vector<int> sc(size), rc(size);
      for (int r = 0; r < size; ++r)
        {
          sc[r] = count[r] * static_cast<int>(rec);
          rc[r] = received[r] * static_cast<int>(rec);
          so[r] = s_off;
          ro[r] = r_off;
          s_off += sc[r];
          r_off += rc[r];
        }
      std::vector<char> in(r_off);
      if (neighbours)
        {
          if (sc[me] > 0)
            std::memcpy(in.data() + ro[me], out.data() + so[me], sc[me]);
          std::vector<MPI_Request> req;
          for (const int r : *neighbours)
            if (rc[r] > 0)
              {
                req.emplace_back();
                MPI_Irecv(in.data() + ro[r], rc[r], MPI_BYTE, r, 79, comm, &req.back());
              }
          for (const int r : *neighbours)
            if (sc[r] > 0)
              {
                req.emplace_back();
                MPI_Isend(out.data() + so[r], sc[r], MPI_BYTE, r, 79, comm, &req.back());
              }
          MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
        }
      else
        MPI_Alltoallv(out.data(), sc.data(), so.data(), MPI_BYTE, in.data(), rc.data(),
                      ro.data(), MPI_BYTE, comm);
      return in;
    }
  } // namespace

  void Halo::setup(std::vector<std::vector<std::uint32_t>> s, MPI_Comm c,
                   const std::vector<int> *neighbour_ranks)
  {
    comm   = c;
    sparse = neighbour_ranks != nullptr;
    neighbours.clear();
    if (sparse)
      neighbours = *neighbour_ranks;
    int size = 1;
    MPI_Comm_size(comm, &size);
    send = std::move(s);
    send.resize(size);
    recv.assign(size, {}); // filled by append_ghosts
  }

  template <int dim>
  void Halo::append_ghosts(ParticleSet<dim> &P)
  {
    const int                  size    = static_cast<int>(send.size());
    const std::size_t          n_owned = P.size();
    std::vector<std::uint32_t> order;
    std::vector<int>           count(size);
    for (int r = 0; r < size; ++r)
      {
        count[r] = static_cast<int>(send[r].size());
        order.insert(order.end(), send[r].begin(), send[r].end());
      }
    const std::size_t rec = record_size(P);
    std::vector<int>  received;
    const auto        in = exchange_records(pack(P, order), count, received, rec, comm,
                                                sparse ? &neighbours : nullptr);
    unpack(P, in.data(), in.size() / rec, n_owned);
    bytes_sent += static_cast<double>(order.size() * rec);
    std::size_t next = n_owned;
    for (int r = 0; r < size; ++r)
      {
        recv[r].resize(received[r]);
        for (auto &i : recv[r])
          i = static_cast<std::uint32_t>(next++);
      }
  }

  void Halo::update(const std::vector<double *> &fields)
  {
    const std::size_t nf   = fields.size();
    const int         size = static_cast<int>(send.size());
    std::size_t       ns = 0, nr = 0;
    for (int r = 0; r < size; ++r)
      {
        ns += send[r].size();
        nr += recv[r].size();
      }
    send_buffer.resize(ns * nf);
    recv_buffer.resize(nr * nf);
    std::vector<MPI_Request> requests;
    std::size_t              ro = 0;
    for (int r = 0; r < size; ++r)
      if (!recv[r].empty())
        {
          requests.emplace_back();
          MPI_Irecv(recv_buffer.data() + ro, static_cast<int>(recv[r].size() * nf), MPI_DOUBLE, r,
                    77, comm, &requests.back());
          ro += recv[r].size() * nf;
        }
    std::size_t so = 0;
    for (int r = 0; r < size; ++r)
      if (!send[r].empty())
        {
          double *b = send_buffer.data() + so;
          for (const auto i : send[r])
            for (std::size_t f = 0; f < nf; ++f)
              *b++ = fields[f][i];
          requests.emplace_back();
          MPI_Isend(send_buffer.data() + so, static_cast<int>(send[r].size() * nf), MPI_DOUBLE,
                    r, 77, comm, &requests.back());
          so += send[r].size() * nf;
        }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    bytes_sent += static_cast<double>(ns * nf * sizeof(double));
    const double *b = recv_buffer.data();
    for (int r = 0; r < size; ++r)
      for (const auto i : recv[r])
        for (std::size_t f = 0; f < nf; ++f)
          fields[f][i] = *b++;
  }

  int Halo::n_neighbours() const
  {
    int n = 0;
    for (std::size_t r = 0; r < send.size(); ++r)
      n += (!send[r].empty() || !recv[r].empty());
    return n;
  }

  template void Halo::append_ghosts<2>(ParticleSet<2> &);
  template void Halo::append_ghosts<3>(ParticleSet<3> &);

  template <int dim>
  void migrate(ParticleSet<dim> &P, const std::vector<int> &destination, MPI_Comm comm,
               const std::vector<int> *neighbours)
  {
    int size = 1;
    MPI_Comm_size(comm, &size);
    const std::size_t n = P.size();
    std::vector<int>  count(size, 0);
    for (std::size_t i = 0; i < n; ++i)
      ++count[destination[i]];
    // stable order by destination
    std::vector<int> fill(size, 0);
    for (int r = 1; r < size; ++r)
      fill[r] = fill[r - 1] + count[r - 1];
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
      order[fill[destination[i]]++] = static_cast<std::uint32_t>(i);
    const std::size_t rec = record_size(P);
    std::vector<int>  received;
    const auto        in = exchange_records(pack(P, order), count, received, rec, comm, neighbours);
    P.resize(0);
    unpack(P, in.data(), in.size() / rec, 0);
  }

  double imbalance(const double local_work, MPI_Comm comm)
  {
    int size = 1;
    MPI_Comm_size(comm, &size);
    double max = 0, sum = 0;
    MPI_Allreduce(&local_work, &max, 1, MPI_DOUBLE, MPI_MAX, comm);
    MPI_Allreduce(&local_work, &sum, 1, MPI_DOUBLE, MPI_SUM, comm);
    return sum > 0 ? max / (sum / size) : 1.0;
  }

  template void migrate<2>(ParticleSet<2> &, const std::vector<int> &, MPI_Comm,
                           const std::vector<int> *);
  template void migrate<3>(ParticleSet<3> &, const std::vector<int> &, MPI_Comm,
                           const std::vector<int> *);
} // namespace tsunamix::sph
