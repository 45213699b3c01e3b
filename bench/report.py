#!/usr/bin/env python3
# Post-processing of a cautery_bench JSON run (standard library only): adds the machine
# description, prints the table of figures against the targets, and draws the scaling
# figure (cost per step against mesh size, log-log, with the baselines) with gnuplot.
"""usage: report.py annotate RUN.json --mode MODE
       report.py table RUN.json
       report.py plot RUN.json OUT.png"""

import datetime
import json
import os
import statistics
import subprocess
import sys
import tempfile

UNIT = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}  # to microseconds


def die(msg):
    sys.stderr.write("report.py: %s\n" % msg)
    sys.exit(1)


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        die("%s: %s" % (path, e.strerror))
    except json.JSONDecodeError as e:
        die("%s: line %d: not valid JSON: %s" % (path, e.lineno, e.msg))


def run(cmd):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, check=False).stdout.strip()
    except OSError:
        return ""


def machine():
    lscpu = {}
    for line in run(["lscpu"]).splitlines():
        key, _, value = line.partition(":")
        lscpu[key.strip()] = value.strip()
    mem_kb = 0
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem_kb = int(line.split()[1])
    except OSError:
        pass
    try:
        load1, load5, load15 = os.getloadavg()
    except OSError:
        load1 = load5 = load15 = -1
    return {
        "cpu_model": lscpu.get("Model name", "?"),
        "cpus": lscpu.get("CPU(s)", "?"),
        "cores_per_socket": lscpu.get("Core(s) per socket", "?"),
        "threads_per_core": lscpu.get("Thread(s) per core", "?"),
        "hypervisor": lscpu.get("Hypervisor vendor", ""),
        "memory_gib": round(mem_kb / 1024 / 1024, 1),
        "load_average_at_end": [load1, load5, load15],
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "git_commit": run(["git", "rev-parse", "HEAD"]),
        "git_dirty": bool(run(["git", "status", "--porcelain", "--untracked-files=no"])),
        "compiler": run(["c++", "--version"]).splitlines()[0] if run(["c++", "--version"]) else "?",
    }


def annotate(path, mode):
    d = load(path)
    d.setdefault("context", {})["machine"] = machine()
    d["context"]["cautery_mode"] = mode
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(d, f, indent=1)
    os.replace(tmp, path)


class Run:
    """Median over repetitions of each benchmark's time (us) and counters."""

    def __init__(self, d):
        reps = {}
        for b in d.get("benchmarks", []):
            if b.get("run_type") != "iteration" or b.get("error_occurred"):
                continue
            reps.setdefault(b["run_name"], []).append(b)
        self.time = {}
        self.counters = {}
        for name, bs in reps.items():
            self.time[name] = statistics.median(b["real_time"] * UNIT[b["time_unit"]] for b in bs)
            keys = {k for b in bs for k, v in b.items() if isinstance(v, (int, float))}
            # The worst case is over the whole run (every repetition), the rest their median.
            worst = lambda k: k.startswith("max") or k.endswith("max_us") or k == "steps_over_budget"
            self.counters[name] = {
                k: (max if worst(k) else statistics.median)(b[k] for b in bs if k in b)
                for k in keys}
        self.context = d.get("context", {})

    def get(self, family, size, counter=None):
        if size is None:
            return None
        key = "%s/%d" % (family, size)
        for name in self.time:
            if name == key or name.startswith(key + "/"):
                return self.time[name] if counter is None else self.counters[name].get(counter)
        return None

    def sizes(self, family):
        out = []
        for n in self.time:
            if n.startswith(family + "/"):
                rest = n[len(family) + 1:].split("/")[0]
                if rest.isdigit():
                    out.append(int(rest))
        return sorted(set(out))


def fmt(v, unit=""):
    if v is None:
        return "n/a"
    if abs(v) >= 1e6:
        s = "%.3g M" % (v / 1e6)
    elif abs(v) >= 1e4:
        s = "%.0f" % v
    elif abs(v) >= 100:
        s = "%.0f" % v
    elif abs(v) >= 10:
        s = "%.1f" % v
    else:
        s = "%.3g" % v
    return s + (" " + unit if unit else "")


def div(a, b):
    return None if a is None or b is None or b == 0 else a / b


