"""What ParaView's Xdmf3 readers make of a pdamp XDMF file: run with `pvbatch pvbatch_counts.py
FILE.xdmf [PICTURE.png]`. For each reader (Xdmf3ReaderS, Xdmf3ReaderT) prints one line per leaf
dataset at the last time, `READER NAME points P cells C` (NAME: the block's label in the
reader's hierarchy, `-` where it has none), and with PICTURE.png renders the file at the last
time (Surface: the beam and the cavity's edges; Point Gaussian scaled by `radius`: the spheres)
into it. Exits 1 when a reader reads no dataset.
"""
import re
import os
import sys

from paraview import simple
from paraview import servermanager
from vtkmodules.vtkCommonCore import vtkIndent


def leaves(data, name=""):
    """(name, dataset) of every leaf of a composite dataset."""
    if data.IsA("vtkMultiBlockDataSet"):
        for i in range(data.GetNumberOfBlocks()):
            meta = data.GetMetaData(i) if data.HasMetaData(i) else None
            child_name = meta.Get(data.NAME()) if meta is not None and meta.Has(data.NAME()) else ""
            child = data.GetBlock(i)
            if child is not None:
                yield from leaves(child, child_name or name)
    elif data.IsA("vtkMultiPieceDataSet"):
        for i in range(data.GetNumberOfPieces()):
            piece = data.GetPiece(i)
            if piece is not None:
                yield (name or "piece%d" % i), piece
    else:
        yield name, data


def main(argv):
    # Absolute: the Xdmf3 readers join a bare file name with itself to find the HDF5 file.
    path = os.path.abspath(argv[1])
    found = 0
    for reader_name in ("Xdmf3ReaderS", "Xdmf3ReaderT"):
        reader = getattr(simple, reader_name)(FileName=[path])
        times = reader.TimestepValues
        last = times[-1] if times else 0.0
        reader.UpdatePipeline(last)
        data = servermanager.Fetch(reader)
        hierarchy = reader.GetDataInformation().DataInformation.GetHierarchy()
        labels = re.findall(r'<(?!Root )[A-Za-z0-9_]+ [^>]*label="([^"]*)"',
                            hierarchy.SerializeToXML(vtkIndent())) if hierarchy else []
        for k, (_, block) in enumerate(leaves(data)):
            found += 1
            name = labels[k] if reader_name == "Xdmf3ReaderT" and k < len(labels) else "-"
            print("%s %s points %d cells %d" % (reader_name, name, block.GetNumberOfPoints(), block.GetNumberOfCells()))
        if len(argv) > 2 and reader_name == "Xdmf3ReaderT":
            view = simple.GetActiveViewOrCreate("RenderView")
            view.ViewSize = [900, 600]
            view.ViewTime = last
            lines = simple.Show(reader, view)
            lines.Representation = "Surface"
            lines.LineWidth = 2.0
            spheres = simple.Show(simple.Threshold(Input=reader, Scalars=["POINTS", "radius"],
                                                   LowerThreshold=1e-9, UpperThreshold=1.0), view)
            spheres.SetRepresentationType("Point Gaussian")
            spheres.ScaleByArray = 1
            spheres.SetScaleArray = ["POINTS", "radius"]
            spheres.UseScaleFunction = 0 # the radius itself, times GaussianRadius
            spheres.GaussianRadius = 1.0
            view.CameraPosition = [0.0, -1.0, 0.0] # from the side: gravity down the picture
            view.CameraViewUp = [0.0, 0.0, 1.0]
            view.ResetCamera()
            simple.SaveScreenshot(argv[2], view)
        simple.Delete(reader)
    return 0 if found > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
