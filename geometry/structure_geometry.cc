#include "geometry/structure_geometry.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/squared_distance_2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

#include "common/errors.h"
#include "geometry/cgal.h"
#include "geometry/polygon.h"
#include "geometry/surface.h"

namespace tsunamix::geometry
{
  namespace
  {
    std::string str(const double v) { return number_text(v); }

    /// What an error message starts with: the structure, its file, the parameter.
    std::string where(const StructureParameters &S, const std::size_t k)
    {
      return "Structures/Files: structure '" + S.names[k] + "' (file '" + S.files[k] + "'): ";
    }

    struct Placed
    {
      Polygon poly;
      double  xmin, xmax, zmin, zmax;
    };

    namespace PMP = CGAL::Polygon_mesh_processing;

    /// A structure (@p what: its file and box) spanning [@p xmin, @p xmax] must
    /// not reach through the reservoir's back wall x = -L nor beyond the
    /// channel's end x = Lc (a wall, or open).
    void check_channel_ends(const std::string &what, const std::string &domain, const double xmin,
                            const double xmax, const double L, const double Lc, const double tol,
                            const bool closed_end)
    {
      if (xmin < -L - tol)
        throw InputError(what + " overlaps the channel walls: it reaches through the "
                                "reservoir's back wall x = " + str(-L) + " m");
      if (xmax > Lc + tol)
        throw InputError(what +
                         (closed_end ? " overlaps the channel walls: it reaches through the "
                                       "channel's end wall x = " :
                                       " reaches beyond the channel's open end x = ") +
                         str(Lc) + " m (outside " + domain + ")");
    }

    /// Do the closed regions of two simple polygons meet (overlap or touch)?
    bool regions_meet(const Polygon &a, const Polygon &b)
    {
      for (auto ea = a.edges_begin(); ea != a.edges_end(); ++ea)
        for (auto eb = b.edges_begin(); eb != b.edges_end(); ++eb)
          if (CGAL::do_intersect(*ea, *eb))
            return true;
      // no edges meet: one inside the other, or apart
      return a.bounded_side(*b.vertices_begin()) != CGAL::ON_UNBOUNDED_SIDE ||
             b.bounded_side(*a.vertices_begin()) != CGAL::ON_UNBOUNDED_SIDE;
    }
  } // namespace

  namespace
  {
    /// Every 3D structure read, placed (Structures/Offsets), oriented outward and
    /// checked against the channel [-L, Lc] x [0, W] x [0, inf) and the others;
    /// @p tol: the length below which an overlap is ignored.
    std::vector<Mesh> placed_meshes_3d(const RunParameters &prm, const double tol)
    {
      const auto         &S  = prm.structures;
      const auto         &db = prm.dam_break;
      const double        L = db.reservoir_length, Lc = db.channel_length, Wc = db.channel_width;
      const bool          closed_end = db.channel_end == ChannelEnd::wall;
      std::vector<Mesh>   meshes;
      for (std::size_t k = 0; k < S.files.size(); ++k)
        {
          const std::string w = where(S, k);
          Mesh              m = read_surface(S.files[k], w);
          if (!S.offsets.empty())
            for (auto v : m.vertices())
              m.point(v) = Point3(m.point(v).x() + S.offsets[k][0],
                                  m.point(v).y() + S.offsets[k][1],
                                  m.point(v).z() + S.offsets[k][2]);
          const auto bb = PMP::bbox(m);
          if (!PMP::is_outward_oriented(m))
            PMP::reverse_face_orientations(m);
          const std::string box = "[" + str(bb.xmin()) + ", " + str(bb.xmax()) + "] x [" +
                                  str(bb.ymin()) + ", " + str(bb.ymax()) + "] x [" +
                                  str(bb.zmin()) + ", " + str(bb.zmax()) + "] m";
          const std::string domain = "the domain [" + str(-L) + ", " + str(Lc) + "] x [0, " +
                                     str(Wc) + "] m, z >= 0 (the bed)";
          if (bb.xmax() <= -L + tol || bb.xmin() >= Lc - tol || bb.zmax() <= tol ||
              bb.ymax() <= tol || bb.ymin() >= Wc - tol)
            throw InputError(w + "the structure " + box + " lies outside " + domain);
          if (bb.zmin() < -tol)
            throw InputError(w + "the structure " + box + " overlaps the channel walls: it "
                             "reaches below the bed z = 0 (a structure may stand on the bed)");
          if (bb.ymin() < -tol || bb.ymax() > Wc + tol)
            throw InputError(w + "the structure " + box + " overlaps the channel walls: it "
                             "reaches through a side wall (y = 0 or y = Channel width = " +
                             str(Wc) + " m)");
          check_channel_ends(w + "the structure " + box, domain, bb.xmin(), bb.xmax(), L, Lc, tol,
                             closed_end);
          for (std::size_t o = 0; o < meshes.size(); ++o)
            if (PMP::do_intersect(meshes[o], m,
                                  CGAL::parameters::do_overlap_test_of_bounded_sides(true),
                                  CGAL::parameters::do_overlap_test_of_bounded_sides(true)))
              throw InputError(w + "overlaps (or touches) structure '" + S.names[o] +
                               "' (file '" + S.files[o] + "'); structures must be apart");
          meshes.push_back(m);
        }
      return meshes;
    }


