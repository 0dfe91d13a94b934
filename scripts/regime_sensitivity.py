#!/usr/bin/env python3
"""How many runs of a study change class when each regime threshold moves by ±50%
(docs/analysis.md, "Regimes"). Reads every run's summary.json (its regime_evidence) under
DIR/runs and applies the documented rules of towline_app::regime::classify with one threshold
scaled at a time; checks first that the default thresholds reproduce every run's own regime.

    python3 scripts/regime_sensitivity.py out/paper-study
"""
import json
import os
import sys

DEFAULT = {"attached_length": 0.05, "persistent": 0.9, "clearance_layers": 1.0, "wake_length": 0.5, "wake_drag": 0.1}


def classify(s, c):
    e = s["regime_evidence"]
    clearance = e["min_clearance"]
    if e["contact_length_fraction"] >= c["attached_length"] and e["contact_frames_fraction"] >= c["persistent"]:
        return "attached"
    if (
        e["contact_frames_fraction"] > 0.0
        or (e["layer_thickness"] > 0.0 and clearance < c["clearance_layers"] * e["layer_thickness"])
        or e["wake_length_fraction"] >= c["wake_length"]
        or e["wake_drag_fraction"] >= c["wake_drag"]
    ):
        return "transition"
    return "free"


def main():
    root = os.path.join(sys.argv[1], "runs")
    runs = []
    for d in sorted(os.listdir(root)):
        try:
            with open(os.path.join(root, d, "summary.json")) as f:
                s = json.load(f)
        except OSError:
            continue
        if s.get("regime_evidence") and not s.get("partial"):
            runs.append((d, s))
    mismatched = [d for d, s in runs if classify(s, DEFAULT) != s["regime"]]
    if mismatched:
        sys.exit(f"the rules here do not reproduce {len(mismatched)} runs' regimes, e.g. {mismatched[:3]}")
    print(f"{len(runs)} runs; defaults reproduce every run's regime")
    print("| threshold | default | ×0.5: runs that change class | ×1.5: runs that change class |")
    print("|---|---|---|---|")
    for key, value in DEFAULT.items():
        cells = []
        for k in (0.5, 1.5):
            c = dict(DEFAULT)
            c[key] = value * k
            changed = [(d, s["regime"], classify(s, c)) for d, s in runs if classify(s, c) != s["regime"]]
            kinds = {}
            for _, a, b in changed:
                kinds[f"{a}→{b}"] = kinds.get(f"{a}→{b}", 0) + 1
            cells.append(f"{len(changed)} ({', '.join(f'{n} {t}' for t, n in sorted(kinds.items())) or '—'})")
        print(f"| `{key}` | {value} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    main()
