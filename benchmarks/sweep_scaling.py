"""Sweep scaling: one ``rpr3 sweep`` command serially, on one local worker and on two, in interleaved rounds.

The sweep (``ARGS``: 400 designs of the platform joint ``c`` around the
six-mode design, shares and max modes on a 300 x 300 leg grid, 24 chunks)
runs for about a minute serially on this machine.  Each round runs the
command as a new process, serially (``--workers 0``), on a ``LocalCluster``
of one worker process and of two: the interpreter's start, the imports, the
cluster's start and the workers' kernel loading are all included (what a user
waits for); and, as the machine's own ceiling for two processes, two
processes started together that each compute half of the chunks with
``compute_chunk`` (no Dask, no output).  The rounds are interleaved so that
a change of the machine's load hits every configuration alike.  The load
average is recorded before and after, and the tables are checked equal.  Results go to
``benchmarks/sweep_results.md`` and ``.json``.

Run: ``python benchmarks/sweep_scaling.py [--rounds R]``.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).parent
ARGS = ["--geometry", "six-mode", "--re", "11", "15", "--im", "14", "18", "--k", "20",
        "--sa", "15", "--sb-range", "12", "20", "--sc-range", "12", "20", "--n", "300"]
CONFIGS = {"serial": 0, "1 worker": 1, "2 workers": 2}
#: The machine's own ceiling for two processes: each computes half of the chunks (no Dask, no output).
HALVES = "2 processes, half each"
#: One half: the sweep the command described in its JSON summary (``argv[2]``), chunks of half ``argv[1]``.
HALF = (
    "import json, sys\n"
    "from rpr3.numeric.sweep import compute_chunk, sweep_spec_from_dict\n"
    "spec = sweep_spec_from_dict(json.loads(sys.argv[2]))\n"
    "half = (spec.chunks + 1) // 2\n"
    "for k in range(int(sys.argv[1]) * half, min(spec.chunks, (int(sys.argv[1]) + 1) * half)):\n"
    "    compute_chunk(spec, k)\n"
)


def load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def run(workers: int, out: pathlib.Path) -> tuple[float, str]:
    """Seconds the command takes, and the table it writes."""
    command = [sys.executable, "-m", "rpr3", "sweep", *ARGS, "--workers", str(workers), "--out", str(out), "--json"]
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - started, out.read_text()


def halves(summary: dict) -> float:
    """Seconds until two processes, started together, have each computed half of the chunks."""
    started = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, "-c", HALF, str(i), json.dumps(summary)]) for i in (0, 1)]
    if any(p.wait() for p in procs):
        raise SystemExit("a half failed")
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        summary = json.loads(subprocess.run([sys.executable, "-m", "rpr3", "sweep", *ARGS, "--workers", "0", "--out",
                                             f"{scratch}/first.csv", "--json"], check=True, capture_output=True,
                                            text=True).stdout)  # the kernel's cache filled; the sweep's size
        before = load()
        times: dict[str, list[float]] = {name: [] for name in [*CONFIGS, HALVES]}
        reference = None
        for _ in range(args.rounds):
            for name, workers in CONFIGS.items():
                seconds, table = run(workers, pathlib.Path(scratch) / f"{workers}.csv")
                times[name].append(seconds)
                reference = reference or table
                if table != reference:
                    raise SystemExit(f"{name}: the table differs from the serial one")
                print(f"{name}: {seconds:.1f} s (load {load()})", flush=True)
            times[HALVES].append(halves(summary))
            print(f"{HALVES}: {times[HALVES][-1]:.1f} s (load {load()})", flush=True)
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
        "sweep": {"command": ["rpr3", "sweep", *ARGS], "designs": summary["designs"],
                  "legs_per_design": summary["legs"]["n"] ** 2, "chunks": summary["chunks"],
                  "chunk_size": summary["chunk_size"], "features": summary["features"]},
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
        f"`rpr3 sweep {' '.join(ARGS)} --workers W`: {summary['designs']} designs x {summary['legs']['n'] ** 2} legs "
        f"({', '.join(summary['features'])}), {summary['chunks']} chunks of {summary['chunk_size']}; each run a new "
        f"process; {args.rounds} interleaved rounds on {os.cpu_count()} cores; load average (1, 5, 15 min) before "
        f"{before}, after {after}.",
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
