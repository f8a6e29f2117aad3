#!/usr/bin/env python3
"""Flotilla's figures, drawn by matplotlib from the CSV files the C++ tools write (docs/VERIFY.md, "Figures").

One subcommand per figure kind; each writes OUT.svg (vector) and OUT.png (raster, 200 dpi):

  flotilla_figures.py mission  --poses poses.csv [--outcome outcome.csv] [--title T] --out OUT
  flotilla_figures.py estimate --data estimate.csv [--interval NAME] [--title T] --out OUT
  flotilla_figures.py roc      --data roc.csv [--auc-label TEXT] [--title T] --out OUT

Input columns:
  poses.csv     t_s,agent,role,true_x_m,true_y_m,... (flotilla sil; the estimate est_x_m,est_y_m if no truth)
  outcome.csv   outcome,failure_kind,first_failure_s,vehicles,... (one row; flotilla sil and flotilla report)
  estimate.csv  trials,estimate,ci_lower,ci_upper
  roc.csv       false_positive_rate,true_positive_rate

Exit codes: 0 written, 1 bad input or cannot write, 2 usage, 3 matplotlib missing.
"""

import argparse
import csv
import math
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, never a display
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Patch
    from matplotlib.ticker import MaxNLocator
except ImportError as e:
    sys.stderr.write(
        "flotilla figures: matplotlib is not available to %s (%s): install python3-matplotlib "
        "(apt-get install python3-matplotlib, or scripts/setup)\n" % (sys.executable, e)
    )
    sys.exit(3)

ROLE_NAMES = {"vip": "VIP", "photographer": "photographer", "protector": "protector", "other": "other"}
ROLE_ORDER = {"vip": 0, "photographer": 1, "protector": 2, "other": 3}
# One hue per role; vehicles of one role take shades of it.
ROLE_COLOURS = {
    "vip": ["#1b7837"],
    "photographer": ["#c51b7d"],
    "protector": ["#2166ac", "#4393c3", "#053061", "#5e8fc7", "#1a4f8a", "#7fb2e0", "#0b3d75", "#3d7dbb"],
    "other": ["#7f7f7f", "#b07c2e", "#6a3d9a", "#999999"],
}
FAILURE_COLOUR = "#d62728"


class InputError(Exception):
    pass


def style():
    plt.rcParams.update(
        {
            "font.size": 9,
            "axes.titlesize": 10,
            "axes.labelsize": 9,
            "legend.fontsize": 8,
            "xtick.labelsize": 8,
            "ytick.labelsize": 8,
            "axes.grid": True,
            "grid.color": "#dddddd",
            "grid.linewidth": 0.6,
            "svg.hashsalt": "flotilla",  # the same data gives the same SVG
            "svg.fonttype": "none",  # text stays text: searchable, editable in a paper's figure
        }
    )


def save(fig, out):
    try:
        fig.savefig(out + ".svg", bbox_inches="tight", metadata={"Date": None})
        fig.savefig(out + ".png", dpi=200, bbox_inches="tight")
    except OSError as e:
        raise InputError("%s: cannot write: %s" % (out, e.strerror or e))
    plt.close(fig)


def read_csv(path, required):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError("%s: cannot read: %s" % (path, e.strerror or e))
    if not rows:
        raise InputError("%s: empty (no header)" % path)
    header = rows[0]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError("%s: no column %s (header: %s)" % (path, ", ".join(missing), ",".join(header)))
    index = {name: i for i, name in enumerate(header)}
    out = []
    for line, row in enumerate(rows[1:], start=2):
        if not row:
            continue
        if len(row) < len(header):
            raise InputError("%s:%d: %d fields, the header has %d" % (path, line, len(row), len(header)))
        out.append({name: row[i] for name, i in index.items()})
    return out


def number(path, row, key, line=None):
    try:
        return float(row[key])
    except ValueError:
        raise InputError("%s%s: %s: \"%s\" is not a number" % (path, "" if line is None else ":%d" % line,
                                                               key, row[key]))


# ---------------------------------------------------------------------------------------------------- mission


class Track:
    def __init__(self, agent, role):
        self.agent, self.role = agent, role
        self.t, self.x, self.y = [], [], []

    def at(self, t):
        """Position at time t, linear between samples, held at the ends."""
        ts = self.t
        if t <= ts[0]:
            return self.x[0], self.y[0]
        if t >= ts[-1]:
            return self.x[-1], self.y[-1]
        lo, hi = 0, len(ts) - 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if ts[mid] <= t:
                lo = mid
            else:
                hi = mid
        a = (t - ts[lo]) / (ts[hi] - ts[lo]) if ts[hi] > ts[lo] else 0.0
        return self.x[lo] + a * (self.x[hi] - self.x[lo]), self.y[lo] + a * (self.y[hi] - self.y[lo])

    def between(self, t0, t1):
        xs = [x for t, x in zip(self.t, self.x) if t0 <= t <= t1]
        ys = [y for t, y in zip(self.t, self.y) if t0 <= t <= t1]
        return xs, ys


