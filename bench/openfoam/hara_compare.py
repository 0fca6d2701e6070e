#!/usr/bin/python3
"""Compression-wave plateau of a train entering a tunnel against Hara's formula (issue #11).

    /usr/bin/python3 bench/openfoam/hara_compare.py RUN_DIR [RUN_DIR ...] [--labels A,B]
                     [--tolerance 0.10] [--check-label NAME] [--plot PNG]

Each RUN_DIR is a results folder of bench/openfoam/hara_2d*.yaml (timeseries.csv and case.yaml,
the case as the coupler ran it). For every tunnel probe `<name>_p_pa` of every run: the time the
gauge pressure first reaches half of Hara's value (the front), and the plateau: the gauge pressure
from the end of the front's rise (half the nose's passage, nose_length / 2U, + 0.01 s, at least
0.03 s) to 0.25 s after it, its mean and the sample furthest from Hara's value (the test is a
flat plateau: a mean near Hara's value made of pulses and troughs does not pass) - inside the
window between the front and the first of the expansion from the tail's entry (car length / U
later) and the reflection from the exit portal (2 (L - x) / c later), which the script checks.
Hara's formula (Hara 1961, as given in Baker et al., Train Aerodynamics, 2019), one-dimensional,
no losses:

    dp = rho U^2 / 2 * (1 - (1 - b)^2) / ((1 - M) (M + (1 - b)^2)),  M = U / c,  b = blockage,

with rho and c from fluid.atmosphere (ideal gas, R = 287.05 J/(kg K), gamma = 1.4). Prints a
table and exits 1 when a plateau sample is more than --tolerance (relative) from Hara's value,
2 on bad input; with --check-label only that run's rows count (the others are printed for comparison).
Needs yaml and (for --plot) matplotlib: Debian python3-yaml, python3-matplotlib.
"""
import argparse
import csv
import math
import os
import sys

R_AIR = 287.05
GAMMA = 1.4
FRONT_TO_WINDOW_S = 0.03
WINDOW_END_S = 0.25