    /// The wall thickness of a structure, m: SPH/Wall layers, or ceil(2 l / dx) layers.
    double wall_thickness(const SphParameters &sph)
    {
      const double dx = sph.particle_spacing;
      const double l  = sph.smoothing_length_ratio * dx;
      const int    nl = sph.wall_layers > 0 ? sph.wall_layers :
                                              static_cast<int>(std::ceil(2.0 * l / dx));
      return nl * dx;
    }


    sph::StructureSites make_structure_sites_3d(const RunParameters &prm)
    {
      const auto         &S  = prm.structures;
      const auto         &db = prm.dam_break;
      const double        dx = prm.sph.particle_spacing;
      const double        L = db.reservoir_length, Wc = db.channel_width;
      const double        thick = wall_thickness(prm.sph);
      const long          nW = std::max(1L, std::lround(Wc / dx));
      sph::StructureSites out;
      const std::vector<Mesh> meshes = placed_meshes_3d(prm, 1e-9 * dx);
      for (std::size_t k = 0; k < meshes.size(); ++k)
        {
          const std::string w  = where(S, k);
          const Mesh       &m  = meshes[k];
          const auto        bb = PMP::bbox(m);

          // the lattice sites inside, their distance and nearest face
          using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
          using Tree      = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
          Tree tree(faces(m).first, faces(m).second, m);
          tree.accelerate_distance_queries();
          CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(m);
          const long i0 = static_cast<long>(std::floor((bb.xmin() + L) / dx - 0.5)) - 1;
          const long i1 = static_cast<long>(std::ceil((bb.xmax() + L) / dx - 0.5)) + 1;
          const long j0 = std::max(0L, static_cast<long>(std::floor(bb.ymin() / dx - 0.5)) - 1);
          const long j1 = std::min(nW - 1, static_cast<long>(std::ceil(bb.ymax() / dx - 0.5)) + 1);
          const long k0 = std::max(0L, static_cast<long>(std::floor(bb.zmin() / dx - 0.5)) - 1);
          const long k1 = static_cast<long>(std::ceil(bb.zmax() / dx - 0.5)) + 1;
          std::size_t n_inside = 0;
          for (long i = i0; i <= i1; ++i)
            for (long j = j0; j <= j1; ++j)
              for (long kk = k0; kk <= k1; ++kk)
                {
                  const Point3 p(-L + (i + 0.5) * dx, (j + 0.5) * dx, (kk + 0.5) * dx);
                  if (side(p) == CGAL::ON_UNBOUNDED_SIDE)
                    continue;
                  ++n_inside;
                  const auto   cp = tree.closest_point_and_primitive(p);
                  const double d  = std::sqrt(CGAL::squared_distance(p, cp.first));
                  sph::StructureSites::Site s;
                  s.index = {i, j, kk};
                  s.body  = static_cast<std::int16_t>(k + 1);
                  s.wall  = d < thick;
                  if (d < dx)
                    {
                      // the nearest face's outward normal, unless another face of a
                      // different direction is as near (an edge or a corner of the solid)
                      const auto nf = PMP::compute_face_normal(cp.second, m);
                      bool       corner = false;
                      const double   e = d + 1e-6 * dx;
                      const CGAL::Bbox_3 around(p.x() - e, p.y() - e, p.z() - e, p.x() + e,
                                                p.y() + e, p.z() + e);
                      std::vector<Tree::Primitive_id> near;
                      tree.all_intersected_primitives(around, std::back_inserter(near));
                      for (const auto f : near)
                        {
                          if (f == cp.second)
                            continue;
                          const auto h = halfedge(f, m);
                          const Kernel::Triangle_3 t(m.point(source(h, m)), m.point(target(h, m)),
                                                     m.point(target(next(h, m), m)));
                          if (std::sqrt(CGAL::squared_distance(p, t)) > e)
                            continue;
                          const auto n2 = PMP::compute_face_normal(f, m);
                          corner |= n2.x() * nf.x() + n2.y() * nf.y() + n2.z() * nf.z() < 1 - 1e-9;
                        }
                      if (!corner)
                        s.normal = {nf.x(), nf.y(), nf.z()};
                    }
                  out.sites.push_back(s);
                }
          if (n_inside == 0)
            throw InputError(w + "the surface is degenerate: no lattice site (spacing " +
                             str(dx) + " m) lies inside it");
          out.names.push_back(S.names[k]);
          out.reference.push_back({0.5 * (bb.xmin() + bb.xmax()), 0.5 * (bb.ymin() + bb.ymax()),
                                   bb.zmin()});
          out.box.push_back({bb.xmin(), bb.ymin(), bb.zmin(), bb.xmax(), bb.ymax(), bb.zmax()});
        }
      std::sort(out.sites.begin(), out.sites.end(),
                [](const auto &a, const auto &b) { return a.index < b.index; });
      return out;
    }