def table(path, out=sys.stdout):
    r = Run(load(path))
    shapes = sorted({n.split("/")[1] for n in r.time if n.startswith("sim_step/")})
    if not shapes:
        die("%s: no sim_step results" % path)
    rows = []
    # (label, target text, function(shape, big) -> value, unit, pass test)
    def big_of(shape):
        s = r.sizes("sim_step/" + shape)
        return s[-1] if s else None

    def mid_of(shape):
        s = r.sizes("sim_step/" + shape)
        return 10000 if 10000 in s else (s[0] if s else None)

    def at(fam, counter=None):
        return lambda s, n: r.get(fam % s, n, counter)

    def over(fam, base, n_of=lambda s, n: n):
        return lambda s, n: div(r.get(fam % s, n), r.get(base % s, n_of(s, n)))

    step, stepp = "sim_step/%s", "sim_step_paper/%s"
    lat, latp = "attempt_latency/%s", "attempt_latency_paper/%s"
    removable, floor = "solve_apply/removable/%s", "baseline_c_floor/%s"
    at_10k = lambda s, n: mid_of(s)
    most = lambda limit: (lambda v: v <= limit)
    # (label, target text, function(shape, size) -> value, unit, pass test or None)
    specs = [
        ("simulator step, max over every stroke of the run (full mode)", "<= 1000 us",
         at(step, "max_us"), "us", most(1000)),
        ("  ... paper mode", "<= 1000 us", at(stepp, "max_us"), "us", most(1000)),
        ("simulator step p99.9 (full mode)", "<= 100 us", at(step, "p999_us"), "us", most(100)),
        ("  ... paper mode", "", at(stepp, "p999_us"), "us", None),
        ("simulator step, mean (full mode)", "<= 25 us", at(step), "us", most(25)),
        ("  ... paper mode", "", at(stepp), "us", None),
        ("simulator step p50 (full mode)", "", at(step, "p50_us"), "us", None),
        ("simulator step p99 (full mode)", "", at(step, "p99_us"), "us", None),
        ("steps over budget (full mode, counted work, any pass)", "0",
         at(step, "steps_over_budget"), "", most(0)),
        ("targets deferred to a later step (full mode, per pass)", "", at(step, "deferred"), "",
         None),
        ("attempts per step (targets handed to the solver)", "", at(step, "attempts_per_step"), "",
         None),
        ("solve+apply, removable tet (median)", "", at(removable), "us", None),
        ("  ... / floor (c)", "<= 2x", over(removable, floor), "x", most(2)),
        ("  (3.3.1 test + remove, no Plan) / floor (c)", "", over("test_then_remove/%s", floor),
         "x", None),
        ("solve+apply, resolved singular (median of the simulator's, full mode)", "<= 8 us",
         at(lat, "singular_resolved_p50_us"), "us", most(8)),
        ("  ... paper mode", "<= 8 us", at(latp, "singular_resolved_p50_us"), "us", most(8)),
        ("solve+apply p99.9, the simulator's attempts (full mode)", "", at(lat, "p999_us"), "us",
         None),
        ("  ... paper mode", "", at(latp, "p999_us"), "us", None),
        ("step cost, largest / 10k mesh (full mode)", "<= 2", over(step, step, at_10k), "x",
         most(2)),
        ("  ... paper mode", "<= 2", over(stepp, stepp, at_10k), "x", most(2)),
        ("removable solve+apply, largest / 10k", "<= 2", over(removable, removable, at_10k), "x",
         most(2)),
        ("baseline (a) global check / ours (removable)", ">= 10000x",
         over("baseline_a_global/%s", removable), "x", lambda v: v >= 10000),
        ("baseline (a) global check / ours (simulator step)", "",
         over("baseline_a_global/%s", step), "x", None),
        ("baseline (b) validator's post-removal check / ours (removable)", "",
         over("baseline_b_local/%s", removable), "x", None),
        ("mesh build", ">= 2 M tets/s", at("build/%s", "items_per_second"), "tets/s",
         lambda v: v >= 2e6),
        ("memory per tet (TetMesh, measured)", "<= 64 B", at("build/%s", "bytes_per_tet"), "B",
         most(64)),
    ]
    head = "| figure | target |" + "".join(
        " %s %s |" % (s, fmt(r.get("build/" + s, big_of(s), "tets") or big_of(s), "tets")) for s in shapes)
    out.write(head + "\n|---|---|" + "---|" * len(shapes) + "\n")
    for label, target, f, unit, ok in specs:
        cells = []
        for s in shapes:
            n = big_of(s)
            v = f(s, n) if n else None
            mark = ""
            if v is not None and ok is not None:
                mark = " ok" if ok(v) else " **missed**"
            cells.append(fmt(v, unit) + mark)
        out.write("| %s | %s | %s |\n" % (label, target, " | ".join(cells)))
    # Per outcome, per size: the detail behind the headline.
    out.write("\nsolve+apply per outcome (median over repetitions of the mean per call, us):\n\n")
    outcomes = ["removable", "interior", "simple_path", "extended_path", "half_adjacency",
                "whole_adjacency", "exact", "unresolved"]
    for s in shapes:
        sizes = r.sizes("sim_step/" + s)
        out.write("| %s | %s |\n|---|%s\n" % (
            s, " | ".join(fmt(r.get("build/" + s, n, "tets") or n) + " tets" for n in sizes),
            "---|" * len(sizes)))
        for o in outcomes + ["floor (c)", "test + remove (no Plan)", "local brute-force (b)", "global brute-force (a)",
                             "single test (3.3.1)", "exact solver", "sim step", "sim step paper"]:
            fam = {"floor (c)": "baseline_c_floor/", "test + remove (no Plan)": "test_then_remove/",
                   "local brute-force (b)": "baseline_b_local/",
                   "global brute-force (a)": "baseline_a_global/",
                   "single test (3.3.1)": "single_test/", "exact solver": "exact_solver/",
                   "sim step": "sim_step/", "sim step paper": "sim_step_paper/"}.get(o, "solve_apply/%s/" % o)
            out.write("| %s | %s |\n" % (o, " | ".join(fmt(r.get(fam + s, n)) for n in sizes)))
        out.write("\n")
    bigo = [b for b in load(path).get("benchmarks", []) if b.get("aggregate_name") == "BigO"]
    if bigo:
        out.write("Complexity fits (Google Benchmark, oAuto):\n\n")
        for b in bigo:
            if b["name"].startswith(("sim_step", "solve_apply/removable", "baseline")):
                out.write("- %s: %s %s %s (RMS %s)\n" % (
                    b["name"].replace("/manual_time_BigO", ""), fmt(b["real_coefficient"]),
                    b["time_unit"], b["big_o"], next((
                        "%.0f%%" % (100 * x["rms"]) for x in load(path)["benchmarks"]
                        if x["name"] == b["name"].replace("_BigO", "_RMS")), "?")))
    m = r.context.get("machine")
    if m:
        out.write("\nMachine: %s, %s CPUs, %s GiB, load at end %s; %s; commit %s%s\n" % (
            m["cpu_model"], m["cpus"], m["memory_gib"],
            "/".join("%.1f" % x for x in m["load_average_at_end"]), m["date"], m["git_commit"][:12],
            " (dirty)" if m["git_dirty"] else ""))


