#!/usr/bin/python3
"""Peer benchmark: VTK rendering the same tube mesh as `flowcave bench render`, opaque and
transparent with depth peeling, at the same size on the same machine. Needs a display for
VTK's OpenGL window: run under xvfb-run.
  build/master/flowcave bench render --write-mesh /tmp/mesh.vtk
  xvfb-run -a -s "-screen 0 1920x1080x24" /usr/bin/python3 bench/peers/vtk_render.py /tmp/mesh.vtk --runs 3
Prints JSON lines like flowcave's (bench, mode, width, height, triangles, median_ms).
"""
import argparse
import json
import statistics
import time

import vtk


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--width", type=int, default=1920)
    ap.add_argument("--height", type=int, default=1080)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--peels", type=int, default=16, help="depth peeling layers (VTK's maximum)")
    a = ap.parse_args()

    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(a.mesh)
    reader.ReadAllNormalsOn()
    reader.Update()
    mesh = reader.GetOutput()

    # One window for both modes: a second X window in the same process is not always granted.
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer = vtk.vtkRenderer()
    renderer.AddActor(actor)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(a.width, a.height)
    window.SetAlphaBitPlanes(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    for mode in ("opaque", "depth_peeling"):
        if mode == "depth_peeling":
            actor.GetProperty().SetOpacity(0.5)
            renderer.SetUseDepthPeeling(1)
            renderer.SetMaximumNumberOfPeels(a.peels)
            renderer.SetOcclusionRatio(0.0)
        window.Render()  # warm-up: upload, shader compile
        times = []
        for i in range(a.runs):
            renderer.GetActiveCamera().Azimuth(1.0)
            t0 = time.perf_counter()
            window.Render()
            times.append(time.perf_counter() - t0)
        print(json.dumps({"bench": "render_peer_vtk", "mode": mode, "width": a.width, "height": a.height,
                          "triangles": mesh.GetNumberOfCells(), "median_ms": 1e3 * statistics.median(times),
                          "vtk": vtk.vtkVersion.GetVTKVersion()}))


if __name__ == "__main__":
    main()
