#!/usr/bin/env python3
"""Write meshes/solid_bar.msh: the solid cantilever's base hexahedral mesh (refinement 0) as a
Gmsh 2.2 ASCII file, the same mesh as fem/solid/solid_geometry.cc generates (its rule is
repeated here; tests/fem/solid checks that both give the same modes).

Physical tags: hexahedra 1 (material id, unused), quadrilaterals 1 on the clamped root face
x = 0 and 2 on the cavity footprint of the top face (deal.II's GridIn turns them into
boundary ids). Frame: x along the beam from the root, y across, z up, neutral axis at z = 0.
Scene values: docs/design.md section 1 (fem/parameters.h defaults).

Usage: scripts/write_solid_mesh.py [output.msh]   (default meshes/solid_bar.msh)
"""
import math
import os
import sys

# Beam and cavity (fem/parameters.h defaults) [m].
L, B, H = 0.3048, 0.0381, 4.45e-3
CAV_LENGTH, CAV_WIDTH, SETBACK = 6.68e-3, 9.45e-3, 5.0e-3
WALL = 1.6e-3  # cavity_wall_thickness (solid_geometry.h)
GRADING = 1.1  # solid_root_grading (solid_geometry.h)


def footprint():
    xc = L - SETBACK
    x_min = xc - 0.5 * CAV_LENGTH - WALL
    x_max = xc + 0.5 * CAV_LENGTH + WALL
    if L - x_max < WALL:
        x_max = L
    y_max = min(0.5 * CAV_WIDTH + WALL, 0.5 * B)
    return x_min, x_max, -y_max, y_max


def steps(length, n):
    return [length / n] * n


def layout():
    x_min, x_max, y_min, y_max = footprint()
    n_root = max(1, math.ceil(x_min / (0.5 * B)))
    # Root part graded towards the clamp by GRADING per element (solid_root_grading).
    xs, size = [], x_min * (GRADING - 1.0) / (GRADING ** n_root - 1.0)
    for i in range(n_root):
        xs.append(size if i + 1 < n_root else x_min - sum(xs))
        size *= GRADING
    xs += steps(x_max - x_min, 1)
    if x_max < L:
        xs += steps(L - x_max, 1)
    side = y_min + 0.5 * B
    ys = ([side] if side > 0 else []) + [y_max - y_min] + ([side] if side > 0 else [])
    zs = [H]
    return xs, ys, zs


def coordinates(start, step_list):
    # Cumulative sums from the start, as GridGenerator::subdivided_hyper_rectangle does.
    out, c = [start], start
    for s in step_list:
        c += s
        out.append(c)
    return out


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "meshes", "solid_bar.msh")
    xs, ys, zs = layout()
    X, Y, Z = coordinates(0.0, xs), coordinates(-0.5 * B, ys), coordinates(-0.5 * H, zs)
    nx, ny, nz = len(xs), len(ys), len(zs)

    def node(i, j, k):  # 1-based Gmsh node number, x fastest
        return 1 + i + (nx + 1) * (j + (ny + 1) * k)

    x_min, x_max, y_min, y_max = footprint()
    elements = []
    for k in range(nz):  # hexahedra, Gmsh order: bottom face counter-clockwise, then top
        for j in range(ny):
            for i in range(nx):
                elements.append((5, 1, [node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                                        node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                                        node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)]))
    for k in range(nz):  # clamped root face
        for j in range(ny):
            elements.append((3, 1, [node(0, j, k), node(0, j + 1, k), node(0, j + 1, k + 1),
                                    node(0, j, k + 1)]))
    for j in range(ny):  # footprint on the top face
        for i in range(nx):
            xc, yc = 0.5 * (X[i] + X[i + 1]), 0.5 * (Y[j] + Y[j + 1])
            if x_min < xc < x_max and y_min < yc < y_max:
                elements.append((3, 2, [node(i, j, nz), node(i + 1, j, nz),
                                        node(i + 1, j + 1, nz), node(i, j + 1, nz)]))

    with open(out, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n")
        f.write("$PhysicalNames\n3\n2 1 \"root\"\n2 2 \"cavity_footprint\"\n3 1 \"bar\"\n"
                "$EndPhysicalNames\n")
        f.write("$Nodes\n%d\n" % ((nx + 1) * (ny + 1) * (nz + 1)))
        for k in range(nz + 1):
            for j in range(ny + 1):
                for i in range(nx + 1):
                    f.write("%d %.17g %.17g %.17g\n" % (node(i, j, k), X[i], Y[j], Z[k]))
        f.write("$EndNodes\n$Elements\n%d\n" % len(elements))
        for n, (etype, tag, nodes) in enumerate(elements, start=1):
            f.write("%d %d 2 %d %d %s\n" % (n, etype, tag, tag, " ".join(map(str, nodes))))
        f.write("$EndElements\n")
    print("wrote %s: %d hexahedra" % (out, nx * ny * nz))


if __name__ == "__main__":
    main()
