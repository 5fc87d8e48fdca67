#pragma once
/**
 * @file exact_sum.h
 * Order-independent sums of particle masses. Each value is truncated to a
 * multiple of 2^-64 and added as a 128-bit integer, so the total does not
 * depend on the order of the additions, hence not on the number of threads
 * or MPI ranks: fluid mass + outflow equals the initial mass exactly, with
 * no round-off, whatever happened in between. (Values up to 2^62 fit, each
 * summand keeps every bit above 2^-64.)
 */
#include <mpi.h>

#include <cmath>
#include <vector>

namespace tsunamix
{
  struct ExactSum
  {
    __int128 v = 0;

    void add(const double x) { v += static_cast<__int128>(std::ldexp(x, 64)); }
    ExactSum &operator+=(const ExactSum &o)
    {
      v += o.v;
      return *this;
    }
    double value() const { return std::ldexp(static_cast<double>(v), -64); }

    /// The sum over all ranks of @p comm (the same on every rank). Collective.
    ExactSum global(MPI_Comm comm) const
    {
      int size = 1;
      MPI_Comm_size(comm, &size);
      std::vector<__int128> all(size);
      MPI_Allgather(&v, sizeof(v), MPI_BYTE, all.data(), sizeof(v), MPI_BYTE, comm);
      ExactSum s;
      for (const auto x : all)
        s.v += x;
      return s;
    }
  };
} // namespace tsunamix
