#!/usr/bin/python3
"""Turns one bench/run's results into the Markdown "Latest figures" table (standard library
only): reads the Google Benchmark JSON and the scipy peer's JSON, prints the table, writes it
to OUT_MD and replaces the section between the markers in bench/README.md.

usage: report.py BENCH_JSON SCIPY_JSON OUT_MD README_MD CONTEXT_JSON   (README_MD "-": none)
"""
import json
import os
import sys

BEGIN = "<!-- latest-figures:begin (written by bench/run) -->"
END = "<!-- latest-figures:end -->"
ODEINT_TARGET = 1.0   # ours / Odeint evals per second
SPEEDUP_TARGET = 1.8  # basin sweep, 2 threads over 1


def medians(bench):
    """run_name -> the median aggregate of each benchmark (or its only run)."""
    out = {}
    for b in bench["benchmarks"]:
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if b.get("error_occurred"):
            out[name] = {"error": b.get("error_message", "error")}
            continue
        out[name] = b
    return out


def find(meds, prefix):
    for name, b in meds.items():
        if name == prefix or name.startswith(prefix + "/"):
            return b
    return None


def fmt_rate(x):
    return f"{x:,.0f}" if x >= 1000 else f"{x:,.1f}"


def ratio(a, b):
    if not (a and b):
        return "n/a"
    x = a / b
    if x >= 10:
        return f"{x:,.0f}×"
    return f"{x:.2f}×" if x >= 0.1 else f"{x:.2g}×"


