#!/usr/bin/python3
"""Renders a flowcave mesh (.vtk from `flowcave extrude`) to PNG with VTK, for the README until
flowcave's own renderer exists (issue 4). Needs a display: run under xvfb-run.
  xvfb-run -a /usr/bin/python3 docs/render_mesh_preview.py mesh.vtk docs/tornado_extruded.png
"""
import sys
import vtk

reader = vtk.vtkPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.ReadAllScalarsOn()
reader.ReadAllNormalsOn()
reader.Update()
mesh = reader.GetOutput()
mesh.GetPointData().SetActiveScalars("value")

lut = vtk.vtkLookupTable()
lut.SetHueRange(0.62, 0.0)
lut.Build()
mapper = vtk.vtkPolyDataMapper()
mapper.SetInputData(mesh)
mapper.SetLookupTable(lut)
mapper.SetScalarRange(0.0, 1.0)
actor = vtk.vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetSpecular(0.3)

renderer = vtk.vtkRenderer()
renderer.AddActor(actor)
renderer.SetBackground(0.08, 0.08, 0.1)
camera = renderer.GetActiveCamera()
camera.SetPosition(0.5, -2.1, 1.25)
camera.SetFocalPoint(0.5, 0.5, 0.45)
camera.SetViewUp(0, 0, 1)
renderer.ResetCameraClippingRange()

window = vtk.vtkRenderWindow()
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
window.SetSize(960, 720)
window.Render()
grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
grab.Update()
writer = vtk.vtkPNGWriter()
writer.SetFileName(sys.argv[2])
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
