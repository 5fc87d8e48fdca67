#pragma once
/**
 * @file structures.h
 * Coastal structures as the SPH sees them: plain arrays of lattice sites,
 * no geometry library. geometry/structure_geometry.cc (CGAL) turns the polygons
 * or surfaces of subsection Structures into these sites; the dam-break
 * geometry (dam_break_geometry.h) makes the wall sites wall particles with
 * body = structure index and leaves every fluid site inside a structure
 * empty; SphSystem sums the pair forces on each body (docs/theory.md,
 * "Structures and loads").
 *
 * The lattice is the dam-break walls' lattice: site (i, j, k) has its
 * centre at x = -L + (i + 1/2) dx, y = (j + 1/2) dx (3D), z = (k + 1/2) dx.
 */
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tsunamix::sph
{
  struct StructureSites
  {
    /// One lattice site inside a structure.
    struct Site
    {
      std::array<long, 3>   index{};  ///< (i, j, k); j = 0 in 2D
      std::array<double, 3> normal{}; ///< unit outward normal (surface layer), else 0; [dim-1] vertical
      std::int16_t          body = 0; ///< structure index, 1-based
      bool                  wall = false; ///< within the wall thickness of the surface: a particle
    };
    std::vector<std::string> names;     ///< per structure (forces.csv columns)
    /// Moment reference point per structure: lowest z of its bounding box,
    /// centre of the box in x (and y). Components (x, y, z); 2D: y = 0.
    std::vector<std::array<double, 3>> reference;
    /// Bounding box per structure: (x, y, z) lowest, then highest; 2D: y 0.
    std::vector<std::array<double, 6>> box;
    std::vector<Site>                  sites; ///< sorted by index, each at most once

    std::size_t n_structures() const { return names.size(); }
    bool        empty() const { return names.empty(); }
  };

  /// The load on one structure: force (N; 2D: N/m) ON the structure BY the
  /// water, and its moment about StructureSites::reference (N m; 3D only).
  /// Components (x, y, z); in 2D y is 0.
  struct StructureLoad
  {
    std::array<double, 3> force{};
    std::array<double, 3> moment{};
  };
} // namespace tsunamix::sph