def main():
    bench_json, scipy_json, out_md, readme, context_json = sys.argv[1:6]
    with open(bench_json) as f:
        bench = json.load(f)
    with open(scipy_json) as f:
        scipy = json.load(f)
    with open(context_json) as f:
        ctx = json.load(f)
    meds = medians(bench)

    ours = find(meds, "BM_GaitlabVdpReturnMap")
    logged = find(meds, "BM_GaitlabVdpReturnMapWithEventLog")
    odeint = find(meds, "BM_OdeintVdpReturnMap")
    basin1 = find(meds, "BM_BasinSweepVdp/threads:1")
    basin2 = find(meds, "BM_BasinSweepVdp/threads:2")
    for label, b in [("BM_GaitlabVdpReturnMap", ours), ("BM_GaitlabVdpReturnMapWithEventLog", logged),
                     ("BM_OdeintVdpReturnMap", odeint), ("BM_BasinSweepVdp/threads:1", basin1),
                     ("BM_BasinSweepVdp/threads:2", basin2)]:
        if b is None or "error" in b:
            sys.exit(f"report.py: {label}: {'missing' if b is None else b['error']}")

    odeint_rate = odeint["items_per_second"]
    scipy_rate = scipy["evals_per_s"]
    rows = [
        ("gaitlab `analysis::ReturnMap` (locates the crossing to 1e-10)", ours["items_per_second"],
         ours["return_velocity"]),
        ("gaitlab `sim::simulate` + `SurfaceStop`, event log kept", logged["items_per_second"],
         logged["return_velocity"]),
        ("Boost.Odeint dense-output DOPRI5 + bisection (peer)", odeint_rate,
         odeint["return_velocity"]),
    ]
    for m in scipy["methods"]:
        rows.append((f"{m['name']} + terminal event (peer)", m["evals_per_s"], m["return_velocity"]))

    lines = []
    lines.append(f"Measured {ctx['date']} on {ctx['nproc']} × {ctx['cpu']} "
                 f"(load average {ctx['load_before']} before, {ctx['load_after']} after), "
                 f"commit `{ctx['commit']}`"
                 f"{' with uncommitted changes to ' + ctx['dirty'] if ctx['dirty'] else ''}, "
                 f"{bench['context'].get('gaitlab_compiler', '?')} "
                 f"{bench['context'].get('gaitlab_build_type', '?')}, scipy {scipy['scipy_version']} "
                 f"/ numpy {scipy['numpy_version']} / Python {scipy['python_version']}.")
    lines.append("")
    lines.append("Van der Pol (μ = 0.2) return map, rtol = atol = 1e-10, one core, the same 5 starts "
                 "for every contender; medians of 5 repetitions (C++), CPU time:")
    lines.append("")
    lines.append("| Contender | Return-map evals/s | vs Boost.Odeint | vs scipy (best) | "
                 "Return velocity from v* |")
    lines.append("|---|---:|---:|---:|---:|")
    for name, rate, v in rows:
        lines.append(f"| {name} | {fmt_rate(rate)} | {ratio(rate, odeint_rate)} | "
                     f"{ratio(rate, scipy_rate)} | {v:.12f} |")
    lines.append("")
    lines.append(f"Agreement: gaitlab vs Odeint, largest |Δ return velocity| over the 5 starts = "
                 f"{ours['max_abs_diff_vs_odeint']:.1e}; gaitlab vs scipy ({scipy['name']}) at v* = "
                 f"{abs(ours['return_velocity'] - scipy['return_velocity']):.1e}. "
                 f"Work per return: gaitlab {ours['steps_per_return']:.1f} steps "
                 f"(accepted + rejected), {ours['rhs_evals_per_return']:.0f} right-hand sides; "
                 f"Odeint {odeint['steps_per_return']:.1f} accepted steps, "
                 f"{odeint['dense_evals_per_return']:.0f} dense-output evaluations in the bisection; "
                 f"scipy {scipy['rhs_evals_per_return']:.0f} right-hand sides.")
    lines.append("")
    t1 = basin1["real_time"]
    t2 = basin2["real_time"]
    unit = basin1.get("time_unit", "ms")
    speedup = t1 / t2
    points = int(basin1["points"])
    side = int(round(points ** 0.5))
    lines.append(f"Basin sweep, {side} × {side} = {points:,} initial conditions, 3 returns each, "
                 f"wall time, median of 3:")
    lines.append("")
    lines.append("| Threads | Wall time | Points/s | Speed-up |")
    lines.append("|---:|---:|---:|---:|")
    lines.append(f"| 1 | {t1:,.0f} {unit} | {fmt_rate(basin1['items_per_second'])} | 1.00× |")
    lines.append(f"| 2 | {t2:,.0f} {unit} | {fmt_rate(basin2['items_per_second'])} | {speedup:.2f}× |")
    lines.append("")
    r = ours["items_per_second"] / odeint_rate
    rl = logged["items_per_second"] / odeint_rate
    # Each sweep keeps its threads busy: process CPU time below threads × wall time means other
    # jobs took the cores.
    share1 = basin1.get("core_share", basin1["cpu_time"] / basin1["real_time"])
    share2 = basin2.get("core_share", float("nan"))
    contended = not (share1 >= 0.95 and share2 >= 0.95)
    lines.append(f"Contention check: the 1-thread sweep got {share1:.2f} of its core, the "
                 f"2-thread sweep {share2:.2f} of its two (process CPU time / (threads × wall "
                 f"time); 1.00 means uncontended cores)"
                 + (" — **other jobs were running: the thread speed-up is not meaningful, and "
                    "even the CPU-time rates are depressed**." if contended else "."))
    lines.append("")
    lines.append("Targets:")
    lines.append("")
    lines.append(f"- No slower than Boost.Odeint: **{'met' if r >= ODEINT_TARGET else 'MISSED'}** — "
                 f"ReturnMap at {r:.2f}× Odeint's rate, with the event log {rl:.2f}×.")
    lines.append(f"- Basin sweep speed-up ≥ {SPEEDUP_TARGET}× on 2 threads: "
                 f"**{'met' if speedup >= SPEEDUP_TARGET else 'MISSED'}** — {speedup:.2f}×"
                 + (" (measured under contention, see above)" if contended else "") + ".")
    table = "\n".join(lines) + "\n"

    print(table)
    with open(out_md, "w") as f:
        f.write(table)
    if readme == "-":
        return
    with open(readme) as f:
        text = f.read()
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        text = head + BEGIN + "\n" + table + END + tail
        tmp = readme + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, readme)
    else:
        print(f"report.py: {readme} has no latest-figures markers; left unchanged", file=sys.stderr)


if __name__ == "__main__":
    main()
