#pragma once
/**
 * @file cgal.h
 * The CGAL types of the geometry library (geometry/ only: no other layer
 * includes CGAL). Exact predicates, inexact constructions: inside tests and
 * simplicity exact, distances and areas in double.
 */
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Surface_mesh.h>

namespace tsunamix::geometry
{
  using Kernel  = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point   = Kernel::Point_2;
  using Segment = Kernel::Segment_2;
  using Polygon = CGAL::Polygon_2<Kernel>;
  using Point3  = Kernel::Point_3;
  using Mesh    = CGAL::Surface_mesh<Point3>;
} // namespace tsunamix::geometry
