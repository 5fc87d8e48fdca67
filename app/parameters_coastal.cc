// The coastal entries (../shared/CONTRACT.md §5): the top-level Geometry,
// subsection Bathymetry and subsection Waves. Each entry is one Binder call
// (app/parameter_binding.h); the checks below read the files, so that a bad
// file is bad input (exit 2) named with its fault before anything runs.
#include <cmath>

#include "app/parameter_binding.h"
#include "common/coastal.h"
#include "common/errors.h"

namespace tsunamix::parameters
{
  namespace
  {
    const Choices<Geometry> geometries = {{"dam break", Geometry::dam_break},
                                          {"bathymetry", Geometry::bathymetry}};
    const Choices<WaveType> wave_types = {{"none", WaveType::none},
                                          {"solitary", WaveType::solitary},
                                          {"surface elevation", WaveType::surface_elevation}};
  } // namespace

  void bind_coastal(Binder &b, RunParameters &p)
  {
    b(p.geometry, "Geometry", "dam break", geometries,
      "dam break: the reservoir and channel of subsection Dam break; "
      "bathymetry: the domain and the bed of Bathymetry/File, the sea of "
      "subsection Waves (so far Mode = swe, Dimension 1 or 2; Mode = sph, "
      "Dimension 2 or 3; Mode = coupled, Dimension 2).");
    b.enter("Bathymetry");
    b(p.bathymetry.file, "File", "", Anything(),
      "Geometry = bathymetry: the bed, relative to the case file. 1D SWE: "
      "CSV with header x,z (m, z up, x strictly increasing); the domain is "
      "its extent [x_first, x_last], the sea at x_first. 2D SWE: a "
      "georeferenced raster GDAL reads (GeoTIFF, ESRI ASCII grid, netCDF; z "
      "up, m, not rotated); the domain is its extent, the sea at x minimum, "
      "walls along y. SPH: the same CSV in 2D (x-z) and raster in 3D; the bed "
      "becomes wall particles, walls close both ends up to SPH/Wall height "
      "ratio times the deepest still depth.");
    b.resolve_recorded(p.bathymetry.file, "File");
    b.leave();

    auto &w = p.waves;
    b.enter("Waves");
    b(w.type, "Type", "none", wave_types,
      "none: the sea at rest; solitary: a solitary wave as the initial state "
      "(Height, Crest position); surface elevation: eta(t) of File imposed at "
      "the seaward boundary. With solitary and surface elevation the seaward "
      "boundary (x_first) lets outgoing waves leave (docs/swe.md §9).");
    b(w.still_water_level, "Still water level", "0", Double(),
      "m: z of the sea at rest; water fills every point of the bed below it "
      "that the sea reaches.");
    b(w.height, "Height", "0.01", Double(0), "m: H of the solitary wave above the level.");
    b(w.crest_position, "Crest position", "10", Double(),
      "m: x of the solitary wave's crest at t = 0; it travels towards +x.");
    b(w.file, "File", "", Anything(),
      "CSV with header t,eta (s, m above the level): the surface elevation "
      "of the incoming wave at the seaward boundary (Type = surface "
      "elevation), linear in time, 0 beyond its ends. Relative to the case file.");
    b(w.runup_depth, "Run-up depth", "0.0001", Double(0),
      "m: a node is wet for runup.csv and summary.json's runup where its "
      "depth exceeds this.");
    b.resolve_recorded(w.file, "File");
    b.leave();
  }

