#!/usr/bin/python3
"""Peer benchmark: VTK's vtkStreamTracer on the same field, seeds and step as flowcave.

Run with Debian's python (python3-vtk9 lives there, not in pyenv):
  /usr/bin/python3 bench/peers/vtk_stream_tracer.py --field tornado.vti --seeds seeds.txt \
      --step 0.25 --step-unit cell --max-steps 500 --runs 5
Prints one JSON line like flowcave's `bench trace`. The step is converted to world units
(VTK's CELL_LENGTH_UNIT measures the cell diagonal, flowcave's cell unit the smallest spacing).
"""
import argparse
import json
import statistics
import time

import vtk
from vtk.util.numpy_support import numpy_to_vtk
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--field", required=True, help=".vti written by flowcave trace --write-field")
    ap.add_argument("--seeds", required=True, help="seed file written by flowcave trace --write-seeds")
    ap.add_argument("--step", type=float, default=0.25)
    ap.add_argument("--step-unit", choices=["cell", "world"], default="cell")
    ap.add_argument("--max-steps", type=int, default=500)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--no-vorticity", action="store_true", help="skip VTK's vorticity/rotation (its default computes them)")
    a = ap.parse_args()

    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(a.field)
    reader.Update()
    image = reader.GetOutput()
    step = a.step * (min(image.GetSpacing()) if a.step_unit == "cell" else 1.0)

    pts = np.loadtxt(a.seeds, comments="#", dtype=np.float64).reshape(-1, 3)
    seeds = vtk.vtkPolyData()
    vp = vtk.vtkPoints()
    vp.SetData(numpy_to_vtk(pts, deep=True))
    seeds.SetPoints(vp)

    tracer = vtk.vtkStreamTracer()
    tracer.SetInputData(image)
    tracer.SetSourceData(seeds)
    tracer.SetIntegratorTypeToRungeKutta4()
    tracer.SetIntegrationStepUnit(vtk.vtkStreamTracer.LENGTH_UNIT)
    tracer.SetInitialIntegrationStep(step)
    tracer.SetMaximumNumberOfSteps(a.max_steps)
    tracer.SetMaximumPropagation(1e30)
    tracer.SetTerminalSpeed(1e-7)
    tracer.SetIntegrationDirectionToForward()
    # VTK's default computes vorticity and the ribbon rotation angle: its counterpart of
    # flowcave's ribbon frame (--frame linearized); --no-vorticity is the plain streamline.
    tracer.SetComputeVorticity(not a.no_vorticity)

    secs = []
    for _ in range(a.runs + 1):  # first run is a warm-up
        tracer.Modified()
        t0 = time.perf_counter()
        tracer.Update()
        secs.append(time.perf_counter() - t0)
    secs = secs[1:]
    out = tracer.GetOutput()
    med = statistics.median(secs)
    print(json.dumps({
        "bench": "trace_peer_vtkStreamTracer",
        "vtk": vtk.vtkVersion.GetVTKVersion(),
        "seeds": len(pts),
        "max_steps": a.max_steps,
        "step_world": step,
        "vorticity": not a.no_vorticity,
        "runs": a.runs,
        "seconds": med,
        "seconds_min": min(secs),
        "lines": out.GetNumberOfLines(),
        "vertices": out.GetNumberOfPoints(),
        "vertices_per_s": out.GetNumberOfPoints() / med if med > 0 else 0.0,
    }))


if __name__ == "__main__":
    main()
