#pragma once
/// @file binary_io.h  Raw binary (de)serialisation helpers for checkpoints.
#include <cstdint>
#include <istream>
#include <ostream>
#include <vector>

#include "common/errors.h"

namespace tsunamix::binary
{
  template <typename T>
  void put(std::ostream &o, const T &v)
  {
    o.write(reinterpret_cast<const char *>(&v), sizeof(T));
  }

  template <typename T>
  void get(std::istream &i, T &v)
  {
    i.read(reinterpret_cast<char *>(&v), sizeof(T));
    if (!i)
      throw InputError("checkpoint: truncated or corrupt file");
  }

  template <typename T>
  void put_vector(std::ostream &o, const std::vector<T> &v)
  {
    const std::uint64_t n = v.size();
    put(o, n);
    o.write(reinterpret_cast<const char *>(v.data()), n * sizeof(T));
  }

  template <typename T>
  void get_vector(std::istream &i, std::vector<T> &v)
  {
    std::uint64_t n = 0;
    get(i, n);
    if (n > (std::uint64_t(1) << 34))
      throw InputError("checkpoint: corrupt array size");
    v.resize(n);
    i.read(reinterpret_cast<char *>(v.data()), n * sizeof(T));
    if (!i)
      throw InputError("checkpoint: truncated or corrupt file");
  }
} // namespace tsunamix::binary