def read_tracks(path):
    rows = read_csv(path, ["t_s", "agent", "role", "true_x_m", "true_y_m", "est_x_m", "est_y_m"])
    tracks = {}
    for line, r in enumerate(rows, start=2):
        truth = r["true_x_m"] != ""
        x = number(path, r, "true_x_m" if truth else "est_x_m", line)
        y = number(path, r, "true_y_m" if truth else "est_y_m", line)
        t = number(path, r, "t_s", line)
        tr = tracks.setdefault(r["agent"], Track(r["agent"], r["role"] if r["role"] in ROLE_ORDER else "other"))
        if tr.t and t <= tr.t[-1]:
            continue  # one sample per time
        tr.t.append(t)
        tr.x.append(x)
        tr.y.append(y)
    if not tracks:
        raise InputError("%s: no rows" % path)
    return sorted(tracks.values(), key=lambda tr: (ROLE_ORDER[tr.role], tr.agent))


def read_outcome(path):
    if not path:
        return None
    rows = read_csv(path, ["outcome", "failure_kind", "first_failure_s", "vehicles", "protect_radius_m",
                           "camera_range_m", "collision_distance_m", "exposure_s"])
    if len(rows) != 1:
        raise InputError("%s: %d rows, expected one" % (path, len(rows)))
    return rows[0]


def nice_step(span, count):
    """A 1-2-5 step giving about `count` intervals over `span`."""
    raw = max(span, 1e-9) / count
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


def path_length(tr):
    return sum(math.hypot(tr.x[i + 1] - tr.x[i], tr.y[i + 1] - tr.y[i]) for i in range(len(tr.t) - 1))


def vehicle_label(tr):
    if tr.role == "other":
        return tr.agent
    if tr.agent.lower() == tr.role or tr.agent.lower() == ROLE_NAMES[tr.role].lower():
        return ROLE_NAMES[tr.role]
    return "%s (%s)" % (tr.agent, ROLE_NAMES[tr.role])


def colours(tracks):
    used = {}
    out = {}
    for tr in tracks:
        palette = ROLE_COLOURS[tr.role]
        out[tr.agent] = palette[used.get(tr.role, 0) % len(palette)]
        used[tr.role] = used.get(tr.role, 0) + 1
    return out


