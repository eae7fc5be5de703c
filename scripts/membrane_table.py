#!/usr/bin/env python3
"""Side-by-side mode table of the calibrated full model, springs against membrane sidewall
(docs/sidewall.md section 6). Input: the CSVs of `tyrering modes --csv` for both models
(docs/studies/springs_calibrated_modes.csv, membrane_calibrated_modes.csv). Output: Markdown on
stdout. Usage: scripts/membrane_table.py SPRINGS.csv MEMBRANE.csv [F_MAX_HZ]"""
import csv
import sys


def rows(path):
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f)]


springs, membrane = rows(sys.argv[1]), rows(sys.argv[2])
f_max = float(sys.argv[3]) if len(sys.argv) > 3 else 350.0
used = set()
print("| mode | family | springs (Hz) | membrane (Hz) | change |")
print("|---|---|---:|---:|---:|")
for s in springs:
    fs = float(s["frequency_hz"])
    if fs >= f_max:
        continue
    match = None
    for k, m in enumerate(membrane):
        if k not in used and m["label"] == s["label"] and m["family"] == s["family"]:
            match = k
            break
    if match is None:
        print(f"| {s['label']} | {s['family']} | {fs:.1f} | - | |")
        continue
    used.add(match)
    fm = float(membrane[match]["frequency_hz"])
    print(f"| {s['label']} | {s['family']} | {fs:.1f} | {fm:.1f} | {100 * (fm / fs - 1):+.1f} % |")
extra = [m for k, m in enumerate(membrane) if k not in used and float(m["frequency_hz"]) < f_max]
print()
print(f"membrane modes below {f_max:.0f} Hz without a springs partner: {len(extra)}")
for m in extra:
    print(f"  {m['label']} {m['family']} n={m['n']} a={m['a']} {float(m['frequency_hz']):.1f} Hz x{m['multiplicity']}")
below = lambda rs: sum(1 for r in rs if float(r["frequency_hz"]) < f_max)
print(f"distinct frequencies below {f_max:.0f} Hz: springs {below(springs)}, membrane {below(membrane)}")
print("(n,2) modes of the membrane model:")
for m in membrane:
    if m["a"] == "2" and float(m["frequency_hz"]) < 460:
        print(f"  {m['label']} {float(m['frequency_hz']):.1f}")
