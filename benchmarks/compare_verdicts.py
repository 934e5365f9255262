"""Two campaign tables of the same landing campaign, row by row: same pill-box verdict or a
flip, and the largest change of the touchdown x (issue 20, section 5).

    python benchmarks/compare_verdicts.py BEFORE.csv AFTER.csv
"""
import csv, sys
def load(p):
    return {(r["controller"], r["turbulence_seed"]): r for r in csv.DictReader(open(p))}
a, b = load(sys.argv[1]), load(sys.argv[2])
same = flips = 0; worst_dx = 0.0; lines = []
for k in sorted(a):
    if k not in b: lines.append(f"missing {k}"); continue
    ra, rb = a[k], b[k]
    if ra["success"] != rb["success"]:
        flips += 1; lines.append(f"VERDICT FLIP {k}: {ra['success']} -> {rb['success']}")
    else:
        same += 1
    try:
        dx = abs(float(ra["pill_box.x.value"]) - float(rb["pill_box.x.value"])); worst_dx = max(worst_dx, dx)
        if dx > 1e-6: lines.append(f"x moved {k}: {ra['pill_box.x.value']} -> {rb['pill_box.x.value']}")
    except ValueError:
        pass
print(f"{len(a)} runs: {same} same verdict, {flips} flipped; largest touchdown-x change {worst_dx:.3g} m")
print("\n".join(lines[:30]))
