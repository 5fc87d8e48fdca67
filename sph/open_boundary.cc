#include "sph/open_boundary.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/errors.h"

namespace tsunamix::sph
{
  SectionState Characteristics::inlet_state(const SectionState &prescribed,
                                            const SectionState &fluid, const double g)
  {
    const double cp = std::sqrt(g * std::max(prescribed.h, 0.0));
    // supercritical inflow, or nothing downstream to take the outgoing
    // invariant from: impose both
    if (prescribed.U >= cp || !(fluid.h > 0))
      return prescribed;
    const double R_plus  = prescribed.U + 2.0 * cp;
    const double R_minus = fluid.U - 2.0 * std::sqrt(g * fluid.h);
    const double c       = std::max(0.0, 0.25 * (R_plus - R_minus));
    return {c * c / g, 0.5 * (R_plus + R_minus)};
  }

  SectionState Characteristics::inlet_discharge(const double q, const double supercritical_depth,
                                                const SectionState &fluid, const double g)
  {
    const double hs = supercritical_depth;
    const bool   sup = hs > 0 && q / hs >= std::sqrt(g * hs);
    if (!(fluid.h > 0) || q < 0)
      return {hs, hs > 0 ? q / hs : 0.0};
    if (sup)
      return {hs, q / hs};
    const double R_minus = fluid.U - 2.0 * std::sqrt(g * fluid.h);
    // f(h) = q / h - 2 sqrt(g h) - R-: decreasing; the subcritical root lies
    // above the critical depth h_c = (q^2 / g)^(1/3)
    auto         f  = [&](const double h) { return q / h - 2.0 * std::sqrt(g * h) - R_minus; };
    const double hc = std::cbrt(q * q / g);
    double       lo = std::max(hc, 1e-12);
    if (f(lo) <= 0)
      return {hc > 0 ? hc : hs, hc > 0 ? q / hc : 0.0}; // no subcritical root: critical flow
    double hi = std::max(2.0 * lo, fluid.h);
    for (int k = 0; k < 200 && f(hi) > 0; ++k)
      hi *= 2;
    for (int k = 0; k < 200; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0 ? lo : hi) = mid;
      }
    const double h = 0.5 * (lo + hi);
    return {h, q / h};
  }

  SectionState Characteristics::outlet_state(const SectionState &fluid,
                                             const SectionState &reference, const double g)
  {
    if (!(fluid.h > 0))
      return {0.0, 0.0};
    const double cf = std::sqrt(g * fluid.h);
    if (fluid.U >= cf)
      return fluid; // supercritical outflow: both characteristics leave
    const double R_plus  = fluid.U + 2.0 * cf;
    const double R_minus = reference.U - 2.0 * std::sqrt(g * std::max(reference.h, 0.0));
    const double c       = std::max(0.0, 0.25 * (R_plus - R_minus));
    return {c * c / g, 0.5 * (R_plus + R_minus)};
  }

  double profile_velocity(const VelocityProfile p, const double z, const double h, const double U,
                          const double z0)
  {
    if (!(h > 0))
      return U;
    switch (p)
      {
        case VelocityProfile::uniform:
          return U;
        case VelocityProfile::power_one_seventh:
          // depth mean of (z/h)^(1/7) is 7/8
          return U * (8.0 / 7.0) * std::pow(std::clamp(z / h, 0.0, 1.0), 1.0 / 7.0);
        case VelocityProfile::log_law:
          {
            // u = (u_tau / kappa) ln(z / z0), depth mean (u_tau / kappa)(ln(h / z0) - 1)
            const double zz   = std::max(z, z0);
            const double mean = std::log(std::max(h / z0, 2.0 * M_E)) - 1.0;
            return U * std::log(zz / z0) / mean;
          }
      }
    return U;
  }

  namespace
  {
    double interpolate(const std::vector<double> &t, const std::vector<double> &v,
                       const double time, const double fallback)
    {
      if (v.empty())
        return fallback;
      if (time <= t.front())
        return v.front();
      if (time >= t.back())
        return v.back();
      const auto   it = std::upper_bound(t.begin(), t.end(), time);
      const auto   k  = static_cast<std::size_t>(it - t.begin());
      const double w  = (time - t[k - 1]) / (t[k] - t[k - 1]);
      return (1 - w) * v[k - 1] + w * v[k];
    }
  } // namespace

  void InflowData::read_hydrograph(const std::string &file)
  {
    const std::string where = "Inflow/Hydrograph file = '" + file + "'";
    std::ifstream     in(file);
    if (!in)
      throw InputError(where + ": cannot open the file");
    std::string line;
    if (!std::getline(in, line))
      throw InputError(where + ": the file is empty (expected a header 't,depth,velocity' or "
                               "a subset of t, depth, velocity, discharge)");
    std::vector<std::string> names;
    {
      std::stringstream s(line);
      std::string       n;
      while (std::getline(s, n, ','))
        {
          n.erase(0, n.find_first_not_of(" \t\r"));
          n.erase(n.find_last_not_of(" \t\r") + 1);
          names.push_back(n);
        }
    }
    if (names.empty() || names[0] != "t")
      throw InputError(where + ": the header must start with 't' (then any of depth, velocity, "
                               "discharge), found '" + line + "'");
    std::vector<std::vector<double> *> col{&t};
    for (std::size_t k = 1; k < names.size(); ++k)
      {
        if (names[k] == "depth")
          col.push_back(&h);
        else if (names[k] == "velocity")
          col.push_back(&u);
        else if (names[k] == "discharge")
          col.push_back(&q);
        else
          throw InputError(where + ": unknown column '" + names[k] +
                           "' (allowed: t, depth, velocity, discharge)");
      }
    int row = 1;
    while (std::getline(in, line))
      {
        ++row;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#')
          continue;
        std::stringstream s(line);
        std::string       cell;
        std::size_t       k = 0;
        while (std::getline(s, cell, ','))
          {
            if (k >= col.size())
              throw InputError(where + ": line " + std::to_string(row) + " has more values than "
                                                                         "the header");
            char        *end = nullptr;
            const double v   = std::strtod(cell.c_str(), &end);
            if (end == cell.c_str() || !std::isfinite(v))
              throw InputError(where + ": line " + std::to_string(row) + ": '" + cell +
                               "' is not a number");
            col[k++]->push_back(v);
          }
        if (k != col.size())
          throw InputError(where + ": line " + std::to_string(row) + " has " +
                           std::to_string(k) + " values, the header " +
                           std::to_string(col.size()));
      }
    if (t.size() < 1)
      throw InputError(where + ": no data rows");
    for (std::size_t k = 1; k < t.size(); ++k)
      if (!(t[k] > t[k - 1]))
        throw InputError(where + ": times must increase (line " + std::to_string(k + 2) + ")");
    for (const double v : h)
      if (!(v >= 0))
        throw InputError(where + ": a depth is negative");
    if (type == discharge && q.empty())
      throw InputError(where + ": Inflow/Type = discharge needs a 'discharge' column");
  }

  double InflowData::depth_at(const double time) const { return interpolate(t, h, time, depth); }
  double InflowData::velocity_at(const double time) const
  {
    return interpolate(t, u, time, velocity);
  }
  double InflowData::discharge_at(const double time) const
  {
    return interpolate(t, q, time, discharge_q);
  }
} // namespace tsunamix::sph
