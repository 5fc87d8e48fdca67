#include "common/coastal.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <tuple>
#include <sstream>

#include "common/errors.h"

namespace tsunamix::coastal
{
  namespace
  {
    std::string trimmed(std::string s)
    {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    }

    /// @p cell as a finite number, or InputError with @p where.
    double number(const std::string &cell, const std::string &where)
    {
      const std::string t = trimmed(cell);
      std::size_t       used = 0;
      double            v    = 0;
      try
        {
          v = std::stod(t, &used);
        }
      catch (const std::exception &)
        {
          used = 0;
        }
      if (t.empty() || used != t.size())
        throw InputError(where + ": '" + t + "' is not a number");
      if (!std::isfinite(v))
        throw InputError(where + ": " + t + " is not finite");
      return v;
    }
  } // namespace

  Table Table::read(const std::string &file, const std::string &parameter,
                    const std::string &first, const std::string &second)
  {
    const std::string header = first + "," + second;
    const std::string where  = "parameter " + parameter + " = '" + file + "'";
    std::ifstream     in(file);
    if (file.empty())
      throw InputError("parameter " + parameter + " is empty: give a CSV file with header " +
                       header);
    if (!in)
      throw InputError(where + ": cannot open the file");
    std::string line;
    int         row = 0;
    // the header: the first line that is neither blank nor a comment
    while (std::getline(in, line))
      {
        ++row;
        if (trimmed(line).empty() || trimmed(line)[0] == '#')
          continue;
        break;
      }
    {
      std::string       h, cell;
      std::stringstream s(line);
      while (std::getline(s, cell, ','))
        h += (h.empty() ? "" : ",") + trimmed(cell);
      if (h != header)
        throw InputError(where + ": the header must be '" + header + "', found '" +
                         trimmed(line) + "'");
    }
    Table t;
    while (std::getline(in, line))
      {
        ++row;
        if (trimmed(line).empty() || trimmed(line)[0] == '#')
          continue;
        const std::string at = where + ", line " + std::to_string(row);
        std::stringstream s(line);
        std::string       c0, c1, rest;
        if (!std::getline(s, c0, ',') || !std::getline(s, c1, ','))
          throw InputError(at + ": expected two values '" + header + "', found '" +
                           trimmed(line) + "'");
        if (std::getline(s, rest) && !trimmed(rest).empty())
          throw InputError(at + ": more than two values ('" + header + "')");
        const double a = number(c0, at), b = number(c1, at);
        if (!t.a.empty() && !(a > t.a.back()))
          throw InputError(at + ": " + first + " = " + number_text(a) +
                           " does not increase (the previous row has " + number_text(t.a.back()) +
                           "); " + first + " must be strictly increasing");
        t.a.push_back(a);
        t.b.push_back(b);
      }
    if (t.a.size() < 2)
      throw InputError(where + ": needs at least two rows of '" + header + "', found " +
                       std::to_string(t.a.size()));
    return t;
  }

  double Table::operator()(const double s) const
  {
    if (s <= a.front())
      return b.front();
    if (s >= a.back())
      return b.back();
    const auto   it = std::upper_bound(a.begin(), a.end(), s);
    const auto   k  = static_cast<std::size_t>(it - a.begin());
    const double w  = (s - a[k - 1]) / (a[k] - a[k - 1]);
    return b[k - 1] + w * (b[k] - b[k - 1]);
  }

  double SolitaryWave::k() const { return std::sqrt(0.75 * height / (depth * depth * depth)); }

  double SolitaryWave::celerity() const { return std::sqrt(gravity * (depth + height)); }

  double SolitaryWave::elevation(const double x, const double t) const
  {
    const double s = 1.0 / std::cosh(k() * (x - crest - celerity() * t));
    return height * s * s;
  }

  double SolitaryWave::velocity(const double x, const double local_depth, const double t) const
  {
    if (!(local_depth > 0))
      return 0.0;
    const double eta = elevation(x, t);
    return celerity() * eta / (local_depth + eta);
  }

  double SolitaryWave::half_length() const { return std::acosh(10.0) / k(); }

  Bed Bed::read(const std::string &file, const int plan_dimension)
  {
    static std::mutex lock;
    static std::map<std::tuple<std::string, int, std::filesystem::file_time_type, std::uintmax_t>, Bed>
                    cache;
    std::error_code ec, ec_size;
    const auto      when = std::filesystem::last_write_time(file, ec); // missing: the reader says so
    const auto      size = std::filesystem::file_size(file, ec_size);
    if (ec_size)
      ec = ec_size;
    const std::lock_guard<std::mutex> guard(lock);
    const auto key = std::make_tuple(file, plan_dimension, when, size);
    if (!ec)
      if (const auto it = cache.find(key); it != cache.end())
        return it->second;
    Bed b;
    b.plan_dimension = plan_dimension;
    if (plan_dimension == 1)
      b.profile = BedProfile::read(file);
    else
      b.surface = BedSurface::read(file);
    if (!ec)
      cache.emplace(key, b);
    return b;
  }


  std::array<double, 2> incoming_wave_state(const double still_depth, const double eta_in,
                                            const double gravity)
  {
    const double h = std::max(0.0, still_depth + eta_in);
    return {h, 2.0 * (std::sqrt(gravity * h) - std::sqrt(gravity * still_depth))};
  }
} // namespace tsunamix::coastal
