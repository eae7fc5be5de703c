#!/usr/bin/env python3
"""Markdown tables of the sidewall sensitivity study (scripts/sidewall_study.sh OUT_DIR).

Rows: the calibrated stiffness (and its change from the analytical parameterization), the
mass split, then every mode below 300 Hz of the reference case (`default`), matched across
cases by (label, family); damped natural frequency in Hz. Columns: the cases of each group.
"""
import json
import sys
from pathlib import Path

GROUPS = [
    ("Sidewall mass (default split: beads on the rim, wall by its kinetic-energy share)",
     ["default", "paper-split-1.2kg", "mass-0", "mass-1", "mass-2", "mass-3"]),
    ("Split of the wall mass (total = the 2.665 kg estimate)",
     ["default", "wall-all-on-rim", "wall-half-half", "wall-all-on-ring", "all-half-half"]),
    ("Where the springs act on the ring",
     ["default", "band", "distributed"]),
    ("Axial edge tension N_yy = p h_s / 2 (Eq. 28) on / off",
     ["default", "no-edge-tension"]),
    ("Treadband shell formulation",
     ["default", "mitc4"]),
]
FMAX = 300.0


def load(out, name):
    cal = json.loads((out / f"{name}.calibrate.json").read_text())
    modes = json.loads((out / f"{name}.modes.json").read_text())
    return cal, modes


def key(m):
    return (m["label"], m["family"])


def main():
    out = Path(sys.argv[1])
    data = {}
    for _, names in GROUPS:
        for n in names:
            if n not in data and (out / f"{n}.modes.json").exists():
                data[n] = load(out, n)
    ref_cal, ref_modes = data["default"]
    rows = [m for m in ref_modes["modes"] if m["damped_frequency_hz"] < FMAX]
    for title, names in GROUPS:
        names = [n for n in names if n in data]
        print(f"### {title}\n")
        print("| | " + " | ".join(f"`{n}`" for n in names) + " |")
        print("|---|" + "---:|" * len(names))
        for s, sym in [("axial", "k_a"), ("tangential", "k_θ"), ("radial", "k_3")]:
            cells = []
            for n in names:
                cal = data[n][0]
                i = ["axial", "tangential", "radial"].index(s)
                cells.append(f"{cal['calibrated'][s] / 1e6:.3f} ({cal['change_percent'][i]:+.1f} %)")
            print(f"| {sym} (10^6 N/m3, change) | " + " | ".join(cells) + " |")
        for r in rows:
            cells = []
            for n in names:
                match = [m for m in data[n][1]["modes"] if key(m) == key(r)]
                cells.append(f"{match[0]['damped_frequency_hz']:.1f}" if match else "–")
            print(f"| {r['label']} ({r['family']}) | " + " | ".join(cells) + " |")
        print()
    steps = sorted(out.glob("step-*.modes.json"))
    if steps:
        print("### The (1,0) mode with the analytical stiffness (Table 5 values from Eqs. 19, 21, 22, 25)\n")
        print("| step | variant | (1,0) Hz | axial Hz | torsion Hz |")
        print("|---|---|---:|---:|---:|")
        order = ["ring-distributed-massless", "ring-edges-massless", "ring-edges-paper-mass",
                 "ring-edges-default-mass", "rigid-wheel-default-mass", "no-cavity-default-mass",
                 "full-default-mass"]
        for name in order:
            p = out / f"step-{name}.modes.json"
            if not p.exists():
                continue
            d = json.loads(p.read_text())

            def f(label, family):
                m = [x for x in d["modes"] if x["label"] == label and x["family"] == family]
                return f"{m[0]['frequency_hz']:.2f}" if m else "–"

            print(f"| `{name}` | {d['variant']} | {f('(1,0)', 'radial')} | {f('axial', 'lateral')} | {f('torsion', 'torsion')} |")
        print()


if __name__ == "__main__":
    main()