    /// Every 2D structure read, placed (Structures/Offsets) and checked against the
    /// channel -L <= x <= Lc, z >= 0, and the others.
    std::vector<Placed> placed_polygons_2d(const RunParameters &prm)
    {
      const auto         &S  = prm.structures;
      const auto         &db = prm.dam_break;
      const double        dx = prm.sph.particle_spacing;
      const double        L = db.reservoir_length, Lc = db.channel_length;
      const double        tol        = 1e-9 * dx;
      const bool          closed_end = db.channel_end == ChannelEnd::wall;
      std::vector<Placed> placed;
      for (std::size_t k = 0; k < S.files.size(); ++k)
        {
          const std::string w = where(S, k);
          auto              v = read_polygon(S.files[k], w, "x z");
          if (!S.offsets.empty())
            for (auto &p : v)
              {
                p[0] += S.offsets[k][0];
                p[1] += S.offsets[k][1];
              }
          {
            // all vertices on one line first: CGAL calls such a polygon non-simple
            std::size_t far = 0;
            double      d2  = 0;
            for (std::size_t m = 0; m < v.size(); ++m)
              {
                const double e = (v[m][0] - v[0][0]) * (v[m][0] - v[0][0]) +
                                 (v[m][1] - v[0][1]) * (v[m][1] - v[0][1]);
                if (e > d2)
                  d2 = e, far = m;
              }
            bool line = true;
            for (const auto &p : v)
              line = line && std::abs((p[0] - v[0][0]) * (v[far][1] - v[0][1]) -
                                      (p[1] - v[0][1]) * (v[far][0] - v[0][0])) <= 1e-12 * d2;
            if (v.size() < 3 || line)
              throw InputError(w + "the polygon is degenerate (zero area: fewer than 3 vertices "
                                   "or all on one line)");
          }
          if (const auto fault = polygon_fault(v); !fault.empty())
            throw InputError(w + fault);
          Placed P;
          for (const auto &p : v)
            P.poly.push_back(Point(p[0], p[1]));
          P.xmin = P.zmin = 1e300;
          P.xmax = P.zmax = -1e300;
          for (const auto &p : v)
            {
              P.xmin = std::min(P.xmin, p[0]);
              P.xmax = std::max(P.xmax, p[0]);
              P.zmin = std::min(P.zmin, p[1]);
              P.zmax = std::max(P.zmax, p[1]);
            }
          const double diag2 = (P.xmax - P.xmin) * (P.xmax - P.xmin) +
                               (P.zmax - P.zmin) * (P.zmax - P.zmin);
          if (!(std::abs(P.poly.area()) > 1e-12 * diag2))
            throw InputError(w + "the polygon is degenerate (zero area)");
          const std::string box = "[" + str(P.xmin) + ", " + str(P.xmax) + "] x [" +
                                  str(P.zmin) + ", " + str(P.zmax) + "] m";
          const std::string domain = "the domain -Reservoir length <= x <= Channel length = [" +
                                     str(-L) + ", " + str(Lc) + "] m, z >= 0 (the bed)";
          if (P.xmax <= -L + tol || P.xmin >= Lc - tol || P.zmax <= tol)
            throw InputError(w + "the structure " + box + " lies outside " + domain);
          if (P.zmin < -tol)
            throw InputError(w + "the structure " + box + " overlaps the channel walls: it "
                             "reaches below the bed z = 0 (a structure may stand on the bed)");
          check_channel_ends(w + "the structure " + box, domain, P.xmin, P.xmax, L, Lc, tol,
                             closed_end);
          for (std::size_t m = 0; m < placed.size(); ++m)
            if (regions_meet(placed[m].poly, P.poly))
              throw InputError(w + "overlaps (or touches) structure '" + S.names[m] + "' (file '" +
                               S.files[m] + "'); structures must be apart: merge touching "
                               "parts into one polygon");
          placed.push_back(P);
        }
      return placed;
    }


