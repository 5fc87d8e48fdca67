#include "coupling/overlap.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/coastal.h"
#include "common/errors.h"
#include "geometry/polygon.h"

namespace tsunamix::coupling
{
  namespace
  {
    std::string str(const double v) { return number_text(v); }
  } // namespace


  Overlap Overlap::from(const RunParameters &prm)
  {
    const auto  &c  = prm.coupling;
    const auto  &db = prm.dam_break;
    Overlap      o;
    o.width         = db.channel_width;
    const double W  = prm.dimension == 3 ? db.channel_width : 1.0;
    if (c.overlap_polygon_file.empty())
      {
        const double x0 = c.interface_position, x1 = x0 + c.overlap_width;
        o.polygon       = {{x0, 0.0}, {x1, 0.0}, {x1, W}, {x0, W}};
        o.source        = "default strip";
        if (!(c.overlap_width > 0))
          throw InputError("parameter Coupling/Overlap width = " + str(c.overlap_width) +
                           ": must be > 0 m");
      }
    else
      {
        o.polygon = geometry::read_polygon(c.overlap_polygon_file,
                                           "parameter Coupling/Overlap polygon file = '" +
                                             c.overlap_polygon_file + "': ",
                                           "x y");
        o.source  = c.overlap_polygon_file;
      }
    const std::string what = c.overlap_polygon_file.empty() ?
                               "parameters Coupling/Interface position and Overlap width" :
                               "parameter Coupling/Overlap polygon file = '" +
                                 c.overlap_polygon_file + "'";
    if (const auto fault = geometry::polygon_fault(o.polygon); !fault.empty())
      throw InputError(what + ": " + fault);
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto &v : o.polygon)
      {
        xmin = std::min(xmin, v[0]);
        xmax = std::max(xmax, v[0]);
        ymin = std::min(ymin, v[1]);
        ymax = std::max(ymax, v[1]);
      }
    o.x_inlet = xmin;
    o.x_swe   = xmax;
    // The SPH inlet is a plane x = const and the SWE's interface a mesh
    // boundary x = const: the overlap must be the strip between them.
    const double area = std::abs(geometry::signed_area(o.polygon));
    if (std::abs(area - (xmax - xmin) * (ymax - ymin)) > 1e-9 * area)
      throw InputError(what + ": the overlap must be a rectangle [x_i, x_R] x [0, W] across the "
                              "channel (the SPH inlet is a plane x = x_i, the SWE interface the "
                              "mesh boundary x = x_R)");
    if (prm.dimension == 3 && (std::abs(ymin) > 1e-9 || std::abs(ymax - W) > 1e-9 * (1 + W)))
      throw InputError(what + ": the overlap spans y in [" + str(ymin) + ", " + str(ymax) +
                       "] but must span the channel width [0, " + str(W) + "] m");
    o.x_begin = -db.reservoir_length;
    if (prm.geometry == Geometry::bathymetry)
      {
        // the domain is the bed's extent (the SWE and the SPH share the profile)
        const auto bed = coastal::Bed::read(prm); // the coupled run's plan dimension
        o.x_begin      = bed.x_min();
        o.bed_at_inlet = bed.z(xmin, bed.y_centre());
        if (xmin <= bed.x_min() || xmax >= bed.x_max())
          throw InputError(what + ": the overlap [" + str(xmin) + ", " + str(xmax) +
                           "] m lies outside the extent of Bathymetry/File (" +
                           str(bed.x_min()) + ", " + str(bed.x_max()) + ") m");
        if (!(prm.waves.still_water_level - o.bed_at_inlet > 0))
          throw InputError(what + ": the SPH inlet x_i = " + str(xmin) +
                           " m lies on land (the bed there, z = " + str(o.bed_at_inlet) +
                           " m, is not below Waves/Still water level): put it in the sea");
      }
    else if (xmin <= -db.reservoir_length || xmax >= db.channel_length)
      throw InputError(what + ": the overlap [" + str(xmin) + ", " + str(xmax) +
                       "] m lies outside the domain (-Reservoir length, Channel length) = (" +
                       str(-db.reservoir_length) + ", " + str(db.channel_length) + ") m");
    const double dx   = prm.sph.particle_spacing;
    const double l    = prm.sph.smoothing_length_ratio * dx;
    const double skin = prm.sph.neighbour_skin_ratio * 2.0 * l;
    const int    nb   = prm.sph.buffer_layers > 0 ?
                          prm.sph.buffer_layers :
                          static_cast<int>(std::ceil((2.0 * l + skin) / dx - 1e-9));
    const double w_min = 2.0 * l + nb * dx;
    if (xmax - xmin < w_min * (1 - 1e-9))
      throw InputError(what + ": the overlap is " + str(xmax - xmin) +
                       " m wide, narrower than the kernel support plus the inlet buffer, 2 l + " +
                       std::to_string(nb) + " dx = " + str(w_min) +
                       " m (the SPH sampling station for the SWE must lie in the fluid beyond "
                       "the buffer's reach)");
    if (xmin - o.x_begin < 2.0 * prm.swe.cell_size)
      throw InputError(what + ": the SWE keeps less than two cells upstream of the overlap");
    const double k = xmin / dx;
    if (prm.geometry == Geometry::dam_break && std::abs(k - std::round(k)) > 1e-6)
      throw InputError(what + ": the SPH inlet x_i = " + str(xmin) +
                       " m must be a multiple of SPH/Particle spacing = " + str(dx) +
                       " m (so the dam at x = 0 lies between lattice columns)");
    return o;
  }


  double Overlap::swe_weight(const double x, const double dx) const
  {
    return std::clamp((x_inlet - (x - 0.5 * dx)) / dx, 0.0, 1.0);
  }
} // namespace tsunamix::coupling
