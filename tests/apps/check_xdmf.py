#!/usr/bin/python3
"""Check an XDMF file pdamp wrote against the HDF5 file it points at, as ParaView's Xdmf3
readers read it, and summarise it.

Usage: check_xdmf.py FILE.xdmf

Checks: the XML is well-formed; every HDF DataItem names a dataset of the HDF5 file beside it
with exactly the dimensions it states; every Topology has an explicit connectivity (the Xdmf3
readers make no cells without one) of NumberOfElements x NodesPerElement entries, each a node of
its grid's geometry; every Attribute has one value per node; every grid of a temporal
collection has a time. Prints one line per grid name (in order of appearance), `NAME: G grids,
P points, C cells` (points and cells of its last grid), and exits 0, or prints why and exits 1.
"""
import os
import sys
import xml.etree.ElementTree as ElementTree

import h5py
import numpy


def values(item, directory):
    """The numbers a DataItem holds (inline XML or an HDF5 dataset), and its stated dimensions."""
    dims = tuple(int(x) for x in item.get("Dimensions").split())
    if item.get("Format") == "HDF":
        name, path = item.text.strip().split(":", 1)
        with h5py.File(os.path.join(directory, name), "r") as h5:
            if path not in h5:
                raise ValueError("%s: no dataset %s" % (name, path))
            data = h5[path][()]
        if data.shape != dims:
            raise ValueError("%s:%s has shape %s, the XDMF says %s" % (name, path, data.shape, dims))
        return data, dims
    data = numpy.array([float(x) for x in item.text.split()])
    if data.size != int(numpy.prod(dims)):
        raise ValueError("an XML DataItem of %d values, the XDMF says %s" % (data.size, dims))
    return data.reshape(dims), dims


def check_grid(grid, directory):
    """(points, cells) of a Uniform grid, after checking its topology and attributes."""
    geometry = grid.find("Geometry")
    points, _ = values(geometry.find("DataItem"), directory)
    n_points = points.shape[0]
    topology = grid.find("Topology")
    n_elements = int(topology.get("NumberOfElements"))
    per_element = int(topology.get("NodesPerElement", "0"))
    connectivity = topology.find("DataItem")
    if connectivity is None or per_element == 0:
        raise ValueError("grid %s: %s topology without NodesPerElement and connectivity (no cells in Xdmf3)"
                         % (grid.get("Name"), topology.get("TopologyType")))
    nodes, _ = values(connectivity, directory)
    if nodes.size != n_elements * per_element:
        raise ValueError("grid %s: %d connectivity entries for %d x %d" % (grid.get("Name"), nodes.size, n_elements,
                                                                         per_element))
    if nodes.size and (nodes.min() < 0 or nodes.max() >= n_points):
        raise ValueError("grid %s: a node outside 0..%d" % (grid.get("Name"), n_points - 1))
    for attribute in grid.findall("Attribute"):
        data, _ = values(attribute.find("DataItem"), directory)
        if data.shape[0] != n_points:
            raise ValueError("attribute %s: %d values for %d nodes" % (attribute.get("Name"), data.shape[0], n_points))
    return n_points, n_elements


def uniform_grids(grid, has_time=False):
    """(grid, whether a Time holds for it) of every Uniform grid under `grid`."""
    has_time = has_time or grid.find("Time") is not None
    if grid.get("GridType") == "Collection":
        for child in grid.findall("Grid"):
            yield from uniform_grids(child, has_time)
    else:
        yield grid, has_time


def main(argv):
    path = argv[1]
    directory = os.path.dirname(os.path.abspath(path))
    try:
        domain = ElementTree.parse(path).getroot().find("Domain")
        summary = {}  # grid name -> [grids, points, cells] (of its last grid)
        for top in domain.findall("Grid"):
            temporal = top.get("CollectionType") == "Temporal"
            for grid, has_time in uniform_grids(top):
                if temporal and not has_time:
                    raise ValueError("grid %s has no Time in a temporal collection" % grid.get("Name"))
                points, cells = check_grid(grid, directory)
                entry = summary.setdefault(grid.get("Name"), [0, 0, 0])
                entry[0] += 1
                entry[1:] = [points, cells]
        for name, (grids, points, cells) in summary.items():
            print("%s: %d grids, %d points, %d cells" % (name, grids, points, cells))
    except (ValueError, KeyError, AttributeError, ElementTree.ParseError) as e:
        print("check_xdmf: %s: %s" % (path, e))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
