"""ParaView's built-in OpenFOAM reader (the one `paraFoam -builtin` uses)
opens a case written by the bridge and meshed by blockMesh, and sees the same
field: as many cells as the bridge wrote, and the integral of alpha.metal
equal to the bridge's metal volume within 1e-5. The reader hands ParaView
32-bit floats: points rounded by up to 6e-8 of coordinates up to ~1e-3 m
move a 1e-5 m cell edge by up to ~1e-5 of itself, the bound used here (seen:
7e-8). Run with pvpython: pvpython paraview_reads_case.py CASE."""
import os
import sys

from paraview import servermanager
from paraview.simple import IntegrateVariables, MergeBlocks, OpenFOAMReader

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow"))
from pbf_study.bridge import read_dictionary  # noqa: E402

case = sys.argv[1]
summary = read_dictionary(case + "/constant/voxeliseSummary")

name = case.rstrip("/").split("/")[-1]
# The bridge's fields are in 0/, which the reader skips unless told not to
# (and it lists the fields again only on Refresh).
reader = OpenFOAMReader(FileName="%s/%s.foam" % (case, name))
reader.SkipZeroTime = 0
reader.Refresh()
reader.UpdatePipelineInformation()
reader.MeshRegions = ["internalMesh"]
reader.CellArrays = ["alpha.metal", "T"]
reader.UpdatePipeline(0.0)

mesh = servermanager.Fetch(MergeBlocks(Input=reader))
cells = mesh.GetNumberOfCells()
integral = servermanager.Fetch(IntegrateVariables(Input=reader))
metal = integral.GetCellData().GetArray("alpha.metal").GetValue(0)
temperature = mesh.GetCellData().GetArray("T").GetRange()

expected = float(summary["metalVolume"])
print("ParaView: %d cells (bridge wrote %s), integral of alpha.metal %.12g m^3 (bridge %.12g), T %s"
      % (cells, summary["cells"], metal, expected, temperature))
ok = cells == int(summary["cells"]) and abs(metal / expected - 1) < 1e-5 and temperature[0] > 0
sys.exit(0 if ok else 1)
