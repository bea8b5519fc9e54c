"""Sweep scaling: one sweep serially, on one local worker and on two, in interleaved rounds.

The sweep (``SPEC``: 256 designs of the platform joint ``c`` around the
six-mode design, shares and max modes on a 300 x 300 leg grid, 16 chunks)
runs for about a minute serially on this machine.  Each round runs it
serially (``workers=0``, in this process, the compiled kernel already
loaded), on a ``LocalCluster`` of one worker process and of two (cluster
start-up and the workers' kernel loading included: what a user waits for);
the rounds are interleaved so that a change of the machine's load hits every
configuration alike.  The load average is recorded before and after, and the
tables are checked equal.  Results go to ``benchmarks/sweep_results.md`` and
``.json``.

Run: ``python benchmarks/sweep_scaling.py [--rounds R]``.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import statistics
import time

from rpr3.numeric.family import platform_c_family
from rpr3.numeric.sweep import LegGrid, SweepSpec, compute_chunk, sweep

HERE = pathlib.Path(__file__).parent
SPEC = SweepSpec(platform_c_family("six-mode", (11, 15), (14, 18), 16), LegGrid(15, (12, 20), (12, 20), 300))
CONFIGS = {"serial": 0, "1 worker": 1, "2 workers": 2}


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    compute_chunk(SweepSpec(SPEC.family, SPEC.legs, chunk_size=1), 0)  # the kernel loaded in this process
    before = load()
    times: dict[str, list[float]] = {name: [] for name in CONFIGS}
    reference = None
    for _ in range(args.rounds):
        for name, workers in CONFIGS.items():
            started = time.perf_counter()
            table = sweep(SPEC, workers=workers, progress=False)
            times[name].append(time.perf_counter() - started)
            reference = reference or table.columns
            if table.columns != reference:
                raise SystemExit(f"{name}: the table differs from the serial one")
            print(f"{name}: {times[name][-1]:.1f} s (load {load()})", flush=True)
    after = load()
    best_serial = min(times["serial"])
    rows = [
        {
            "config": name,
            "min_s": round(min(t), 2),
            "median_s": round(statistics.median(t), 2),
            "speedup_min": round(best_serial / min(t), 2),
            "speedup_median": round(statistics.median(times["serial"]) / statistics.median(t), 2),
        }
        for name, t in times.items()
    ]
    result = {
        "sweep": {"designs": len(SPEC.family), "legs_per_design": SPEC.legs.n**2, "chunks": SPEC.chunks,
                  "chunk_size": SPEC.chunk_size, "features": list(SPEC.features)},
        "rounds": args.rounds,
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "load_before": before,
        "load_after": after,
        "times_s": times,
        "table": rows,
    }
    (HERE / "sweep_results.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = [
        "# Sweep scaling",
        "",
        f"{len(SPEC.family)} designs x {SPEC.legs.n**2} legs ({', '.join(SPEC.features)}), {SPEC.chunks} chunks of "
        f"{SPEC.chunk_size}; {args.rounds} interleaved rounds on {os.cpu_count()} cores; load average "
        f"(1, 5, 15 min) before {before}, after {after}.",
        "",
        "| run | min (s) | median (s) | speed-up (min) | speed-up (median) |",
        "| --- | ---: | ---: | ---: | ---: |",
        *(
            f"| {r['config']} | {r['min_s']} | {r['median_s']} | {r['speedup_min']} | {r['speedup_median']} |"
            for r in rows
        ),
        "",
    ]
    (HERE / "sweep_results.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
