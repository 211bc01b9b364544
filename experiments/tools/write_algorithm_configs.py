#!/usr/bin/env python3
"""Writes experiments/paper/algorithms/<task>-<label>.json: the seed-1 cells of
experiments/paper/algorithms.sweep.json, one run config per file (labels sac td3 gqe oefd cql and,
with MCAC, sm tm gm om cm). Run from the repository root after changing the sweep or its rules:

    python3 experiments/tools/write_algorithm_configs.py [path/to/siglab]

tests/unit/sweep/paper_configs_test.cpp fails when the files and the sweep disagree."""
import json
import subprocess
import sys

MCAC_LABEL = {"sac": "sm", "td3": "tm", "gqe": "gm", "oefd": "om", "cql": "cm"}

siglab = sys.argv[1] if len(sys.argv) > 1 else "build/bin/siglab"
out = subprocess.run([siglab, "sweep", "expand", "experiments/paper/algorithms.sweep.json"],
                     check=True, capture_output=True, text=True).stdout
for line in out.splitlines():
    cell = json.loads(line)
    axes = cell["axes"]
    if axes["seed"] != 1:
        continue
    algorithm = axes["algorithm"]
    label = MCAC_LABEL[algorithm] if axes["algorithm.config.mcac"] else algorithm
    path = f"experiments/paper/algorithms/{axes['task']}-{label}.json"
    with open(path, "w") as f:
        json.dump(cell["config"], f, indent=2, sort_keys=True)
        f.write("\n")
    print(path)
