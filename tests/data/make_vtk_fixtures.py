#!/usr/bin/python3
"""Writes the small files in tests/data with VTK itself (Debian's python3-vtk9), so the readers
are tested against what ParaView users actually bring, not only against flowcave's writers.

Field: 4 x 3 x 2 samples, origin (1, 2, 3), spacing (0.5, 0.25, 2), and at grid index (i, j, k)
the vector (i + 10 j + 100 k, -i, 0.5 k) (tests check this formula). A second point array
"pressure" (1 component) makes the readers pick the right one.
Lines: two polylines (3 and 2 points) with point data "speed" and cell data "id".
Run: /usr/bin/python3 tests/data/make_vtk_fixtures.py tests/data
"""
import sys
import vtk

out = sys.argv[1] if len(sys.argv) > 1 else "."

img = vtk.vtkImageData()
img.SetDimensions(4, 3, 2)
img.SetOrigin(1, 2, 3)
img.SetSpacing(0.5, 0.25, 2)
vec = vtk.vtkFloatArray(); vec.SetName("velocity"); vec.SetNumberOfComponents(3)
pre = vtk.vtkFloatArray(); pre.SetName("pressure")
for k in range(2):
    for j in range(3):
        for i in range(4):
            vec.InsertNextTuple3(i + 10 * j + 100 * k, -i, 0.5 * k)
            pre.InsertNextValue(7.0)
img.GetPointData().AddArray(pre)
img.GetPointData().SetVectors(vec)

for name, binary in (("field_legacy_ascii.vtk", False), ("field_legacy_binary.vtk", True)):
    w = vtk.vtkStructuredPointsWriter()
    w.SetInputData(img)
    w.SetFileName(f"{out}/{name}")
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    w.Write()

def vti(name, mode, compress, header64=False):
    w = vtk.vtkXMLImageDataWriter()
    w.SetInputData(img)
    w.SetFileName(f"{out}/{name}")
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary, "appended": w.SetDataModeToAppended}[mode]()
    if mode == "appended":
        w.EncodeAppendedDataOff()
    if compress:
        w.SetCompressorTypeToZLib()
    else:
        w.SetCompressorTypeToNone()
    if header64:
        w.SetHeaderTypeToUInt64()
    w.Write()

vti("field_ascii.vti", "ascii", False)
vti("field_binary.vti", "binary", False)
vti("field_binary_zlib.vti", "binary", True)
vti("field_appended_zlib64.vti", "appended", True, header64=True)
vti("field_appended_raw.vti", "appended", False)

pts = vtk.vtkPoints()
for p in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (5, 5, 5), (6, 5, 5)]:
    pts.InsertNextPoint(p)
lines = vtk.vtkCellArray()
lines.InsertNextCell(3); [lines.InsertCellPoint(i) for i in (0, 1, 2)]
lines.InsertNextCell(2); [lines.InsertCellPoint(i) for i in (3, 4)]
pd = vtk.vtkPolyData(); pd.SetPoints(pts); pd.SetLines(lines)
speed = vtk.vtkFloatArray(); speed.SetName("speed")
for v in (0.5, 1.5, 2.5, 3.5, 4.5):
    speed.InsertNextValue(v)
pd.GetPointData().AddArray(speed)
ids = vtk.vtkFloatArray(); ids.SetName("id")
for v in (10, 20):
    ids.InsertNextValue(v)
pd.GetCellData().AddArray(ids)
for name, binary in (("lines_ascii.vtk", False), ("lines_binary.vtk", True)):
    w = vtk.vtkPolyDataWriter()
    w.SetInputData(pd)
    w.SetFileName(f"{out}/{name}")
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    w.Write()