def mission(args):
    tracks = read_tracks(args.poses)
    outcome = read_outcome(args.outcome)
    colour = colours(tracks)
    by_id = {tr.agent: tr for tr in tracks}
    t_end = max(tr.t[-1] for tr in tracks)
    t_start = min(tr.t[0] for tr in tracks)

    fig, ax = plt.subplots(figsize=(7.4, 5.6))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]))
    ax.yaxis.set_major_locator(MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]))

    vehicle_handles = []
    for tr in tracks:
        c = colour[tr.agent]
        lw = 1.8 if tr.role in ("vip", "photographer") else 1.3
        ax.plot(tr.x, tr.y, color=c, lw=lw, zorder=3, solid_capstyle="round")
        ax.plot(tr.x[0], tr.y[0], "o", ms=5, mfc="white", mec=c, mew=1.4, zorder=5)
        ax.plot(tr.x[-1], tr.y[-1], "s", ms=5, color=c, zorder=5)
        vehicle_handles.append(Line2D([], [], color=c, lw=lw, label=vehicle_label(tr)))

    # The view is the tracks' (with a margin); radii drawn later are clipped to it rather than widen it.
    ax.margins(0.06)
    ax.autoscale_view()
    ax.set_autoscale_on(False)

    # Time along the tracks: a dot on every track each `tick_s`, a few of them labelled on the VIP's.
    duration = t_end - t_start
    tick_s = nice_step(duration, 30)
    label_s = nice_step(duration, 7)
    label_s = max(label_s, tick_s)
    for tr in tracks:
        k0 = math.ceil(tr.t[0] / tick_s)
        times = [k * tick_s for k in range(int(k0), int(tr.t[-1] / tick_s) + 1)]
        pts = [tr.at(t) for t in times]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", ms=2.6, mfc="white", mec=colour[tr.agent],
                    mew=0.9, zorder=4)
    # Labels go on the track that travels farthest, skipping any that would land near one already placed.
    labelled = max(tracks, key=path_length)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    min_gap = 0.07 * max(x1 - x0, y1 - y0)
    placed = []
    for k in range(1, int(labelled.t[-1] / label_s) + 1):
        t = k * label_s
        if t >= labelled.t[-1] - 0.5 * label_s:
            break
        x, y = labelled.at(t)
        if any(math.hypot(x - px, y - py) < min_gap for px, py in placed):
            continue
        placed.append((x, y))
        ax.annotate("%g s" % t, (x, y), xytext=(4, -9), textcoords="offset points", fontsize=7,
                    color="#333333", zorder=6,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.75))

    marker_handles = [
        Line2D([], [], ls="", marker="o", ms=5, mfc="white", mec="#444444", mew=1.4, label="start (t = %g s)" % t_start),
        Line2D([], [], ls="", marker="s", ms=5, color="#444444", label="end (t = %g s)" % t_end),
        Line2D([], [], ls="", marker="o", ms=2.6, mfc="white", mec="#444444", mew=0.9,
               label="every %g s (times on %s)" % (tick_s, vehicle_label(labelled))),
    ]

    # The instant that matters: the failure, else the end. What the predicate looked at is drawn there only.
    subtitle = ""
    if outcome is not None:
        params = {k: float(outcome[k]) for k in ("protect_radius_m", "camera_range_m", "collision_distance_m",
                                                 "exposure_s")}
        failed = outcome["outcome"] == "failure"
        kind = outcome["failure_kind"]
        t_snap = float(outcome["first_failure_s"]) if failed and outcome["first_failure_s"] else t_end
        vip = next((tr for tr in tracks if tr.role == "vip"), None)
        photographer = next((tr for tr in tracks if tr.role == "photographer"), None)
        protectors = [tr for tr in tracks if tr.role == "protector"]
        when = "t = %.1f s" % t_snap
        if failed and "picture" in kind and photographer is not None and vip is not None:
            xs, ys = photographer.between(t_snap - params["exposure_s"], t_snap)
            ax.plot(xs, ys, color=FAILURE_COLOUR, lw=5, alpha=0.35, zorder=2, solid_capstyle="round")
            marker_handles.append(Line2D([], [], color=FAILURE_COLOUR, lw=5, alpha=0.35,
                                         label="photographer exposed the last %g s" % params["exposure_s"]))
        if vip is not None and photographer is not None and (not failed or "picture" in kind):
            (px, py), (vx, vy) = photographer.at(t_snap), vip.at(t_snap)
            ax.plot([px, vx], [py, vy], color=FAILURE_COLOUR if failed else "#555555", ls="--", lw=1.0, zorder=6)
            marker_handles.append(Line2D([], [], color=FAILURE_COLOUR if failed else "#555555", ls="--", lw=1.0,
                                         label="line of sight photographer-VIP, %s" % when))
            for tr in protectors:
                x, y = tr.at(t_snap)
                ax.add_patch(Circle((x, y), params["protect_radius_m"], fc=colour[tr.agent], ec="black", lw=0.6,
                                    alpha=0.45, zorder=6))
            if protectors:
                marker_handles.append(Patch(fc=ROLE_COLOURS["protector"][0], ec="black", lw=0.6, alpha=0.45,
                                            label="protector blocking disk, r = %g m, %s" %
                                            (params["protect_radius_m"], when)))
            ax.add_patch(Circle((vx, vy), params["camera_range_m"], fill=False, ec="#777777", ls=":", lw=0.9,
                                zorder=2))
            marker_handles.append(Line2D([], [], color="#777777", ls=":", lw=0.9,
                                         label="camera range %g m around the VIP, %s" %
                                         (params["camera_range_m"], when)))
        if failed:
            involved = [by_id[v] for v in outcome["vehicles"].split("+") if v in by_id]
            for tr in involved:
                x, y = tr.at(t_snap)
                ax.plot(x, y, marker="X", ms=10, color=FAILURE_COLOUR, mec="white", mew=0.8, zorder=8)
                if "collision" in kind:
                    ax.add_patch(Circle((x, y), params["collision_distance_m"] / 2, fill=False,
                                        ec=FAILURE_COLOUR, lw=0.9, zorder=7))
            label = "%s at %.1f s: %s" % (kind, t_snap, " + ".join(tr.agent for tr in involved))
            marker_handles.append(Line2D([], [], ls="", marker="X", ms=9, color=FAILURE_COLOUR, mec="white",
                                         label=label))
            if "collision" in kind:
                marker_handles.append(Line2D([], [], ls="", marker="o", ms=9, mfc="none", mec=FAILURE_COLOUR,
                                             label="collision distance %g m (circles of half of it)" %
                                             params["collision_distance_m"]))
            subtitle = "failure: " + label
        else:
            subtitle = "success: no picture, no collision"

    title = args.title or args.poses
    ax.set_title(title + ("\n" + subtitle if subtitle else ""), loc="left")
    first = ax.legend(handles=vehicle_handles, title="vehicles", loc="upper left", bbox_to_anchor=(1.02, 1.0),
                      borderaxespad=0.0, frameon=False, alignment="left")
    ax.add_artist(first)
    ax.legend(handles=marker_handles, loc="lower left", bbox_to_anchor=(1.02, 0.0), borderaxespad=0.0,
              frameon=False)
    save(fig, args.out)


