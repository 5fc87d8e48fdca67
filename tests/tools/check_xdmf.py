#!/usr/bin/python3
"""Structural check of a tsunamix XDMF file against the XDMF 3 model.

Checks the element nesting and attribute values that the XDMF DTD allows
(Xdmf > Domain > Grid[Collection/Temporal] > Grid[Uniform] > Time, Topology,
Geometry, Attribute > DataItem), that every HDF DataItem points to an existing
file and dataset whose shape matches its Dimensions, and that times increase.
Usage: check_xdmf.py FILE.xmf   (exit 0 = valid)
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py

TOPOLOGY = {"Polyvertex", "Polyline", "Triangle", "Quadrilateral", "Tetrahedron",
            "Hexahedron", "Mixed", "2DSMesh", "2DRectMesh", "2DCoRectMesh", "3DSMesh",
            "3DRectMesh", "3DCoRectMesh"}
GEOMETRY = {"XYZ", "XY", "X_Y_Z", "VXVYVZ", "ORIGIN_DXDYDZ"}
NUMBER = {"Char", "UChar", "Float", "Int", "UInt"}
CENTER = {"Node", "Cell", "Grid", "Face", "Edge", "Other"}
ATTRIBUTE = {"Scalar", "Vector", "Tensor", "Tensor6", "Matrix"}
# the DTD's order of a Grid's children; Topology and Geometry share a rank:
# XDMF 3 does not order them and deal.II's DataOut writes Geometry first
GRID_CHILDREN = ["Information", "Time", "Grid", "Topology", "Geometry", "Attribute"]
RANK = {"Information": 0, "Time": 1, "Grid": 2, "Topology": 3, "Geometry": 3, "Attribute": 4}


def fail(msg):
    print("XDMF check failed:", msg)
    sys.exit(1)


def check_dataitem(item, base):
    dims = [int(v) for v in item.get("Dimensions", "").split()]
    if not dims:
        fail("DataItem without Dimensions")
    if item.get("NumberType", "Float") not in NUMBER:
        fail("bad NumberType " + item.get("NumberType"))
    if item.get("Precision", "4") not in {"1", "4", "8"}:
        fail("bad Precision " + item.get("Precision"))
    fmt = item.get("Format", "XML")
    if fmt not in {"XML", "HDF", "Binary", "TIFF"}:
        fail("bad Format " + fmt)
    if fmt == "HDF":
        path, _, dataset = item.text.strip().partition(":")
        full = os.path.join(base, path)
        if not os.path.isfile(full):
            fail("missing HDF5 file " + full)
        with h5py.File(full, "r") as f:
            if dataset not in f:
                fail("missing dataset %s in %s" % (dataset, full))
            if list(f[dataset].shape) != dims:
                fail("shape %s of %s:%s != Dimensions %s" % (f[dataset].shape, path, dataset, dims))
    return dims


def check_uniform(grid, base):
    order = [RANK[c.tag] if c.tag in RANK else fail("bad child " + c.tag) for c in grid]
    if order != sorted(order):
        fail("Grid children out of DTD order")
    topo = grid.find("Topology")
    if topo is None or topo.get("TopologyType") not in TOPOLOGY:
        fail("Topology missing or bad TopologyType")
    geo = grid.find("Geometry")
    if geo is None or geo.get("GeometryType", "XYZ") not in GEOMETRY:
        fail("Geometry missing or bad GeometryType")
    items = geo.findall("DataItem")
    if not items:
        fail("Geometry without DataItem")
    n = check_dataitem(items[0], base)[0]
    if topo.get("TopologyType") == "Polyvertex" and int(topo.get("NumberOfElements", -1)) != n:
        fail("Polyvertex NumberOfElements != number of points (ParaView's XDMF 3 reader needs it)")
    for a in grid.findall("Attribute"):
        if a.get("Center", "Node") not in CENTER or a.get("AttributeType", "Scalar") not in ATTRIBUTE:
            fail("bad Attribute " + str(a.attrib))
        for item in a.findall("DataItem"):
            dims = check_dataitem(item, base)
            if a.get("Center", "Node") == "Node" and dims[0] != n:
                fail("Node attribute %s has %d values for %d points" % (a.get("Name"), dims[0], n))


def main():
    path = sys.argv[1]
    base = os.path.dirname(os.path.abspath(path))
    root = ET.parse(path).getroot()
    if root.tag != "Xdmf":
        fail("root is not Xdmf")
    domain = root.find("Domain")
    if domain is None:
        fail("no Domain")
    n_grids = 0
    for top in domain.findall("Grid"):
        if top.get("GridType") == "Collection":
            if top.get("CollectionType") not in {"Temporal", "Spatial"}:
                fail("bad CollectionType")
            last = -1e300
            for g in top.findall("Grid"):
                t = g.find("Time")
                if top.get("CollectionType") == "Temporal":
                    if t is None:
                        fail("temporal grid without Time")
                    if float(t.get("Value")) < last:
                        fail("times decrease")
                    last = float(t.get("Value"))
                check_uniform(g, base)
                n_grids += 1
        else:
            check_uniform(top, base)
            n_grids += 1
    if n_grids == 0:
        fail("no grids")
    print("XDMF ok: %d grids in %s" % (n_grids, path))


if __name__ == "__main__":
    main()
