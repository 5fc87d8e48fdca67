#pragma once
/**
 * @file polygon.h
 * The one reader of closed polygon files (a 2D structure's "x z", the
 * coupling overlap's plan-view "x y") and the CGAL checks of a polygon.
 * Plain arrays in the interface: CGAL stays in the geometry sources.
 */
#include <array>
#include <string>
#include <vector>

namespace tsunamix::geometry
{
  /// Vertices in order, the closing vertex not repeated.
  using Polygon2 = std::vector<std::array<double, 2>>;

  /**
   * Read a closed polygon, two coordinates per line ('#' comments, blank
   * lines; commas allowed between the numbers), the last vertex repeating
   * the first (dropped from the result). Throws InputError starting with
   * @p where (the parameter and file) and naming the fault: not found, not
   * a regular file, unreadable, a line that is not two finite numbers (named
   * by @p axes, e.g. "x z"), no vertices, open.
   */
  Polygon2 read_polygon(const std::string &file, const std::string &where,
                        const std::string &axes);

  /// CGAL checks of a polygon: at least 3 distinct vertices, simple (no
  /// self-intersection), non-zero area. Returns an empty string or the fault.
  std::string polygon_fault(const Polygon2 &polygon);

  /// The polygon's signed area (CGAL; positive counter-clockwise), m^2.
  double signed_area(const Polygon2 &polygon);
} // namespace tsunamix::geometry