def fail(message):
    print(f"hara_compare.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_case(run_dir):
    import yaml
    path = os.path.join(run_dir, "case.yaml")
    try:
        with open(path, encoding="utf-8") as f:
            case = yaml.safe_load(f)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    try:
        train, tunnel, fluid = case["train"], case["tunnel"], case["fluid"]
        cars = train["cars"]
        c = {
            "U": float(train["speed_m_s"]),
            "blockage": float(train["area_m2"]) / float(tunnel["area_m2"]),
            "tunnel_length": float(tunnel["length_m"]),
            "train_length": sum(float(c["length_m"]) for c in cars),
            "nose_length": float(train.get("nose_length_m", 0.0)),
            "p0": float(fluid["atmosphere"]["pressure_pa"]),
            "T0": float(fluid["atmosphere"]["temperature_k"]),
            "probes": {p["name"]: float(p["x_m"]) for p in fluid["probes"]["tunnel"]},
        }
    except (KeyError, TypeError, ValueError) as e:
        fail(f"{path}: missing or bad key {e}")
    if not 0 < c["blockage"] < 1:
        fail(f"{path}: train.area_m2 / tunnel.area_m2 = {c['blockage']:.3f}; Hara's formula needs "
             "a blockage in (0, 1)")
    if not (c["U"] > 0 and c["T0"] > 0 and c["p0"] > 0 and c["probes"]):
        fail(f"{path}: train.speed_m_s and fluid.atmosphere's pressure_pa and temperature_k "
             "must be positive, and fluid.probes.tunnel must name at least one probe")
    if not c["nose_length"] >= 0:
        fail(f"{path}: train.nose_length_m = {c['nose_length']}; it must be 0 or more")
    return c


def hara(c):
    rho = c["p0"] / (R_AIR * c["T0"])
    sound = math.sqrt(GAMMA * R_AIR * c["T0"])
    m = c["U"] / sound
    b = c["blockage"]
    return 0.5 * rho * c["U"] ** 2 * (1 - (1 - b) ** 2) / ((1 - m) * (m + (1 - b) ** 2)), sound


def read_series(run_dir, columns):
    path = os.path.join(run_dir, "timeseries.csv")
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows:
        fail(f"{path}: no rows")
    for col in columns:
        if col not in rows[0]:
            fail(f"{path}: no column '{col}'")
    t = [float(r["time_s"]) for r in rows]
    return t, {col: [float(r[col]) for r in rows] for col in columns}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", default="")
    ap.add_argument("--tolerance", type=float, default=0.10)
    ap.add_argument("--plot", default="")
    ap.add_argument("--check-label", default="")
    a = ap.parse_args()
    labels = a.labels.split(",") if a.labels else [os.path.basename(r.rstrip("/")) for r in a.runs]
    if len(labels) != len(a.runs):
        fail(f"--labels has {len(labels)} names for {len(a.runs)} runs")
    if not 0 < a.tolerance < 1:
        fail(f"--tolerance must be in (0, 1), got {a.tolerance}")
    if a.check_label and a.check_label not in labels:
        fail(f"--check-label {a.check_label} is not one of the labels {','.join(labels)}")

    results = []
    worst = 0.0
    print(f"{'run':<12} {'probe':<10} {'x m':>6} {'front s':>8} {'plateau Pa':>11} "
          f"{'Hara Pa':>9} {'rel.':>7} {'worst':>7}")
    for run, label in zip(a.runs, labels):
        c = read_case(run)
        dp, sound = hara(c)
        cols = [f"{n}_p_pa" for n in c["probes"]]
        t, series = read_series(run, cols)
        for name, x in c["probes"].items():
            p = series[f"{name}_p_pa"]
            front = next((ti for ti, pi in zip(t, p) if pi >= 0.5 * dp), None)
            if front is None:
                fail(f"{run}: probe {name} never reaches half of Hara's {dp:.0f} Pa")
            # The front rises over the nose's passage; the half-value point lies mid-rise.
            lo = front + max(FRONT_TO_WINDOW_S, 0.5 * c["nose_length"] / c["U"] + 0.01)
            hi = front + WINDOW_END_S
            if lo >= hi:
                fail(f"{run}: probe {name}: the nose's passage ({c['nose_length']} m) leaves no "
                     f"plateau window before {WINDOW_END_S} s after the front")
            # The plateau ends with the tail's expansion wave or the exit reflection.
            ends = min(c["train_length"] / c["U"], 2 * (c["tunnel_length"] - x) / sound)
            if hi > front + ends:
                fail(f"{run}: probe {name}: the window ends {hi - front:.3f} s after the front, "
                     f"after the plateau's end {ends:.3f} s; use a longer tunnel or train")
            if hi > t[-1]:
                fail(f"{run}: probe {name}: the run ends at {t[-1]:.3f} s, before the window's "
                     f"end {hi:.3f} s; run longer")
            window = [pi for ti, pi in zip(t, p) if lo <= ti <= hi]
            plateau = sum(window) / len(window)
            rel = plateau / dp - 1
            furthest = max(window, key=lambda pi: abs(pi / dp - 1)) / dp - 1
            if not a.check_label or label == a.check_label:
                worst = max(worst, abs(furthest))
            results.append((label, name, t, p, dp, front))
            print(f"{label:<12} {name:<10} {x:6.1f} {front:8.3f} {plateau:11.1f} {dp:9.1f} "
                  f"{rel:+7.3f} {furthest:+7.3f}")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4.5))
        for label, name, t, p, dp, front in results:
            ax.plot(t, [pi / 1000 for pi in p], label=f"{label}, {name}")
        ax.axhline(results[0][4] / 1000, color="k", ls="--", lw=1, label="Hara (1961)")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("gauge pressure [kPa]")
        ax.set_title("Compression wave at tunnel wall probes")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"plot: {a.plot}")
    checked = f" ({a.check_label})" if a.check_label else ""
    print(f"largest deviation of a plateau sample from Hara{checked}: {worst:.3f} "
          f"(tolerance {a.tolerance})")
    sys.exit(1 if worst > a.tolerance else 0)


if __name__ == "__main__":
    main()
