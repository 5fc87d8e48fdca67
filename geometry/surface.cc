#include "geometry/surface.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace tsunamix::geometry
{
  namespace PMP = CGAL::Polygon_mesh_processing;

  Mesh read_surface(const std::string &file, const std::string &w)
  {
    if (!std::filesystem::exists(file))
      throw InputError(w + "file not found");
    if (!std::filesystem::is_regular_file(file))
      throw InputError(w + "not a regular file");
    std::string ext = std::filesystem::path(file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".off" && ext != ".stl" && ext != ".obj")
      throw InputError(w + "unknown format '" + ext + "': 3D structures are closed surfaces "
                       "in OFF, STL or OBJ files");
    if (!std::ifstream(file))
      throw InputError(w + "cannot be read");
    Mesh m;
    bool ok = false;
    try
      {
        ok = CGAL::IO::read_polygon_mesh(file, m);
      }
    catch (const std::exception &)
      {
        ok = false;
      }
    if (!ok || m.is_empty() || m.number_of_faces() == 0)
      throw InputError(w + "cannot be read as a surface mesh (malformed " + ext +
                       " file, or faces that do not form a polygon mesh)");
    if (!CGAL::is_triangle_mesh(m))
      PMP::triangulate_faces(m);
    if (!CGAL::is_closed(m))
      throw InputError(w + "the surface is open (it has border edges): a closed surface is "
                           "needed");
    {
      // zero volume first: a flat surface also folds onto itself
      const auto   bb    = PMP::bbox(m);
      const double diag3 = std::pow(std::hypot(bb.xmax() - bb.xmin(), bb.ymax() - bb.ymin(),
                                               bb.zmax() - bb.zmin()), 3);
      if (!(std::abs(PMP::volume(m)) > 1e-12 * diag3))
        throw InputError(w + "the surface is degenerate (zero volume)");
    }
    if (PMP::does_self_intersect(m))
      throw InputError(w + "the surface intersects itself");
    return m;
  }
} // namespace tsunamix::geometry
