#!/usr/bin/python3
"""Work-precision plot of a `swesph study` CSV file.

usage: plot_study.py STUDY.csv STUDY.png

Two log-log panels: the grid RMS depth error against the median wall time, and against the particle count, one line
per value of the varied key (a single line when only the particle count varies), each segment annotated with the
observed order p = log(e_k/e_{k+1}) / log(N_{k+1}/N_k) that the study computed (against the particle count) or the
error's fall per unit of wall time (against wall time). Debian's python3-matplotlib with the
Agg backend: no display needed.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (the backend must be chosen first)


def read_study(path):
    """The comment lines (without '# ') and the rows as dicts."""
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    comments = [line[2:] for line in lines if line.startswith("#")]
    rows = list(csv.DictReader(line for line in lines if not line.startswith("#")))
    return comments, rows


def grouped(rows):
    """Rows by varied value, in file order (the study writes each group's counts ascending)."""
    groups = {}
    for row in rows:
        groups.setdefault(row["varied_value"], []).append(row)
    return groups


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    comments, rows = read_study(argv[1])
    if not rows:
        sys.stderr.write(f"{argv[1]}: no rows\n")
        return 1
    machine = next((c[len("machine: "):] for c in comments if c.startswith("machine: ")), "")
    key = rows[0]["varied_key"]

    figure, (by_time, by_count) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    for index, (value, group) in enumerate(grouped(rows).items()):
        error = [float(r["rms_depth_grid_m"]) for r in group]
        wall = [float(r["wall_time_s"]) for r in group]
        count = [int(r["particles"]) for r in group]
        label = f"{key} = {value}" if key else group[0]["case"]
        line, = by_time.loglog(wall, error, "o-", label=label)
        by_count.loglog(count, error, "o-", color=line.get_color(), label=label)
        for k in range(1, len(group)):
            order = group[k]["observed_order"]
            if not order:
                continue
            # At the geometric midpoint of the segment: where a log-log slope is read.
            mid_count = (count[k - 1] * count[k]) ** 0.5
            mid_error = (error[k - 1] * error[k]) ** 0.5
            # Each line's labels a row lower than the previous line's: close lines must not print on each other.
            offset = (4, 4 - 11 * index)
            by_count.annotate(f"p = {float(order):.2f}", (mid_count, mid_error), textcoords="offset points",
                              xytext=offset, fontsize=8, color=line.get_color())
            # Against wall time the slope is the error's fall per unit of cost, not p: steps grow with N as
            # the CFL time step shrinks, so the cost grows about as N^2 and this slope is about p/2.
            if wall[k] != wall[k - 1]:
                slope = math.log(error[k - 1] / error[k]) / math.log(wall[k] / wall[k - 1])
                mid_wall = (wall[k - 1] * wall[k]) ** 0.5
                by_time.annotate(f"{slope:.2f}", (mid_wall, mid_error), textcoords="offset points", xytext=offset,
                                 fontsize=8, color=line.get_color())

    by_time.set_xlabel("wall time (s), median of runs")
    by_time.set_title(r"annotated: $\log(e_k/e_{k+1})\,/\,\log(t_{k+1}/t_k)$", fontsize=9)
    by_count.set_xlabel("particles")
    by_count.set_title(r"annotated: observed order $p = \log(e_k/e_{k+1})\,/\,\log(N_{k+1}/N_k)$", fontsize=9)
    for axes in (by_time, by_count):
        axes.set_ylabel("RMS depth error on the grid (m)")
        axes.grid(True, which="both", alpha=0.3)
        axes.legend(fontsize=8)
    record_time = rows[-1]["record_time_s"]
    figure.suptitle(f"{rows[0]['case']}: error at t = {float(record_time):g} s against cost\n{machine}", fontsize=10)
    figure.savefig(argv[2], dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
