#pragma once
/**
 * @file structure_report.h
 * The structures' post-processing at the end of a run (docs/theory.md,
 * "Structures and loads"): the peaks of forces.csv, raw and filtered, and
 * the design-code checks from design_stations.csv, for summary.json.
 */
#include <array>
#include <cstddef>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/run_parameters.h"

namespace tsunamix::app
{
  class Log;

  /// A plan-view run (Mode = swe, Dimension = 2): structures are holes with 3D
  /// surfaces, their loads whole (N, N m) with the 3D columns.
  bool plan_view(const RunParameters &prm);

  /// The value of largest magnitude of a series (signed) and its time, raw
  /// and filtered.
  struct SeriesPeaks
  {
    double peak = 0, t_peak = 0;
    double filtered_peak = 0, t_filtered_peak = 0;
  };

  /// Peaks of the series @p v at times @p t, the filter a centred moving
  /// average over @p window s (the samples with |t_j - t_i| <= window / 2;
  /// fewer at the ends).
  SeriesPeaks series_peaks(const std::vector<double> &t, const std::vector<double> &v,
                           double window);

  /// Peaks of every column of forces.csv @p file, by structure name:
  /// {"peak_Fx", "t_peak_Fx", "peak_Fx_filtered", ..., "filter", "filter_window"}.
  nlohmann::json structure_peaks(const std::filesystem::path &file, double window);

  /// Over a design station's series of depth @p h and discharge @p q:
  /// h_max and (h u^2)_max = (q^2 / h)_max (where h > 1 mm).
  struct StationMaxima
  {
    double h_max = 0, hu2_max = 0;
  };
  StationMaxima station_maxima(const std::vector<double> &h, const std::vector<double> &q);

  /// The quasi-steady load: the mean of @p fx over the second half of the
  /// time after |fx| first exceeds 5 % of |@p filtered_peak| (0 if never).
  double quasi_steady(const std::vector<double> &t, const std::vector<double> &fx,
                      double filtered_peak);

  /// The design-code forces on a width @p B across the flow (N; per metre: B = 1).
  struct DesignForces
  {
    double hydrostatic = 0;  ///< F_h = 1/2 rho g h_max^2 B,     FEMA P-646 (2019) eq. 6-4
    double hydrodynamic = 0; ///< F_d = 1/2 rho C_d B (h u^2)_max, FEMA P-646 eq. 6-7
    double surge = 0;        ///< F_s = 4.5 rho g h_max^2 B,     FEMA P-646 eq. 6-10
  };
  DesignForces design_forces(double rho, double g, double drag_coefficient, double B,
                             const StationMaxima &m);

  /**
   * Design checks of every structure from the output directory's
   * design_stations.csv and forces.csv, beside the simulated peaks in
   * @p peaks (from structure_peaks; each structure's entry gains
   * "design_checks"). Logs one line per structure. Returns the checks by name.
   */
  nlohmann::json design_checks(const std::filesystem::path &out_dir, const RunParameters &prm,
                               const std::vector<std::array<double, 6>> &boxes,
                               nlohmann::json &peaks, Log &log);
} // namespace tsunamix::app
