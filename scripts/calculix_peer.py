#!/usr/bin/env python3
"""The CalculiX peer of issue 11, measured on this machine: the default ring-only tyre
(uninflated, no sidewall mass, consistent mass) as C3D8I bricks, solved by CalculiX's full 3-D
`*FREQUENCY` and by its `*CYCLIC SYMMETRY MODEL` on a one-element sector, against
`tyrering modes --variant ring-only` (the shell treadband, cyclic and 3-D paths) in one run.

Usage: scripts/calculix_peer.py [--tyrering target/release/tyrering] [--ccx ccx]
       [--workdir /tmp/ccx-peer] [--repeat 3]
       [--mesh 90x12x2 (around x across x through the thickness)] [--sector-only]

`--sector-only` skips the full 3-D CalculiX run (minutes on a refined mesh) and compares the
cyclic runs; `--write-fixture FILE` writes CalculiX's lowest 80 frequencies in the format of
tests/fixtures/calculix_ring_only_*.txt.

The model, as the paper's ring (Section 3.2-3.3) with the Table 5 style constants that
`tyrering ring --json` prints for the default config:
- treadband: mid-surface radius R = outer_radius - h/2, width b, thickness h, E', nu, rho of the
  config; 90 elements around, 12 across, 2 through the thickness (C3D8I, incompatible modes, so
  that a brick layer bends without shear locking; CalculiX manual, element C3D8I);
- sidewall: the paper's edge springs (Section 3.3, `sidewall.placement = "edges"`): each of the
  two edge node rows of the mid-surface carries k A_ring / 2 per direction, A_ring = 2 pi R b,
  lumped equally on its 90 nodes, as SPRINGA elements to held ground nodes along the radial,
  tangential and axial directions at the node;
- no prestress, no sidewall mass, no damping: the parts both programs model alike.
The bricks see the through-thickness stress that the shell's plane-stress law drops, so the two
models are not the same discretization: their frequencies agree to the shell/solid modelling
difference (printed), and the timings compare two solvers of the same physical question.

Only the Python standard library is used; CalculiX is Debian's `calculix-ccx` (ccx 2.20).
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

CIRC, AXIAL, LAYERS = 90, 12, 2
MODES_PER_DIAMETER, MAX_DIAMETER, FULL_MODES = 10, 14, 80


def ring_parameters(tyrering, workdir):
    """The ring and its spring constants from `tyrering ring --json` (Eqs. 19-28), the width and
    Poisson's ratio from the default config that `tyrering init` writes."""
    out = subprocess.run([tyrering, "ring", "--json", "-"], check=True, capture_output=True)
    ring = json.loads(out.stdout)["ring"]
    path = os.path.join(workdir, "default.toml")
    if os.path.exists(path):
        os.remove(path)
    subprocess.run([tyrering, "init", path], check=True, capture_output=True)
    treadband = open(path).read().split("[treadband]")[1].split("\n[")[0]
    value = lambda key: float(re.search(rf"^{key} = ([0-9.eE+-]+)", treadband, re.M).group(1))
    return {
        "R": ring["radius"],
        "h": ring["thickness"],
        "E": ring["youngs_modulus"],
        "rho": ring["density"],
        "nu": value("poisson_ratio"),
        "b": value("width"),
        "k_radial": ring["radial_stiffness"],
        "k_tangential": ring["tangential_stiffness"],
        "k_axial": ring["axial_stiffness"],
    }


def node_id(i, j, k, columns):
    """Node of column i (around), row j (across), layer k (through the thickness)."""
    return 1 + k + (LAYERS + 1) * (j + (AXIAL + 1) * i)