    /// The lattice sites of 2D structure @p k, placed as @p P, into @p out.
    void add_polygon_sites(const RunParameters &prm, const std::size_t k, const Placed &P,
                           sph::StructureSites &out)
    {
      const auto  &S     = prm.structures;
      const double dx    = prm.sph.particle_spacing;
      const double L     = prm.dam_break.reservoir_length;
      const double thick = wall_thickness(prm.sph);
      const auto  n_v = P.poly.size();
      std::vector<Segment> edges(P.poly.edges_begin(), P.poly.edges_end());
      // unit outward normals of the edges (counter-clockwise: the right-hand side)
      const double orient = P.poly.orientation() == CGAL::COUNTERCLOCKWISE ? 1.0 : -1.0;
      std::vector<std::array<double, 2>> en(n_v);
      for (std::size_t e = 0; e < n_v; ++e)
        {
          const double tx = edges[e].target().x() - edges[e].source().x();
          const double tz = edges[e].target().y() - edges[e].source().y();
          const double t  = std::hypot(tx, tz);
          en[e]           = {orient * tz / t, -orient * tx / t};
        }
      const long i0 = static_cast<long>(std::floor((P.xmin + L) / dx - 0.5)) - 1;
      const long i1 = static_cast<long>(std::ceil((P.xmax + L) / dx - 0.5)) + 1;
      const long k0 = std::max(0L, static_cast<long>(std::floor(P.zmin / dx - 0.5)) - 1);
      const long k1 = static_cast<long>(std::ceil(P.zmax / dx - 0.5)) + 1;
      std::size_t n_inside = 0;
      for (long i = i0; i <= i1; ++i)
        for (long kk = k0; kk <= k1; ++kk)
          {
            const double x = -L + (i + 0.5) * dx, z = (kk + 0.5) * dx;
            const Point  p(x, z);
            if (P.poly.bounded_side(p) == CGAL::ON_UNBOUNDED_SIDE)
              continue;
            ++n_inside;
            double d2 = 1e300;
            for (const auto &e : edges)
              d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(p, e)));
            const double d = std::sqrt(d2);
            sph::StructureSites::Site s;
            s.index = {i, 0, kk};
            s.body  = static_cast<std::int16_t>(k + 1);
            s.wall  = d < thick;
            if (d < dx)
              {
                // the nearest edges; two with different normals: a corner, no normal
                std::array<double, 2> n{0, 0};
                int                   n_near = 0;
                bool                  corner = false;
                for (std::size_t e = 0; e < n_v; ++e)
                  {
                    const double de = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, edges[e])));
                    if (de > d + 1e-6 * dx)
                      continue;
                    if (n_near > 0 && std::abs(n[0] * en[e][0] + n[1] * en[e][1]) < 1 - 1e-9)
                      corner = true;
                    n = en[e];
                    ++n_near;
                  }
                if (!corner)
                  s.normal = {n[0], 0.0, n[1]};
              }
            out.sites.push_back(s);
          }
      if (n_inside == 0)
        throw InputError(where(S, k) + "the polygon is degenerate: no lattice site (spacing " +
                         str(dx) + " m) lies inside it");
      out.names.push_back(S.names[k]);
      out.reference.push_back({0.5 * (P.xmin + P.xmax), 0.0, P.zmin});
      out.box.push_back({P.xmin, 0.0, P.zmin, P.xmax, 0.0, P.zmax});
    }
  } // namespace

  sph::StructureSites make_structure_sites(const RunParameters &prm)
  {
    const auto         &S = prm.structures;
    sph::StructureSites out;
    if (S.files.empty())
      return out;
    if (prm.dimension == 3)
      return make_structure_sites_3d(prm);
    const auto placed = placed_polygons_2d(prm);
    for (std::size_t k = 0; k < placed.size(); ++k)
      add_polygon_sites(prm, k, placed[k], out);
    std::sort(out.sites.begin(), out.sites.end(),
              [](const auto &a, const auto &b) { return a.index < b.index; });
    return out;
  }


  swe::SolidFootprint make_structure_footprint(const RunParameters &prm)
  {
    swe::SolidFootprint out;
    if (prm.structures.files.empty())
      return out;
    // the same reading, placing and checks as the 3D SPH's (the SWE's plan view is the
    // 3D channel's); overlaps below a micrometre of the SWE cell size are ignored
    struct Body
    {
      Mesh                                                       mesh;
      double                                                     z;
      std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
    };
    auto bodies = std::make_shared<std::vector<Body>>();
    for (auto &m : placed_meshes_3d(prm, 1e-9 * prm.swe.cell_size))
      {
        const auto bb = PMP::bbox(m);
        out.boxes.push_back({bb.xmin(), bb.ymin(), bb.zmin(), bb.xmax(), bb.ymax(), bb.zmax()});
        bodies->push_back(Body{std::move(m), bb.zmin() + 1e-3 * (bb.zmax() - bb.zmin()), nullptr});
      }
    for (auto &b : *bodies) // after the vector stops moving: the test keeps a pointer to its mesh
      b.side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(b.mesh);
    out.names = prm.structures.names;
    // the SWE asks once per cell: the box test spares the CGAL query for all but the
    // cells under a structure
    out.body = [bodies, boxes = out.boxes](const double x, const double y) {
      for (std::size_t k = 0; k < bodies->size(); ++k)
        if (x >= boxes[k][0] && x <= boxes[k][3] && y >= boxes[k][1] && y <= boxes[k][4] &&
            (*(*bodies)[k].side)(Point3(x, y, (*bodies)[k].z)) != CGAL::ON_UNBOUNDED_SIDE)
          return static_cast<int>(k);
      return -1;
    };
    return out;
  }
} // namespace tsunamix::geometry