# ---------------------------------------------------------------------------------------------- estimate, ROC


def estimate(args):
    rows = read_csv(args.data, ["trials", "estimate", "ci_lower", "ci_upper"])
    if not rows:
        raise InputError("%s: no rows" % args.data)
    n = [number(args.data, r, "trials", i) for i, r in enumerate(rows, start=2)]
    est = [number(args.data, r, "estimate", i) for i, r in enumerate(rows, start=2)]
    lo = [number(args.data, r, "ci_lower", i) for i, r in enumerate(rows, start=2)]
    hi = [number(args.data, r, "ci_upper", i) for i, r in enumerate(rows, start=2)]
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    ax.fill_between(n, lo, hi, color="#9ecae1", alpha=0.6, lw=0,
                    label="%s, final [%.4g, %.4g]" % (args.interval, lo[-1], hi[-1]))
    ax.plot(n, est, color="#08519c", lw=1.6, marker="o" if len(n) <= 40 else None, ms=2.5,
            label="estimate, final %.4g after %d trials" % (est[-1], n[-1]))
    ax.xaxis.set_major_locator(MaxNLocator(integer=True, nbins=8))
    ax.set_xlim(min(n) - 0.5 if len(n) == 1 else min(n), max(n) + (0.5 if len(n) == 1 else 0))
    ax.set_ylim(0, min(1.0, max(max(hi) * 1.1, 0.05)))
    ax.set_xlabel("trials counted (index order)")
    ax.set_ylabel("P(failure)")
    ax.set_title(args.title or "failure probability estimate", loc="left")
    ax.legend(loc="best", frameon=True, framealpha=0.9)
    save(fig, args.out)


def roc(args):
    rows = read_csv(args.data, ["false_positive_rate", "true_positive_rate"])
    if not rows:
        raise InputError("%s: no rows" % args.data)
    fpr = [number(args.data, r, "false_positive_rate", i) for i, r in enumerate(rows, start=2)]
    tpr = [number(args.data, r, "true_positive_rate", i) for i, r in enumerate(rows, start=2)]
    fig, ax = plt.subplots(figsize=(4.6, 4.6))
    ax.plot([0, 1], [0, 1], ls="--", color="#888888", lw=1.0, label="chance (AUC 0.5)")
    ax.plot(fpr, tpr, color="#08519c", lw=1.8, drawstyle="default", label=args.auc_label or "ROC")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    ax.set_xlabel("false positive rate")
    ax.set_ylabel("true positive rate")
    ax.set_title(args.title or "ROC", loc="left", pad=8)
    ax.legend(loc="lower right", frameon=True, framealpha=0.9)
    save(fig, args.out)


def main(argv):
    p = argparse.ArgumentParser(prog="flotilla_figures.py", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="figure", required=True)
    m = sub.add_parser("mission", help="overhead trajectories of a recorded mission")
    m.add_argument("--poses", required=True)
    m.add_argument("--outcome", default="")
    m.add_argument("--title", default="")
    m.add_argument("--out", required=True, help="output path without extension (writes .svg and .png)")
    e = sub.add_parser("estimate", help="failure probability estimate and interval vs trials")
    e.add_argument("--data", required=True)
    e.add_argument("--interval", default="confidence interval")
    e.add_argument("--title", default="")
    e.add_argument("--out", required=True)
    r = sub.add_parser("roc", help="ROC curve of the attribution model")
    r.add_argument("--data", required=True)
    r.add_argument("--auc-label", default="")
    r.add_argument("--title", default="")
    r.add_argument("--out", required=True)
    args = p.parse_args(argv)
    style()
    try:
        {"mission": mission, "estimate": estimate, "roc": roc}[args.figure](args)
    except InputError as err:
        sys.stderr.write("flotilla figures: %s\n" % err)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
