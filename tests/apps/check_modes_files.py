#!/usr/bin/python3
"""Check the files `pdamp modes -o FILE.h5` writes for a solid model, as a ParaView user needs them.

Usage: check_modes_files.py FILE.h5 N_MODES

FILE.h5 (the results file) and FILE_shapes.h5 open with h5py; every dataset of both has its
units, the shapes file the results file's provenance attributes; the results file has the modes with
units (modal masses infinite for the modes without cavity z motion) and names the XDMF file; FILE_shapes.xdmf is well-formed XML whose every HDF DataItem names a
dataset that exists in the file it points at with the dimensions it states; the mesh has its nodes
and hexahedra and one vector field per mode. Prints `ok` and exits 0, or prints why and exits 1.
"""
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

import h5py


def fail(why):
    print("check_modes_files: " + why)
    sys.exit(1)


def main():
    results_path, n_modes = sys.argv[1], int(sys.argv[2])
    folder = os.path.dirname(results_path)
    with h5py.File(results_path, "r") as f:
        modes = f["modes"]
        for name in ("frequencies", "modal_masses", "effective_masses", "mode_numbers", "class_order"):
            if modes[name].shape != (n_modes,):
                fail("modes/%s has shape %s" % (name, modes[name].shape))
        for name, dataset in modes.items():
            if "units" not in dataset.attrs:
                fail("modes/%s has no units" % name)
        if modes["frequencies"].attrs["units"] != "Hz":
            fail("modes/frequencies units " + str(modes["frequencies"].attrs["units"]))
        labels = modes.attrs["classes"].split(";")
        if len(labels) != n_modes or labels[0] != "vertical bending 1":
            fail("classes attribute " + modes.attrs["classes"])
        # Modal mass at the cavity: finite for vertical bending, infinite where the mode leaves
        # the cavity centre's z at rest (lateral bending and torsion, by symmetry).
        for label, mass in zip(labels, modes["modal_masses"][()]):
            if label.startswith("vertical bending") != math.isfinite(mass):
                fail("modal mass %g of %s" % (mass, label))
        xdmf_name = modes.attrs["shapes_xdmf"]
        frequencies = list(modes["frequencies"][()])

    xdmf_path = os.path.join(folder, xdmf_name)
    try:
        tree = ElementTree.parse(xdmf_path)
    except (OSError, ElementTree.ParseError) as e:
        fail("XDMF does not parse: %s" % e)
    items = [d for d in tree.iter("DataItem") if d.get("Format") == "HDF"]
    if len(items) != 2 + n_modes:  # nodes, cells, one field per mode
        fail("%d HDF data items in %s" % (len(items), xdmf_name))
    for item in items:
        file_name, _, dataset = item.text.strip().partition(":")
        with h5py.File(os.path.join(folder, file_name), "r") as g:
            if dataset not in g:
                fail("%s names %s:%s, which does not exist" % (xdmf_name, file_name, dataset))
            stated = tuple(int(n) for n in item.get("Dimensions").split())
            if g[dataset].shape != stated:
                fail("%s is %s, the XDMF states %s" % (dataset, g[dataset].shape, stated))
    topology = next(tree.iter("Topology"))
    if topology.get("TopologyType") != "Hexahedron":
        fail("topology " + str(topology.get("TopologyType")))
    fields = [a.get("Name") for a in tree.iter("Attribute") if a.get("AttributeType") == "Vector"]
    if len(fields) != n_modes:
        fail("vector fields " + ", ".join(fields))

    # The shapes file carries the same frequencies and a class per mode.
    with h5py.File(os.path.join(folder, items[0].text.strip().partition(":")[0]), "r") as g:
        if any(abs(a - b) > 1e-12 * b for a, b in zip(g["frequencies_hz"][()], frequencies)):
            fail("frequencies of the shapes file differ from the results file")
        if g.attrs[fields[0] + "_class"] != labels[0]:
            fail("class of %s: %s" % (fields[0], g.attrs[fields[0] + "_class"]))
        # Every dataset with its SI units; the provenance of a results file.
        for name, dataset in g.items():
            if "units" not in dataset.attrs:
                fail("%s of the shapes file has no units" % name)
        expected = {"nodes": "m", "cells": "1", "frequencies_hz": "Hz", fields[0]: "m/(kg^0.5 m)"}
        for name, units in expected.items():
            if g[name].attrs["units"] != units:
                fail("%s of the shapes file in %s, not %s" % (name, g[name].attrs["units"], units))
        for key in ("program", "version", "git_commit", "build_type", "compiler", "command", "parameters", "seed"):
            if key not in g.attrs:
                fail("the shapes file has no root attribute " + key)
    print("ok")


if __name__ == "__main__":
    main()
