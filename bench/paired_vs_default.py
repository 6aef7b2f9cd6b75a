#!/usr/bin/env python3
"""Every setting of an `adem bench` run against the defaults of the same run, seed by seed.

The bench's errors are differences against the reference, whose own seed spread enters every row alike; two
settings run on the same seeds can be compared more sharply by the paired differences of their runs:
    d_q = mean over seeds s of (q_setting(s) - q_default(s)),  se = sd_s(q_setting - q_default) / sqrt(n).
Where a setting changes little (a skin, a step), the runs of a seed stay close and se is small; where it changes
the path early (a sleep threshold in a rebounding scene) se equals the unpaired one. CPU: the ratio of the
summed CPU times of the runs (measured in the same bench run).

Usage: bench/paired_vs_default.py DIR/bench.json   (prints a Markdown table)
"""
import json
import math
import sys


def paired(a, b, key):
    x = [p[key] - q[key] for p, q in zip(a, b)]
    n = len(x)
    m = sum(x) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in x) / (n - 1)) if n > 1 else float("nan")
    return m, sd / math.sqrt(n)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: paired_vs_default.py DIR/bench.json")
    with open(sys.argv[1]) as f:
        bench = json.load(f)
    rows = bench["settings"]
    default = next(r for r in rows if r["default"])
    d = default["runs"]
    print("| setting | Δφ vs default ± paired se | ΔZ vs default ± paired se | CPU vs default |")
    print("|---|---|---|---|")
    for r in rows:
        if r is default:
            continue
        if [x["seed"] for x in r["runs"]] != [x["seed"] for x in d]:
            sys.exit(f"{r['name']}: not the seeds of the defaults")
        mp, sp = paired(r["runs"], d, "volume_fraction")
        mz, sz = paired(r["runs"], d, "coordination_number")
        cpu = sum(x["cpu_time_s"] for x in r["runs"]) / sum(x["cpu_time_s"] for x in d)
        print(f"| {r['name']} | {mp:+.4f} ± {sp:.4f} | {mz:+.3f} ± {sz:.3f} | {cpu:.3f} |")


if __name__ == "__main__":
    main()
