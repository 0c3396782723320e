#!/usr/bin/python3
"""Write the start files of the shaken-cavity benchmark scene (LAMMPS `read_data` format,
atom_style sphere: `id type diameter density x y z`), read by both `pdamp shake`/`pdamp bench`
(particles/start_file) and the LAMMPS deck bench/in.lammps, so both codes start from the same
positions.

    scripts/make_start_files.py [OUTDIR]      (default: apps/cases/peers)

The cavity is the benchmark's 9.45 (x) x 6.68 (y) x 9.45 (z) mm box with its inside corner at
the origin. Spheres sit on a simple-cubic lattice of pitch 1.04 d, centred in x and y and
starting at the floor, each displaced by a uniform random offset of at most 0.45 (pitch - d)
per axis (so no two spheres and no sphere and wall overlap). One random stream, seeded with
20030264, serves the fills in the order 1, 64, 512; the single 6.35 mm sphere sits centred
0.1 mm above the floor. The box bounds in the header leave a 0.5 mm margin around the cavity
and room above it for the 2 A lift of a (1 - cos) shake of 5 g at 40 Hz.
"""
import math
import os
import random
import sys

CAVITY = (9.45e-3, 6.68e-3, 9.45e-3)  # inside x, y, z [m]
DENSITY = 7900.0  # stainless steel [kg/m^3]
FILLS = ((1, 6.35e-3), (64, 1.59e-3), (512, 0.79e-3))  # count, diameter [m]
SEED = 20030264
PITCH = 1.04  # lattice pitch in diameters
MARGIN = 0.5e-3  # header box margin [m]
LIFT = 2.0 * 5.0 * 9.81 / (2.0 * math.pi * 40.0) ** 2  # 2 A of the 5 g, 40 Hz shake [m]


def lattice_fill(count, diameter, stream):
    lx, ly, lz = CAVITY
    if count == 1:
        return [(lx / 2, ly / 2, diameter / 2 + 0.1e-3)]
    pitch = PITCH * diameter
    nx, ny = int(lx // pitch), int(ly // pitch)
    x0, y0 = (lx - nx * pitch) / 2, (ly - ny * pitch) / 2
    jitter = 0.45 * (pitch - diameter)
    spheres, layer = [], 0
    while len(spheres) < count:
        for j in range(ny):
            for i in range(nx):
                if len(spheres) == count:
                    break
                spheres.append((x0 + (i + 0.5) * pitch + stream.uniform(-jitter, jitter),
                                y0 + (j + 0.5) * pitch + stream.uniform(-jitter, jitter),
                                (layer + 0.5) * pitch + stream.uniform(-jitter, jitter)))
        layer += 1
    if layer * pitch >= lz:
        sys.exit(f"make_start_files: {count} spheres of {diameter} m do not fit the cavity")
    return spheres


def assert_clear(spheres, diameter):
    r = diameter / 2
    for p in spheres:
        for axis in range(3):
            assert r <= p[axis] <= CAVITY[axis] - r, p
    for a in range(len(spheres)):
        for b in range(a + 1, len(spheres)):
            assert math.dist(spheres[a], spheres[b]) >= diameter, (a, b)


def write(path, count, diameter, spheres):
    lx, ly, lz = CAVITY
    with open(path, "w") as f:
        f.write(f"Olson damper fill {count} x {diameter * 1e3:.2f} mm, seed {SEED}\n\n")
        f.write(f"{count} atoms\n1 atom types\n\n")
        f.write(f"{-MARGIN:.6e} {lx + MARGIN:.6e} xlo xhi\n")
        f.write(f"{-MARGIN:.6e} {ly + MARGIN:.6e} ylo yhi\n")
        f.write(f"{-MARGIN:.6e} {lz + LIFT + MARGIN:.6e} zlo zhi\n\n")
        f.write("Atoms\n\n")
        for i, (x, y, z) in enumerate(spheres, 1):
            f.write(f"{i} 1 {diameter:.6e} {DENSITY:.1f} {x:.9e} {y:.9e} {z:.9e}\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "apps", "cases", "peers")
    os.makedirs(out, exist_ok=True)
    stream = random.Random(SEED)
    for count, diameter in FILLS:
        spheres = lattice_fill(count, diameter, stream)
        assert_clear(spheres, diameter)
        path = os.path.join(out, f"data.fill{count}")
        write(path, count, diameter, spheres)
        mass = count * DENSITY * math.pi / 6 * diameter ** 3
        print(f"make_start_files: {path}: {count} x {diameter * 1e3:.2f} mm, {mass * 1e3:.4f} g")


if __name__ == "__main__":
    main()
