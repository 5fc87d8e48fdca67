#pragma once
/**
 * @file surface.h
 * The one reader of closed surface files (a 3D structure, and the 2D SWE's
 * plan view of it). A CGAL type in the interface: for the geometry sources only.
 */
#include <string>

#include "geometry/cgal.h"

namespace tsunamix::geometry
{
  /**
   * A closed triangulated surface (OFF, STL or OBJ; faces triangulated) as
   * read, not yet oriented. Throws InputError starting with @p where (the
   * parameter and file) and naming the fault: not found, not a regular file,
   * unknown format, unreadable or malformed, open (border edges), zero
   * volume, self-intersecting.
   */
  Mesh read_surface(const std::string &file, const std::string &where);
} // namespace tsunamix::geometry
