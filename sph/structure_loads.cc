#include "sph/structure_loads.h"

#include <istream>
#include <ostream>

#include "common/binary_io.h"

namespace tsunamix::sph
{
  void StructureLoads::set_reference(const std::vector<std::array<double, 3>> &reference)
  {
    reference_ = reference;
    sum_.assign(reference.size(), {});
  }

  void StructureLoads::store(const Partial &partial, const Partial &partial_slow, const bool split)
  {
    const std::size_t n_s = reference_.size();
    if (split)
      slow_.resize(n_s);
    for (std::size_t s = 0; s < n_s; ++s)
      {
        Sums total{};
        for (const auto &t : partial)
          for (int c = 0; c < 6; ++c)
            total[c] += t[s][c];
        if (!partial_slow.empty())
          {
            Sums slow{};
            for (const auto &t : partial_slow)
              for (int c = 0; c < 6; ++c)
                slow[c] += t[s][c];
            slow_[s] = slow;
          }
        if (split)
          for (int c = 0; c < 6; ++c)
            total[c] += slow_[s][c];
        sum_[s] = total;
      }
  }

  std::vector<StructureLoad> StructureLoads::global(MPI_Comm comm) const
  {
    const std::size_t          n_s = sum_.size();
    std::vector<StructureLoad> loads(n_s);
    if (n_s == 0)
      return loads;
    int size = 1;
    MPI_Comm_size(comm, &size);
    // one collective for all: the 128-bit integers of every rank, summed in rank order
    std::vector<__int128> mine(6 * n_s), all(6 * n_s * size);
    for (std::size_t s = 0; s < n_s; ++s)
      for (int c = 0; c < 6; ++c)
        mine[6 * s + c] = sum_[s][c].v;
    MPI_Allgather(mine.data(), static_cast<int>(mine.size() * sizeof(__int128)), MPI_BYTE,
                  all.data(), static_cast<int>(mine.size() * sizeof(__int128)), MPI_BYTE, comm);
    for (std::size_t s = 0; s < n_s; ++s)
      for (int c = 0; c < 6; ++c)
        {
          ExactSum t;
          for (int r = 0; r < size; ++r)
            t.v += all[6 * n_s * r + 6 * s + c];
          (c < 3 ? loads[s].force[c] : loads[s].moment[c - 3]) = t.value();
        }
    return loads;
  }

  void StructureLoads::save_slow(std::ostream &o, MPI_Comm comm) const
  {
    using namespace binary;
    put(o, std::uint64_t(slow_.size()));
    for (const auto &load : slow_)
      for (const auto &c : load)
        put(o, c.global(comm).v);
  }

  void StructureLoads::load_slow(std::istream &in, const bool root)
  {
    using namespace binary;
    std::uint64_t n_slow = 0;
    get(in, n_slow);
    slow_.assign(n_slow, {});
    for (auto &load : slow_)
      for (auto &c : load)
        get(in, c.v);
    if (!root)
      slow_.assign(n_slow, {});
  }
} // namespace tsunamix::sph
