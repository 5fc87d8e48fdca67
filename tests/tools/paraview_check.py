"""Open a tsunamix XDMF file in ParaView (pvpython), check it against the
run and render ParaView's default view offscreen (cli.paraview_files).

    xvfb-run -a -s "-screen 0 1024x768x24 +extension GLX -noreset" \
        pvpython paraview_check.py FILE.xmf N_STEPS POINTS_LAST VECTORS PNG

N_STEPS: time steps expected; POINTS_LAST: points of the last step (-1:
any > 0); VECTORS: comma-separated arrays that must be 3-component vectors.
Checks: the time series, one cell per point (particles) or at least one cell
(meshes), the vector arrays, and that the default view (the reader's
default representation, coloured by its default array) draws something:
the rendered image (orientation axes hidden) must have at least 100 pixels
that differ from the background.
"""
import sys

from paraview.simple import (GetActiveViewOrCreate, OpenDataFile, Render, ResetCamera,
                             SaveScreenshot, Show, servermanager)

path, n_steps, n_points, vectors, png = sys.argv[1:6]
n_steps, n_points = int(n_steps), int(n_points)
vectors = [v for v in vectors.split(",") if v]
bad = []
reader = OpenDataFile(path)
if reader is None:
    print("FAIL: ParaView cannot open", path)
    sys.exit(1)
reader.UpdatePipelineInformation()
tv = reader.TimestepValues if hasattr(reader, "TimestepValues") else []
times = [tv] if isinstance(tv, float) else list(tv)
if len(times) != n_steps:
    bad.append("%d time steps, expected %d" % (len(times), n_steps))
if times != sorted(times):
    bad.append("times not increasing")
last = times[-1] if times else 0.0
reader.UpdatePipeline(last)
data = servermanager.Fetch(reader)
blocks = [data.GetBlock(k) for k in range(data.GetNumberOfBlocks())] \
    if data.IsA("vtkMultiBlockDataSet") else [data]
points = sum(b.GetNumberOfPoints() for b in blocks if b is not None)
cells = sum(b.GetNumberOfCells() for b in blocks if b is not None)
if points == 0 or (n_points >= 0 and points != n_points):
    bad.append("%d points at t = %g, expected %s" % (points, last, n_points if n_points >= 0 else "> 0"))
if cells == 0:
    bad.append("no cells (nothing to draw)")
arrays = {}
for b in blocks:
    if b is None:
        continue
    pd = b.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        arrays[pd.GetArrayName(k)] = pd.GetArray(k).GetNumberOfComponents()
for v in vectors:
    if arrays.get(v) != 3:
        bad.append("array %s: %s components, expected a 3-vector" % (v, arrays.get(v)))
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [320, 240]
view.OrientationAxesVisibility = 0
view.ViewTime = last
Show(reader, view)
ResetCamera(view)
Render(view)
SaveScreenshot(png, view, ImageResolution=[320, 240])
# count the pixels that differ from the background (the corner pixel)
import vtk  # noqa: E402
r = vtk.vtkPNGReader()
r.SetFileName(png)
r.Update()
img = r.GetOutput()
nx, ny, _ = img.GetDimensions()
sc = img.GetPointData().GetScalars()
nc = sc.GetNumberOfComponents()
bg = [sc.GetComponent(0, c) for c in range(nc)]
drawn = sum(1 for i in range(nx * ny) if any(abs(sc.GetComponent(i, c) - bg[c]) > 8 for c in range(min(3, nc))))
frac = drawn / float(nx * ny)
# (the empty view of the old particle files had 115 pixels, all of them the
# orientation axes, which are hidden here)
if drawn < 100:
    bad.append("the default view draws %d pixels (empty)" % drawn)
print("%s: %d steps, %d points, %d cells, arrays %s, %.1f %% of the view drawn" % (
    path, len(times), points, cells, sorted(arrays), 100 * frac))
for b in bad:
    print("FAIL", b)
sys.exit(1 if bad else 0)