def deck(p, sectors_modelled):
    """An input deck: the whole ring (sectors_modelled = CIRC) or one element sector (= 1)."""
    columns = sectors_modelled + 1 if sectors_modelled < CIRC else CIRC
    dtheta = 2 * math.pi / CIRC
    lines = ["*HEADING", f"tyrering peer: ring-only, {sectors_modelled} of {CIRC} sectors", "*NODE"]
    for i in range(columns):
        th = i * dtheta
        for j in range(AXIAL + 1):
            y = -p["b"] / 2 + p["b"] * j / AXIAL
            for k in range(LAYERS + 1):
                r = p["R"] - p["h"] / 2 + p["h"] * k / LAYERS
                # spin axis y; theta from x towards z, as tyrering's geometry
                lines.append(f"{node_id(i, j, k, columns)}, {r * math.cos(th):.12e}, "
                             f"{y:.12e}, {r * math.sin(th):.12e}")
    lines.append("*ELEMENT, TYPE=C3D8I, ELSET=RING")
    eid = 0
    for i in range(sectors_modelled):
        i1 = (i + 1) % columns if sectors_modelled == CIRC else i + 1
        for j in range(AXIAL):
            for k in range(LAYERS):
                eid += 1
                # the inner face (layer k) with its right-hand normal pointing outwards
                # (axial, then circumferential), then the outer face in the same order
                n = [node_id(i, j, k, columns), node_id(i, j + 1, k, columns),
                     node_id(i1, j + 1, k, columns), node_id(i1, j, k, columns),
                     node_id(i, j, k + 1, columns), node_id(i, j + 1, k + 1, columns),
                     node_id(i1, j + 1, k + 1, columns), node_id(i1, j, k + 1, columns)]
                lines.append(f"{eid}, " + ", ".join(map(str, n)))
    # edge springs on the mid-surface edge rows; in the sector only on column 0 (its own nodes;
    # column 1 is the next sector's column 0)
    spring_columns = range(CIRC) if sectors_modelled == CIRC else range(1)
    area = 2 * math.pi * p["R"] * p["b"]
    per_node = {d: p[f"k_{d}"] * area / 2 / CIRC for d in ("radial", "tangential", "axial")}
    edge = [(i, j) for i in spring_columns for j in (0, AXIAL)]
    # each spring is a SPRINGA between the edge node and a ground node 10 mm away along the
    # spring's direction (radial, tangential, axial at the node), held by *BOUNDARY: a linear
    # SPRINGA acts along that line, so no local coordinate system is needed
    ground_base = 1 + (LAYERS + 1) * (AXIAL + 1) * columns
    lines.append("*NODE, NSET=GROUND")
    springs = {d: [] for d in per_node}
    gid = ground_base
    for i, j in edge:
        th = i * dtheta
        y = -p["b"] / 2 + p["b"] * j / AXIAL
        x = (p["R"] * math.cos(th), y, p["R"] * math.sin(th))
        directions = {"radial": (math.cos(th), 0.0, math.sin(th)),
                      "tangential": (-math.sin(th), 0.0, math.cos(th)),
                      "axial": (0.0, 1.0, 0.0)}
        for d, v in directions.items():
            g = [x[c] + 0.01 * v[c] for c in range(3)]
            lines.append(f"{gid}, {g[0]:.12e}, {g[1]:.12e}, {g[2]:.12e}")
            springs[d].append((node_id(i, j, LAYERS // 2, columns), gid))
            gid += 1
    for d, pairs in springs.items():
        lines.append(f"*ELEMENT, TYPE=SPRINGA, ELSET=S{d.upper()}")
        for n, g in pairs:
            eid += 1
            lines.append(f"{eid}, {n}, {g}")
        lines += [f"*SPRING, ELSET=S{d.upper()}", "", f"{per_node[d]:.12e}"]
    lines += ["*BOUNDARY", "GROUND, 1, 3"]
    lines += ["*MATERIAL, NAME=TREAD", "*ELASTIC", f"{p['E']:.12e}, {p['nu']}",
              "*DENSITY", f"{p['rho']}", "*SOLID SECTION, ELSET=RING, MATERIAL=TREAD"]
    if sectors_modelled < CIRC:
        left = [node_id(0, j, k, columns) for j in range(AXIAL + 1) for k in range(LAYERS + 1)]
        right = [node_id(1, j, k, columns) for j in range(AXIAL + 1) for k in range(LAYERS + 1)]
        lines.append("*SURFACE, NAME=LEFT, TYPE=NODE")
        lines += [f"{n}," for n in left]
        lines.append("*SURFACE, NAME=RIGHT, TYPE=NODE")
        lines += [f"{n}," for n in right]
        lines += ["*TIE, NAME=T1, CYCLIC SYMMETRY", "RIGHT, LEFT",
                  f"*CYCLIC SYMMETRY MODEL, N={CIRC}, TIE=T1", "0., 0., 0., 0., 1., 0."]
        lines += ["*STEP", "*FREQUENCY", f"{MODES_PER_DIAMETER}",
                  f"*SELECT CYCLIC SYMMETRY MODES, NMIN=0, NMAX={MAX_DIAMETER}", "*END STEP"]
    else:
        lines += ["*STEP", "*FREQUENCY", f"{FULL_MODES}", "*END STEP"]
    return "\n".join(lines) + "\n"


def ccx_frequencies(dat):
    """(nodal diameter or None, frequency Hz) of every eigenvalue row of a CalculiX .dat file.

    A full run's rows are `mode, eigenvalue, rad/s, Hz, imag`; a cyclic run's rows carry the
    nodal diameter first. CalculiX solves each diameter in the doubled real (cosine, sine) form:
    for 0 < n < N/2 every row is one member of the full ring's double mode, and for n = 0 each
    eigenvalue is listed twice, of which the full ring has one (kept once here)."""
    out = []
    table = False
    for line in open(dat):
        if "E I G E N V A L U E   O U T P U T" in line:
            table = True
            continue
        if table and ("P A R T I C I P" in line or "T U R N I N G" in line):
            table = False
        f = line.split()
        if not table or not f or not all(c.isdigit() for c in f[0]):
            continue
        if len(f) == 6:
            out.append((int(f[0]), float(f[4])))
        elif len(f) == 5:
            out.append((None, float(f[3])))
    zero = [x for x in out if x[0] == 0]
    return [x for x in out if x[0] != 0] + zero[::2]


def run_timed(cmd, cwd, repeat):
    best = None
    for _ in range(repeat):
        t0 = os.times()
        w0 = time.perf_counter()
        subprocess.run(cmd, cwd=cwd, check=True, capture_output=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))
        w = time.perf_counter() - w0
        t1 = os.times()
        cpu = (t1.children_user - t0.children_user) + (t1.children_system - t0.children_system)
        best = (w, cpu) if best is None or cpu < best[1] else best
    return best


def main():
    global CIRC, AXIAL, LAYERS
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tyrering", default="target/release/tyrering")
    ap.add_argument("--ccx", default="ccx")
    ap.add_argument("--workdir", default="/tmp/ccx-peer")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--mesh", default=f"{CIRC}x{AXIAL}x{LAYERS}")
    ap.add_argument("--sector-only", action="store_true")
    ap.add_argument("--write-fixture")
    a = ap.parse_args()
    CIRC, AXIAL, LAYERS = (int(v) for v in a.mesh.split("x"))
    tyrering = os.path.abspath(a.tyrering)
    os.makedirs(a.workdir, exist_ok=True)
    p = ring_parameters(tyrering, a.workdir)
    runs = (("sector", 1),) if a.sector_only else (("full", CIRC), ("sector", 1))
    for name, sectors in runs:
        with open(os.path.join(a.workdir, f"{name}.inp"), "w") as f:
            f.write(deck(p, sectors))
    rows = {}
    if not a.sector_only:
        rows["ccx full 3-D"] = run_timed([a.ccx, "full"], a.workdir, 1)
    rows["ccx cyclic"] = run_timed([a.ccx, "sector"], a.workdir, a.repeat)
    ours_args = ["modes", "--variant", "ring-only", "--count", "80", "--set",
                 "prestress.enabled=false", "--set", "sidewall.mass=0", "--set",
                 "mesh.mass_matrix=consistent", "--set", f"mesh.circumferential_elements={CIRC}",
                 "--set", f"mesh.axial_elements={AXIAL}"]
    for solver in ("cyclic",) if a.sector_only else ("cyclic", "3d"):
        js = os.path.join(a.workdir, f"ours-{solver}.json")
        rows[f"tyrering {solver}"] = run_timed(
            [tyrering] + ours_args + ["--solver", solver, "--json", js], a.workdir, a.repeat)
    cyc = ccx_frequencies(os.path.join(a.workdir, "sector.dat"))
    cyc_all = sorted(f for _, f in cyc)[:FULL_MODES]
    if a.sector_only:
        full = cyc_all
    else:
        full = sorted(f for _, f in ccx_frequencies(os.path.join(a.workdir, "full.dat")))
        full = full[:FULL_MODES]
    if a.write_fixture:
        with open(a.write_fixture, "w") as f:
            f.write(f"# CalculiX {CIRC} x {AXIAL} x {LAYERS} C3D8I, see scripts/calculix_peer.py\n")
            f.write("# mode  frequency_hz\n")
            for i, x in enumerate(full):
                f.write(f"{i + 1:4d}  {x:.7g}\n")
    ours = json.load(open(os.path.join(a.workdir, "ours-cyclic.json")))
    ours_f = sorted(m["frequency_hz"] for m in ours["modes"]
                    for _ in range(m["multiplicity"]))[:FULL_MODES]
    print(f"{'run':<18} {'wall s':>8} {'CPU s':>8}   (best of {a.repeat} by CPU; ccx full once;"
          " OMP_NUM_THREADS=1)")
    for k, (w, c) in rows.items():
        print(f"{k:<18} {w:8.3f} {c:8.3f}")
    m = min(len(full), len(cyc_all), len(ours_f))
    dev_cyc = max(abs(cyc_all[i] / full[i] - 1) for i in range(m))
    print(f"ccx cyclic vs ccx full, lowest {m}: max relative difference {dev_cyc:.2e}")
    dev = [ours_f[i] / full[i] - 1 for i in range(m)]
    print(f"tyrering shell vs ccx bricks, lowest {m}: relative difference "
          f"{min(dev):+.3%} .. {max(dev):+.3%}; mode 1 {ours_f[0]:.3f} vs {full[0]:.3f} Hz, "
          f"mode {m} {ours_f[m - 1]:.3f} vs {full[m - 1]:.3f} Hz")
    for i in range(0, m, 2):
        print(f"  {i + 1:3d} {ours_f[i]:9.3f} {full[i]:9.3f} {dev[i]:+.3%}")
    ratio = rows["ccx cyclic"][1] / rows["tyrering cyclic"][1]
    print(f"mesh {CIRC} x {AXIAL} (x {LAYERS} brick layers)")
    print(f"tyrering cyclic is {ratio:.1f}x faster (CPU) than CalculiX cyclic")


if __name__ == "__main__":
    sys.exit(main())
