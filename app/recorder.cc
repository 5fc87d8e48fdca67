#include "app/recorder.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>

#include "app/structure_report.h"
#include "common/coastal.h"
#include "common/solver.h"

namespace fs = std::filesystem;

namespace tsunamix::app
{
  namespace
  {
    double next_sample(const std::uint64_t n, const double interval)
    {
      return interval > 0 ? n * interval : std::numeric_limits<double>::infinity();
    }
  } // namespace

  void update_arrival(GaugeState &s, const double h, const double t, const double thresh,
                      const bool first_sample, const std::uint64_t sustained_samples)
  {
    if (h > thresh && !first_sample)
      {
        if (s.n_above == 0)
          {
            // linear interpolation between the last sample below and this one
            const double w = (thresh - s.h_prev) / std::max(h - s.h_prev, 1e-300);
            s.run_start    = s.t_prev + std::clamp(w, 0.0, 1.0) * (t - s.t_prev);
          }
        ++s.n_above;
        if (!s.arrived)
          {
            s.arrived = true;
            s.arrival = s.run_start;
          }
        if (std::isnan(s.sustained) && s.n_above >= sustained_samples)
          s.sustained = s.run_start;
      }
    else
      s.n_above = 0;
    s.h_prev = h;
    s.t_prev = t;
  }

