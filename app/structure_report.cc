#include "app/structure_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "app/csv.h"
#include "app/run_log.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace tsunamix::app
{
  bool plan_view(const RunParameters &prm) { return prm.mode == Mode::swe && prm.dimension == 2; }

  SeriesPeaks series_peaks(const std::vector<double> &t, const std::vector<double> &v,
                           const double window)
  {
    const std::size_t n = t.size();
    // prefix sums for the moving average
    std::vector<double> sum(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      sum[i + 1] = sum[i] + v[i];
    SeriesPeaks p;
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 0; i < n; ++i)
      {
        if (std::abs(v[i]) > std::abs(p.peak))
          p.peak = v[i], p.t_peak = t[i];
        while (t[lo] < t[i] - 0.5 * window - 1e-12)
          ++lo;
        while (hi < n && t[hi] <= t[i] + 0.5 * window + 1e-12)
          ++hi;
        const double f = (sum[hi] - sum[lo]) / static_cast<double>(hi - lo);
        if (std::abs(f) > std::abs(p.filtered_peak))
          p.filtered_peak = f, p.t_filtered_peak = t[i];
      }
    return p;
  }

  /// Read back from the file, so a resumed run reports the peaks of the
  /// whole series.
  json structure_peaks(const fs::path &file, const double window)
  {
    json        out     = json::object();
    const auto  csv     = read_columns(file);
    const auto &columns = csv.names;
    const auto &data    = csv.data;
    if (columns.empty())
      return out;
    const auto       &t = data[0];
    const std::size_t n = t.size();
    for (std::size_t k = 1; k < columns.size(); ++k)
      {
        const auto        dot  = columns[k].rfind('.');
        const std::string name = columns[k].substr(0, dot), comp = columns[k].substr(dot + 1);
        const SeriesPeaks p    = series_peaks(t, data[k], window);
        auto &j                           = out[name];
        j["peak_" + comp]                 = n ? json(p.peak) : json(nullptr);
        j["t_peak_" + comp]               = n ? json(p.t_peak) : json(nullptr);
        j["peak_" + comp + "_filtered"]   = n ? json(p.filtered_peak) : json(nullptr);
        j["t_peak_" + comp + "_filtered"] = n ? json(p.t_filtered_peak) : json(nullptr);
        std::ostringstream f;
        f << "centred moving average over " << window << " s";
        j["filter"]        = f.str();
        j["filter_window"] = window;
      }
    return out;
  }

  StationMaxima station_maxima(const std::vector<double> &hs, const std::vector<double> &qs)
  {
    StationMaxima m;
    for (std::size_t i = 0; i < hs.size(); ++i)
      {
        const double h = hs[i], q = qs[i];
        m.h_max = std::max(m.h_max, h);
        if (h > 1e-3)
          m.hu2_max = std::max(m.hu2_max, q * q / h);
      }
    return m;
  }

  double quasi_steady(const std::vector<double> &t, const std::vector<double> &fx,
                      const double fpeak)
  {
    std::size_t i0 = fx.size();
    for (std::size_t i = 0; i < fx.size(); ++i)
      if (std::abs(fx[i]) > 0.05 * std::abs(fpeak))
        {
          i0 = i;
          break;
        }
    if (i0 >= fx.size())
      return 0;
    const double t_half = 0.5 * (t[i0] + t.back());
    double       sum    = 0;
    std::size_t  m      = 0;
    for (std::size_t i = i0; i < fx.size(); ++i)
      if (t[i] >= t_half)
        {
          sum += fx[i];
          ++m;
        }
    return m ? sum / static_cast<double>(m) : 0.0;
  }

  DesignForces design_forces(const double rho, const double g, const double Cd, const double B,
                             const StationMaxima &m)
  {
    const double h_max = m.h_max, hu2_max = m.hu2_max;
    DesignForces f;
    f.hydrostatic  = 0.5 * rho * g * h_max * h_max * B;
    f.hydrodynamic = 0.5 * rho * Cd * B * hu2_max;
    f.surge        = 4.5 * rho * g * h_max * h_max * B;
    return f;
  }

  namespace
  {
    /// The summary.json entry of one structure's design checks.
    json design_entry(const double station_x, const StationMaxima &m, const double B,
                      const double rho, const double Cd, const DesignForces &F,
                      const double peak, const double fpeak, const double quasi)
    {
      return {{"station_x", station_x},
              {"h_max", m.h_max},
              {"hu2_max", m.hu2_max},
              {"width", B},
              {"rho", rho},
              {"drag_coefficient", Cd},
              {"hydrostatic_Fx", F.hydrostatic},
              {"hydrodynamic_Fx", F.hydrodynamic},
              {"surge_Fx", F.surge},
              {"simulated_peak_Fx", peak},
              {"simulated_peak_Fx_filtered", fpeak},
              {"simulated_quasi_steady_Fx", quasi},
              {"sources",
               {{"hydrostatic_Fx", "FEMA P-646 (2019) eq. 6-4: 1/2 rho g h_max^2 B"},
                {"hydrodynamic_Fx", "FEMA P-646 (2019) eq. 6-7, ASCE 7-22 sec. 6.10.2: "
                                    "1/2 rho C_d B (h u^2)_max"},
                {"surge_Fx", "FEMA P-646 (2019) eq. 6-10 (Dames & Moore 1980): "
                             "4.5 rho g h_max^2 B"}}}};
    }
  } // namespace

  /// From the depth h and discharge q at each structure's design station,
  /// h_max and (h u^2)_max over the run, the design-code forces on the
  /// structure's width B across the flow (3D: its y extent; 2D: per metre)
  /// (FEMA P-646 (2019) eqs. 6-4, 6-7 with ASCE 7-22 6.10.2, 6-10 after
  /// Dames & Moore 1980), beside the simulated peak of Fx, its filtered
  /// peak and its quasi-steady value.
  json design_checks(const fs::path &out_dir, const RunParameters &prm,
                     const std::vector<std::array<double, 6>> &boxes, json &peaks, Log &log)
  {
    const auto   D   = read_columns(out_dir / "design_stations.csv");
    const auto   F   = read_columns(out_dir / "forces.csv");
    const auto  &S   = prm.structures;
    const double rho = prm.sph.reference_density, g = prm.sph.gravity, Cd = S.drag_coefficient;
    json         all = json::object();
    for (std::size_t k = 0; k < S.names.size() && k < boxes.size(); ++k)
      {
        const std::string &n  = S.names[k];
        const double       xs = boxes[k][0] - S.design_station_distance;
        if (xs < -prm.dam_break.reservoir_length || xs > prm.dam_break.channel_length)
          log.line("warning: the design station of " + n + " (x = " + std::to_string(xs) +
                   " m) lies outside the domain: its depth reads 0; set "
                   "Structures/Design station distance");
        const auto *const hs = D.find(n + ".h"), *const qs = D.find(n + ".q");
        const auto *const fx = F.find(n + ".Fx"), *const ts = F.find("t");
        if (!hs || !qs || !fx || !ts)
          continue;
        const bool          whole = prm.dimension == 3 || plan_view(prm); // a width B, forces in N
        const double        B     = whole ? boxes[k][4] - boxes[k][1] : 1.0;
        const StationMaxima m     = station_maxima(*hs, *qs);
        const double        peak  = peaks[n].value("peak_Fx", 0.0);
        const double        fpeak = peaks[n].value("peak_Fx_filtered", peak);
        const double        quasi = quasi_steady(*ts, *fx, fpeak);
        const DesignForces  f     = design_forces(rho, g, Cd, B, m);
        const char         *unit  = whole ? " N" : " N/m";
        json j = design_entry(boxes[k][0] - S.design_station_distance, m, B, rho, Cd, f, peak,
                              fpeak, quasi);
        all[n] = j;
        std::ostringstream l;
        l << std::setprecision(4) << "design checks " << n << " (station x = "
          << j["station_x"].get<double>() << " m: h_max " << m.h_max << " m, (h u^2)_max "
          << m.hu2_max << " m^3/s^2, B " << B << " m): hydrostatic " << f.hydrostatic << unit
          << ", hydrodynamic (C_d " << Cd << ") " << f.hydrodynamic << unit << ", surge "
          << f.surge << unit << " | simulated Fx peak " << peak << unit << ", filtered "
          << fpeak << unit << ", quasi-steady " << quasi << unit;
        log.line(l.str());
        peaks[n]["design_checks"] = j;
      }
    return all;
  }
} // namespace tsunamix::app
