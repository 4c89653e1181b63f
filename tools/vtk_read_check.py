#!/usr/bin/env python3
"""Reads every file of a gyrosim flow.pvd series with VTK's own XML readers (Debian: python3-vtk9,
the library ParaView is built on) and prints what they hold; exits 1 when a file does not read.
Usage: /usr/bin/python3 tools/vtk_read_check.py RUN_DIR/flow.pvd"""
import os
import re
import sys

import vtk


def main(pvd):
    text = open(pvd).read()
    rows = re.findall(r'<DataSet timestep="([^"]+)" group="" part="(\d)" file="([^"]+)"/>', text)
    if not rows:
        print(f"{pvd}: no data sets", file=sys.stderr)
        return 1
    base = os.path.dirname(pvd)
    bad = 0
    for t, part, name in rows:
        path = os.path.join(base, name)
        reader = vtk.vtkXMLImageDataReader() if name.endswith(".vti") else vtk.vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        data = reader.GetOutput()
        if reader.GetErrorCode() != 0 or data is None or data.GetNumberOfPoints() == 0:
            print(f"t = {t} s {name}: NOT READ", file=sys.stderr)
            bad += 1
            continue
        if name.endswith(".vti"):
            pd = data.GetPointData()
            arrays = ", ".join(f"{pd.GetArray(i).GetName()}[{pd.GetArray(i).GetNumberOfComponents()}]"
                               for i in range(pd.GetNumberOfArrays()))
            print(f"t = {t} s {name}: {data.GetDimensions()} points, spacing {data.GetSpacing()[0]:.4g} m: {arrays}")
        else:
            edges = vtk.vtkFeatureEdges()
            edges.SetInputData(data)
            edges.FeatureEdgesOff()
            edges.ManifoldEdgesOff()
            edges.Update()
            print(f"t = {t} s {name}: {data.GetNumberOfPolys()} triangles, "
                  f"{edges.GetOutput().GetNumberOfLines()} open edges (the disc rims)")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]) if len(sys.argv) == 2 else print(__doc__) or 2)