  Recorder::Recorder(Solver &solver, const RunParameters &prm, const fs::path &out_dir,
                     const bool resuming, const bool root)
    : solver(solver)
    , prm(prm)
    , G(prm.gauges)
    , out_dir(out_dir)
    , fields_dir(out_dir / "fields")
    , ckpt_dir(out_dir / "checkpoint")
    , root(root)
    , resuming(resuming)
    , velocity_on(prm.gauges.velocity_interval > 0 && solver.has_vertical_structure())
    , probe_dx(solver.probe_spacing())
    , sustained_samples(std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(
             std::llround(sustained_arrival_hold / prm.gauges.output_interval))))
  {
    state.gauges.resize(G.names.size());
    const bool pc = prm.periodic_channel.enabled; // the period 0 <= x < L
    profile_x0    = pc ? 0.0 : -prm.dam_break.reservoir_length;
    profile_x1    = pc ? prm.periodic_channel.length : prm.dam_break.channel_length;
    if (prm.geometry == Geometry::bathymetry)
      {
        const auto bed = coastal::Bed::read(prm);
        profile_x0     = bed.x_min();
        profile_x1     = bed.x_max();
        for (const double x : G.positions)
          thresholds.push_back(std::max(0.0, prm.waves.still_water_level - bed.z(x, bed.y_centre())) +
                               G.arrival_threshold);
      }
    else
      thresholds.assign(G.names.size(), prm.dam_break.still_water_depth + G.arrival_threshold);
  }

  void Recorder::open_files()
  {
    std::string header = "t";
    for (const auto &n : G.names)
      header += "," + n;
    open(gauges_csv, "gauges.csv", header);
    open(discharge_csv, "discharge.csv", header);
    open(mass_csv, "mass.csv", "t,fluid,inflow,outflow");
    open(front_csv, "front.csv", "t,x_front");
    if (prm.geometry == Geometry::bathymetry)
      open(runup_csv, "runup.csv", "t,x,z");
    open_structure_files();
    velocity_csv.resize(G.names.size());
    if (velocity_on)
      for (std::size_t g = 0; g < G.names.size(); ++g)
        open(velocity_csv[g], "velocity_" + G.names[g] + ".csv", "t,z,u");
  }

  void Recorder::open_structure_files()
  {
    const auto &S = prm.structures;
    if (!S.names.empty())
      {
        std::string h = "t";
        for (const auto &n : S.names)
          for (const char *c : prm.dimension == 3 || plan_view(prm) ?
                                 std::vector<const char *>{"Fx", "Fy", "Fz", "Mx", "My", "Mz"} :
                                 std::vector<const char *>{"Fx", "Fz"})
            h += "," + n + "." + c;
        open(forces_csv, "forces.csv", h);
        // design checks: depth and discharge upstream of each structure
        const auto  boxes = solver.structure_boxes();
        std::string hd    = "t";
        for (std::size_t k = 0; k < S.names.size() && k < boxes.size(); ++k)
          {
            design_x.push_back(boxes[k][0] - S.design_station_distance);
            hd += "," + S.names[k] + ".h," + S.names[k] + ".q";
          }
        open(design_csv, "design_stations.csv", hd);
      }
    if (!S.probe_names.empty())
      {
        std::string h = "t";
        for (const auto &n : S.probe_names)
          h += "," + n;
        open(pressures_csv, "pressures.csv", h);
        for (const auto &q : S.probe_points)
          probe_points.push_back(q.size() == 3 ? std::array<double, 3>{q[0], q[1], q[2]} :
                                                 std::array<double, 3>{q[0], 0.0, q[1]});
      }
  }

  void Recorder::read_checkpoint() { app::read_checkpoint(ckpt_dir, state, solver); }

  void Recorder::sample_gauges(const double t)
  {
    const auto        h  = solver.depths(G.positions);
    const auto        q  = solver.discharges(G.positions);
    const double      xf = solver.front_position();
    const MassBalance mb = solver.mass_balance();
    // collective on every rank (the files are open on rank 0 only)
    const auto &S     = prm.structures;
    const auto  loads = !S.names.empty() ? solver.structure_loads() :
                                           std::vector<std::array<double, 6>>{};
    const auto  pressures = !S.probe_names.empty() ? solver.pressures(probe_points) :
                                                     std::vector<double>{};
    const auto  h_design = design_x.empty() ? std::vector<double>{} : solver.depths(design_x);
    const auto  q_design =
      design_x.empty() ? std::vector<double>{} : solver.discharges(design_x);
    if (root)
      write_rows(t, h, q, xf, mb, loads, pressures, h_design, q_design);
    for (std::size_t g = 0; g < h.size(); ++g)
      update_arrival(state.gauges[g], h[g], t, thresholds[g], state.n_gauge_samples == 0,
                     sustained_samples);
    sample_runup(t);
    ++state.n_gauge_samples;
    if (!state.profile_written && !G.names.empty() && state.gauges.back().arrived)
      write_profile(t);
  }

  void Recorder::sample_runup(const double t)
  {
    if (prm.geometry != Geometry::bathymetry)
      return;
    const auto s = solver.shoreline();
    if (!s)
      return;
    const auto [x, z] = *s;
    if (root)
      runup_csv.stream() << t << "," << x << "," << z << "\n";
    const double R = z - prm.waves.still_water_level;
    if (std::isnan(state.runup_max) || R > state.runup_max)
      {
        state.runup_max = R;
        state.runup_t   = t;
        state.runup_x   = x;
      }
  }

  void Recorder::write_rows(const double t, const std::vector<double> &h,
                            const std::vector<double> &q, const double xf, const MassBalance &mb,
                            const std::vector<std::array<double, 6>> &loads,
                            const std::vector<double> &pressures,
                            const std::vector<double> &h_design,
                            const std::vector<double> &q_design)
  {
    if (forces_csv.is_open())
      {
        // 2D: Fx, Fz; 3D: Fx, Fy, Fz, Mx, My, Mz (docs/user_guide.md, Output directory)
        std::vector<double> v;
        for (const auto &L : loads)
          for (int c = 0; c < 6; ++c)
            if (prm.dimension == 3 || plan_view(prm) || c == 0 || c == 2)
              v.push_back(L[c]);
        write_row(forces_csv, t, v);
      }
    if (pressures_csv.is_open())
      write_row(pressures_csv, t, pressures);
    if (design_csv.is_open())
      {
        std::vector<double> v;
        for (std::size_t k = 0; k < h_design.size(); ++k)
          {
            v.push_back(h_design[k]);
            v.push_back(q_design[k]);
          }
        write_row(design_csv, t, v);
      }
    write_row(gauges_csv, t, h);
    write_row(discharge_csv, t, q);
    mass_csv.stream() << t << "," << mb.current << "," << mb.inflow << "," << mb.outflow << "\n";
    front_csv.stream() << t << "," << xf << "\n";
  }

  void Recorder::sample_velocity(const double t)
  {
    if (velocity_on)
      for (std::size_t g = 0; g < G.names.size(); ++g)
        {
          const auto prof = solver.velocity_profile(G.positions[g]);
          if (root)
            for (const auto &zu : prof)
              velocity_csv[g].stream() << t << "," << zu[0] << "," << zu[1] << "\n";
        }
    ++state.n_velocity_samples;
  }

  void Recorder::sample_fields()
  {
    if (prm.output.field_interval > 0)
      solver.write_fields(fields_dir.string());
    ++state.n_field_samples;
  }

  void Recorder::write_profile(const double t)
  {
    const double x0  = profile_x0;
    const double x1  = profile_x1;
    const double dxp = std::max(probe_dx, (x1 - x0) / 20000.0);
    std::vector<double> xs;
    for (double x = x0 + 0.5 * dxp; x < x1; x += dxp)
      xs.push_back(x);
    const auto h = solver.depths(xs);
    if (root)
      {
        std::ofstream p(out_dir / "profile.csv");
        p << "x,h\n" << std::setprecision(10);
        for (std::size_t k = 0; k < xs.size(); ++k)
          p << xs[k] << "," << h[k] << "\n";
      }
    state.profile_written = true;
    state.profile_time    = t;
  }

  double Recorder::next_gauge_time() const
  {
    return next_sample(state.n_gauge_samples, G.output_interval);
  }

  double Recorder::next_velocity_time() const
  {
    return velocity_on ? next_sample(state.n_velocity_samples, G.velocity_interval) :
                         std::numeric_limits<double>::infinity();
  }

  double Recorder::next_field_time() const
  {
    return next_sample(state.n_field_samples, prm.output.field_interval);
  }

  void Recorder::checkpoint()
  {
    for (auto &[file, name] : names)
      state.file_sizes[name] = file->size();
    write_checkpoint(ckpt_dir, state, solver, root);
  }

  void Recorder::open(CsvFile &f, const std::string &name, const std::string &header)
  {
    std::int64_t size = -1;
    if (resuming)
      {
        const auto it = state.file_sizes.find(name);
        size          = it == state.file_sizes.end() ? 0 : it->second;
      }
    f.open((out_dir / name).string(), header, root, size);
    names[&f] = name;
  }
} // namespace tsunamix::app
