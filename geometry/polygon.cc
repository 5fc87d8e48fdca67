#include "geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.h"
#include "geometry/cgal.h"

namespace tsunamix::geometry
{
  namespace
  {
    Polygon to_cgal(const Polygon2 &p)
    {
      Polygon poly;
      for (const auto &v : p)
        poly.push_back(Point(v[0], v[1]));
      return poly;
    }
  } // namespace


  Polygon2 read_polygon(const std::string &file, const std::string &w, const std::string &axes)
  {
    if (!std::filesystem::exists(file))
      throw InputError(w + "file not found");
    if (!std::filesystem::is_regular_file(file))
      throw InputError(w + "not a regular file");
    std::ifstream in(file);
    if (!in)
      throw InputError(w + "cannot be read");
    Polygon2    p;
    std::string line;
    int         n = 0;
    while (std::getline(in, line))
      {
        ++n;
        if (const auto hash = line.find('#'); hash != std::string::npos)
          line.erase(hash);
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream l(line);
        std::string        first;
        if (!(l >> first))
          continue; // blank
        std::istringstream l2(line);
        double             a, b;
        std::string        rest;
        if (!(l2 >> a) || !(l2 >> b) || (l2 >> rest) || !std::isfinite(a) || !std::isfinite(b))
          throw InputError(w + "line " + std::to_string(n) + " is not '" + axes +
                           "' (two finite numbers, m)");
        p.push_back({a, b});
      }
    if (in.bad())
      throw InputError(w + "cannot be read");
    if (p.empty())
      throw InputError(w + "no vertices (a closed polygon, '" + axes + "' per line, is expected)");
    if (p.size() < 2 || p.front() != p.back())
      throw InputError(w + "the polygon is open: its last vertex must repeat the first (" +
                       std::to_string(p.size()) + " vertices read)");
    p.pop_back();
    return p;
  }


  std::string polygon_fault(const Polygon2 &polygon)
  {
    if (polygon.size() < 3)
      return "fewer than 3 vertices";
    for (std::size_t k = 0; k < polygon.size(); ++k)
      if (polygon[k] == polygon[(k + 1) % polygon.size()])
        return "vertex " + std::to_string(k + 1) + " repeats the next one";
    const Polygon poly = to_cgal(polygon);
    if (!poly.is_simple())
      return "the polygon intersects itself";
    if (poly.area() == 0)
      return "the polygon has zero area";
    return {};
  }


  double signed_area(const Polygon2 &polygon)
  {
    return to_cgal(polygon).area();
  }
} // namespace tsunamix::geometry