def plot(path, png):
    r = Run(load(path))
    shapes = sorted({n.split("/")[1] for n in r.time if n.startswith("sim_step/")})
    if not shapes:
        die("%s: no sim_step results" % path)
    series = [
        ("sim_step/%s", "simulator step (full)"),
        ("sim_step_paper/%s", "simulator step (paper)"),
        ("solve_apply/removable/%s", "solve+apply, removable"),
        ("solve_apply/simple_path/%s", "solve+apply, simple path"),
        ("solve_apply/half_adjacency/%s", "solve+apply, half adjacency"),
        ("baseline_a_global/%s", "(a) remove + global brute-force check"),
        ("baseline_b_local/%s", "(b) remove + local brute-force check"),
        ("baseline_c_floor/%s", "(c) remove only (floor)"),
    ]
    tmpdir = tempfile.mkdtemp(prefix="cautery-plot-")
    script = ["set terminal pngcairo size 1400,800 font 'sans,10'",
              "set output '%s'" % png.replace("'", "''"),
              "set logscale xy", "set grid", "set xrange [500:3e7]",
              "set key outside below maxrows 4 font 'sans,9'",
              "set xlabel 'tets in the mesh'", "set ylabel 'time per call / per step (us)'",
              "set format y '10^{%L}'", "set format x '10^{%L}'",
              "set multiplot layout 1,%d title 'cautery: cost per step against mesh size (%s)'" % (
                  len(shapes), os.path.basename(path).replace("_", "\\_"))]
    for s in shapes:
        plots = []
        for k, (fam, label) in enumerate(series):
            fam = fam % s
            pts = []
            for n in r.sizes(fam):
                t = r.get(fam, n)
                x = r.get(fam, n, "tets") or n
                if t is not None and t > 0:
                    pts.append((x, t))
            if not pts:
                continue
            dat = os.path.join(tmpdir, "%s-%d.dat" % (s, k))
            with open(dat, "w") as f:
                for x, t in pts:
                    f.write("%g %g\n" % (x, t))
            plots.append("'%s' using 1:2 with linespoints lw 2 pt %d title '%s'" % (dat, k + 4, label))
        plots.append("25 with lines dt 2 lc rgb 'red' title 'target: mean step 25 us'")
        plots.append("1000 with lines dt 3 lc rgb 'red' title 'target: max step 1 ms (the tick)'")
        script.append("set title '%s'" % s)
        script.append("plot " + ", \\\n     ".join(plots))
    script.append("unset multiplot")
    gp = os.path.join(tmpdir, "scaling.gp")
    with open(gp, "w") as f:
        f.write("\n".join(script) + "\n")
    res = subprocess.run(["gnuplot", gp], capture_output=True, text=True)
    if res.returncode != 0:
        die("gnuplot failed (%s):\n%s" % (gp, res.stderr))


def main(argv):
    if len(argv) >= 3 and argv[1] == "annotate":
        mode = argv[4] if len(argv) >= 5 and argv[3] == "--mode" else "?"
        annotate(argv[2], mode)
    elif len(argv) == 3 and argv[1] == "table":
        table(argv[2])
    elif len(argv) == 4 and argv[1] == "plot":
        plot(argv[2], argv[3])
    else:
        sys.stderr.write(__doc__ + "\n")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
