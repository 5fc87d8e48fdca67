#pragma once
/**
 * @file structure_geometry.h
 * Subsection Structures -> the lattice sites the SPH makes into structure
 * wall particles (sph/structures.h), and into the 2D SWE's footprint of
 * them. CGAL (Polygon_2 with exact predicates: inside test, simplicity;
 * squared distances to the edges; surface meshes) lives in the geometry sources
 * only; the SPH and SWE libraries see plain arrays and a callback.
 */

#include "common/run_parameters.h"
#include "sph/structures.h"
#include "swe/swe_solver.h"

namespace tsunamix::geometry
{
  /**
   * Read, place (Structures/Offsets) and check every structure and classify
   * the lattice sites inside it (docs/theory.md, "Structures and loads"):
   * a site inside the polygon (or on it) within the wall thickness
   * ceil(2 l / dx) dx of the boundary is a wall site; the surface layer
   * (distance < dx) gets the unit outward normal of the nearest edge (none
   * at a corner, where two edges are equally near); deeper sites stay
   * empty. Throws InputError (exit 2) naming the file and the fault: not
   * found or unreadable, malformed line, open polygon, self-intersecting,
   * degenerate (zero area, or no lattice site inside), outside the domain,
   * through the channel walls (below the bed, through the reservoir back
   * wall or a closed channel end), two structures overlapping or touching.
   */
  sph::StructureSites make_structure_sites(const RunParameters &prm);

  /**
   * Mode = swe, Dimension = 2: the plan-view footprint of the structures
   * (read, placed and checked as for the 3D SPH, with the same errors): its
   * body(x, y) is the structure whose base holds (x, y), by its CGAL inside
   * test at 10⁻³ of the structure's height above its lowest point, or -1.
   * The SWE leaves out the cells whose centres it holds (docs/swe.md §4).
   * Empty without structures.
   */
  swe::SolidFootprint make_structure_footprint(const RunParameters &prm);
} // namespace tsunamix::geometry
