#pragma once
// A solver for the driver's unit tests (test_driver_*.cc): the depth and
// discharge are functions of (x, t) that the test chooses, the state a few
// numbers, the checkpoint those numbers.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "common/binary_io.h"
#include "common/solver.h"

namespace tsunamix::driver_test
{
  class FakeSolver : public Solver
  {
  public:
    std::function<double(double x, double t)> depth     = [](double, double) { return 0.0; };
    std::function<double(double x, double t)> discharge = [](double, double) { return 0.0; };
    double                                    t         = 0;
    double                                    dt        = 0.01;
    WorkCounters                              counters;
    std::vector<std::array<double, 6>>        boxes;
    std::vector<std::array<double, 6>>        loads;

    void prepare() override {}
    double time() const override { return t; }
    double stable_time_step() override { return dt; }
    void advance(const double step) override
    {
      t += step;
      ++counters.steps;
    }
    std::vector<double> depths(const std::vector<double> &x) const override
    {
      std::vector<double> h;
      for (const double xi : x)
        h.push_back(depth(xi, t));
      return h;
    }
    std::vector<double> discharges(const std::vector<double> &x) const override
    {
      std::vector<double> q;
      for (const double xi : x)
        q.push_back(discharge(xi, t));
      return q;
    }
    double front_position() const override { return 2.0 * t; }
    double spacing = 0.1; ///< what probe_spacing() reports, m
    bool   vertical = true;
    double probe_spacing() const override { return spacing; }
    bool   has_vertical_structure() const override { return vertical; }
    MassBalance mass_balance() const override { return {1.0, 1.0 - t, t, 0.0}; }
    std::vector<std::array<double, 6>> structure_loads() const override { return loads; }
    std::vector<std::array<double, 6>> structure_boxes() const override { return boxes; }
    void write_fields(const std::string &) override {}
    nlohmann::json sizes() const override { return {{"particles", 3}}; }
    const WorkCounters &work() const override { return counters; }
    void save_checkpoint(std::ostream &out) const override
    {
      binary::put(out, t);
      binary::put(out, dt);
    }
    void load_checkpoint(std::istream &in) override
    {
      binary::get(in, t);
      binary::get(in, dt);
    }
  };

  /// A fresh, empty directory under the system's temporary directory.
  inline std::filesystem::path fresh_directory(const std::string &name)
  {
    const auto dir = std::filesystem::temp_directory_path() / ("tsunamix_" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
  }
} // namespace tsunamix::driver_test