  void check_coastal(RunParameters &p, const std::string &where)
  {
    const auto &w = p.waves;
    if (p.geometry != Geometry::bathymetry)
      {
        check(w.type == WaveType::none, where, "Waves/Type",
              "needs Geometry = bathymetry (the sea and its bed come from Bathymetry/File)");
        check(p.bathymetry.file.empty(), where, "Bathymetry/File",
              "is only read with Geometry = bathymetry");
        return;
      }
    check(p.mode != Mode::coupled || p.dimension == 2, where, "Geometry",
          "= bathymetry is implemented for Mode = swe (Dimension = 1: a CSV profile, "
          "Dimension = 2: a raster), Mode = sph (Dimension = 2: a CSV profile, "
          "Dimension = 3: a raster) and Mode = coupled with Dimension = 2 (a CSV profile "
          "for the 1D SWE and the 2D SPH); the 3D/2D coupled coastal runs are not yet");
    // the plan dimension of the bed: the SWE's own, the SPH's less the vertical
    const int plan = coastal::Bed::plan_dimension_of(p);
    check(!p.bathymetry.file.empty(), where, "Bathymetry/File",
          std::string("is empty: Geometry = bathymetry needs ") +
            (plan == 1 ? "a CSV with header x,z" : "a raster GDAL reads (GeoTIFF, ESRI ASCII grid, netCDF)"));
    // InputError names the file and what is wrong with it
    const auto bed = coastal::Bed::read(p);
    const double yc = bed.y_centre();
    check(std::isfinite(w.still_water_level), where, "Waves/Still water level", "must be finite");
    if (p.mode != Mode::sph)
      check(p.swe.cell_size < bed.x_max() - bed.x_min(), where, "SWE/Cell size",
            "= " + number_text(p.swe.cell_size) + " m: must be below the extent of Bathymetry/File (" +
              number_text(bed.x_max() - bed.x_min()) + " m)");
    if (p.mode != Mode::swe)
      {
        const double dx = p.sph.particle_spacing;
        check(2 * dx < bed.x_max() - bed.x_min() &&
                (plan == 1 || dx < bed.y_max() - bed.y_min()),
              where, "SPH/Particle spacing",
              "= " + number_text(dx) + " m: the extent of Bathymetry/File must hold at least two "
              "columns of particles");
        check(p.sph.bed_slope == 0, where, "SPH/Bed slope",
              "must be 0 with Geometry = bathymetry: the slope is the bed's (Bathymetry/File)");
        check(p.dam_break.reservoir_end == ReservoirEnd::wall &&
                p.dam_break.channel_end != ChannelEnd::outflow && !p.periodic_channel.enabled,
              where, "Dam break/Reservoir end",
              "= inflow, Dam break/Channel end = outflow and Periodic channel do not apply to "
              "Geometry = bathymetry: the coastal SPH domain is closed by walls at both ends");
        check(p.mode == Mode::coupled || w.type != WaveType::surface_elevation, where,
              "Waves/Type",
              "= surface elevation needs the SWE's seaward boundary: use Mode = swe or "
              "coupled (Mode = sph takes none or solitary)");
      }
    const double d_sea = w.still_water_level - bed.z(bed.x_min(), yc);
    if (w.type != WaveType::none)
      check(d_sea > 0, where, "Bathymetry/File",
            "starts at x = " + number_text(bed.x_min()) + " m on a bed at z = " +
              number_text(bed.z(bed.x_min(), yc)) + " m, not below the still water level " +
              number_text(w.still_water_level) + " m: the seaward boundary of a wave must be wet");
    if (w.type == WaveType::solitary)
      {
        check(w.height > 0, where, "Waves/Height", "must be > 0 m");
        check(w.crest_position > bed.x_min() && w.crest_position < bed.x_max(), where,
              "Waves/Crest position",
              "= " + number_text(w.crest_position) + " m: must lie inside the bathymetry's extent [" +
                number_text(bed.x_min()) + ", " + number_text(bed.x_max()) + "] m");
        const double d = w.still_water_level - bed.z(w.crest_position, yc);
        check(d > 0, where, "Waves/Crest position",
              "= " + number_text(w.crest_position) + " m: the bed there is not below the still "
              "water level (a solitary wave needs water under its crest)");
        check(w.height < 0.78 * d, where, "Waves/Height",
              "= " + number_text(w.height) + " m: a solitary wave breaks above H/d = 0.78 (d = " +
                number_text(d) + " m under the crest)");
        const coastal::SolitaryWave s{w.height, d, w.crest_position, p.gravity()};
        check(w.crest_position - s.half_length() >= bed.x_min(), where, "Waves/Crest position",
              "= " + number_text(w.crest_position) + " m: the domain is too small for the wave: "
              "its seaward half (to eta = 0.01 H, " + number_text(s.half_length()) +
                " m from the crest) must fit after x_first = " + number_text(bed.x_min()) +
                " m of Bathymetry/File");
      }
    if (w.type == WaveType::surface_elevation)
      {
        check(!w.file.empty(), where, "Waves/File",
              "is empty: Type = surface elevation needs a CSV with header t,eta");
        coastal::Table::read(w.file, "Waves/File", "t", "eta");
      }
    else
      check(w.file.empty(), where, "Waves/File", "is only read with Type = surface elevation");
  }
} // namespace tsunamix::parameters
