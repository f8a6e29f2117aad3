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
    from matplotlib.patches import Circle, Patch, Rectangle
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
    "other": ["#7f7f7f", "#b07c2e", "#6a3d9a", "#17becf", "#bcbd22", "#8c564b", "#e377c2", "#393b79", "#637939",
              "#ad494a"],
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
        value = float(row[key])
    except ValueError:
        value = math.nan
    if not math.isfinite(value):  # float() reads "nan" and "inf" too
        raise InputError("%s%s: %s: \"%s\" is not a finite number" % (path, "" if line is None else ":%d" % line,
                                                                      key, row[key]))
    return value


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
        if not r["agent"]:
            raise InputError("%s:%d: agent: empty" % (path, line))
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
    row = rows[0]
    for key in ("protect_radius_m", "camera_range_m", "collision_distance_m", "exposure_s"):
        number(path, row, key, 2)
    if row["outcome"] == "failure" and row["first_failure_s"]:
        number(path, row, "first_failure_s", 2)
    return row


def nice_step(span, count):
    """A 1-2-5 step giving about `count` intervals over `span`."""
    raw = max(span, 1e-9) / count
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


def path_length(tr, t_from=-math.inf, t_to=math.inf):
    xs, ys = tr.between(t_from, t_to)
    return sum(math.hypot(xs[i + 1] - xs[i], ys[i + 1] - ys[i]) for i in range(len(xs) - 1))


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


def draw_tracks(ax, tracks, colour, t_from, t_to, ends=True):
    """The tracks over [t_from, t_to]; start and end markers where the window holds them."""
    for tr in tracks:
        c = colour[tr.agent]
        lw = 1.8 if tr.role in ("vip", "photographer") else 1.3
        xs, ys = tr.between(t_from, t_to)
        if t_to < tr.t[-1]:
            x, y = tr.at(t_to)
            xs, ys = xs + [x], ys + [y]
        ax.plot(xs, ys, color=c, lw=lw, zorder=3, solid_capstyle="round")
        if ends and t_from <= tr.t[0]:
            ax.plot(tr.x[0], tr.y[0], "o", ms=5, mfc="white", mec=c, mew=1.4, zorder=5)
        if ends and t_to >= tr.t[-1]:
            ax.plot(tr.x[-1], tr.y[-1], "s", ms=5, color=c, zorder=5)


def freeze_view(ax, margin=0.06):
    """The view is what was drawn so far (with a margin); radii drawn later are clipped rather than widen it."""
    ax.margins(margin)
    ax.autoscale_view()
    ax.set_autoscale_on(False)


def draw_times(ax, tracks, colour, t_from, t_to, tick_s, label_s, labelled):
    """A dot on every track each tick_s in [t_from, t_to]; every label_s a time label on `labelled`, skipping
    any that would land near one already placed (labels never pile up where a track circles)."""
    for tr in tracks:
        lo, hi = max(t_from, tr.t[0]), min(t_to, tr.t[-1])
        times = [k * tick_s for k in range(int(math.ceil(lo / tick_s)), int(math.floor(hi / tick_s)) + 1)]
        pts = [tr.at(t) for t in times]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", ms=2.6, mfc="white", mec=colour[tr.agent],
                    mew=0.9, zorder=4)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    min_gap = 0.07 * max(x1 - x0, y1 - y0)
    placed = []
    for k in range(int(math.ceil(t_from / label_s)), int(math.floor(t_to / label_s)) + 1):
        t = k * label_s
        if t <= labelled.t[0] or t >= labelled.t[-1] - 0.25 * label_s:
            continue
        x, y = labelled.at(t)
        if not (x0 <= x <= x1 and y0 <= y <= y1) or any(math.hypot(x - a, y - b) < min_gap for a, b in placed):
            continue
        placed.append((x, y))
        ax.annotate("%g s" % t, (x, y), xytext=(4, -9), textcoords="offset points", fontsize=7,
                    color="#333333", zorder=6, annotation_clip=True,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.75))


class Snapshot:
    """What the outcome predicate looked at, at the instant that matters: the failure, else the end."""

    def __init__(self, outcome, tracks, t_end):
        self.params = {k: float(outcome[k]) for k in ("protect_radius_m", "camera_range_m",
                                                      "collision_distance_m", "exposure_s")}
        self.failed = outcome["outcome"] == "failure"
        self.kind = outcome["failure_kind"]
        self.t = float(outcome["first_failure_s"]) if self.failed and outcome["first_failure_s"] else t_end
        by_id = {tr.agent: tr for tr in tracks}
        self.vip = next((tr for tr in tracks if tr.role == "vip"), None)
        self.photographer = next((tr for tr in tracks if tr.role == "photographer"), None)
        self.protectors = [tr for tr in tracks if tr.role == "protector"]
        self.involved = [by_id[v] for v in outcome["vehicles"].split("+") if v in by_id] if self.failed else []
        self.picture = self.failed and "picture" in self.kind
        self.collision = self.failed and "collision" in self.kind
        self.sight = self.vip is not None and self.photographer is not None and (not self.failed or self.picture)
        self.label = "%s at %.1f s: %s" % (self.kind, self.t, " + ".join(tr.agent for tr in self.involved))

    def draw(self, ax, colour):
        when = "t = %.1f s" % self.t
        p = self.params
        handles = []
        if self.picture and self.photographer is not None:
            xs, ys = self.photographer.between(self.t - p["exposure_s"], self.t)
            ax.plot(xs, ys, color=FAILURE_COLOUR, lw=5, alpha=0.35, zorder=2, solid_capstyle="round")
            handles.append(Line2D([], [], color=FAILURE_COLOUR, lw=5, alpha=0.35,
                                  label="photographer exposed for the last %g s" % p["exposure_s"]))
        if self.sight:
            (px, py), (vx, vy) = self.photographer.at(self.t), self.vip.at(self.t)
            sight_colour = FAILURE_COLOUR if self.failed else "#555555"
            ax.plot([px, vx], [py, vy], color=sight_colour, ls="--", lw=1.0, zorder=6)
            handles.append(Line2D([], [], color=sight_colour, ls="--", lw=1.0,
                                  label="line of sight photographer-VIP, %s" % when))
            for tr in self.protectors:
                x, y = tr.at(self.t)
                ax.add_patch(Circle((x, y), p["protect_radius_m"], fc=colour[tr.agent], ec="black", lw=0.6,
                                    alpha=0.45, zorder=6))
            if self.protectors:
                handles.append(Patch(fc=ROLE_COLOURS["protector"][0], ec="black", lw=0.6, alpha=0.45,
                                     label="protector blocking disk, r = %g m, %s" % (p["protect_radius_m"], when)))
            ax.add_patch(Circle((vx, vy), p["camera_range_m"], fill=False, ec="#777777", ls=":", lw=0.9, zorder=2))
            handles.append(Line2D([], [], color="#777777", ls=":", lw=0.9,
                                  label="camera range %g m around the VIP, %s" % (p["camera_range_m"], when)))
        for tr in self.involved:
            x, y = tr.at(self.t)
            ax.plot(x, y, marker="X", ms=10, color=FAILURE_COLOUR, mec="white", mew=0.8, zorder=8)
            if self.collision:
                ax.add_patch(Circle((x, y), p["collision_distance_m"] / 2, fill=False, ec=FAILURE_COLOUR, lw=1.0,
                                    zorder=7))
        if self.failed:
            handles.append(Line2D([], [], ls="", marker="X", ms=9, color=FAILURE_COLOUR, mec="white",
                                  label=self.label))
        if self.collision:
            handles.append(Line2D([], [], ls="", marker="o", ms=9, mfc="none", mec=FAILURE_COLOUR,
                                  label="disks of half the collision distance (%g m)" % p["collision_distance_m"]))
        return handles

    def window(self, tracks):
        """The close-up: [t - lead, t] and the box around the vehicles that failed the mission in it."""
        lead = max(10.0, 3 * self.params["exposure_s"])
        t0 = max(min(tr.t[0] for tr in tracks), self.t - lead)
        focus = list(self.involved)
        xs, ys = [], []
        for tr in focus:
            wx, wy = tr.between(t0, self.t)
            x, y = tr.at(self.t)
            xs += wx + [x]
            ys += wy + [y]
        half = max(max(xs) - min(xs), max(ys) - min(ys)) / 2 + 1.5
        half = max(half, 3.0, 4 * self.params["collision_distance_m"])
        cx, cy = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
        return t0, (cx - half, cx + half), (cy - half, cy + half)


def axes_in_metres(ax, adjustable="datalim"):
    ax.set_aspect("equal", adjustable=adjustable)
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]))
    ax.yaxis.set_major_locator(MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]))


def mission(args):
    tracks = read_tracks(args.poses)
    outcome = read_outcome(args.outcome)
    colour = colours(tracks)
    t_end = max(tr.t[-1] for tr in tracks)
    t_start = min(tr.t[0] for tr in tracks)
    snap = Snapshot(outcome, tracks, t_end) if outcome is not None else None
    close_up = snap is not None and snap.failed and snap.involved

    if close_up:
        fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11.5, 5.6), gridspec_kw={"width_ratios": [1.35, 1]})
    else:
        fig, ax = plt.subplots(figsize=(7.4, 5.6))
    axes_in_metres(ax)
    draw_tracks(ax, tracks, colour, t_start, t_end)
    freeze_view(ax)
    duration = t_end - t_start
    tick_s = nice_step(duration, 30)
    label_s = max(nice_step(duration, 7), tick_s)
    labelled = max(tracks, key=path_length)  # the one that travels farthest
    draw_times(ax, tracks, colour, t_start, t_end, tick_s, label_s, labelled)

    vehicle_handles = [Line2D([], [], color=colour[tr.agent], lw=1.8 if tr.role in ("vip", "photographer") else 1.3,
                              label=vehicle_label(tr)) for tr in tracks]
    marker_handles = [
        Line2D([], [], ls="", marker="o", ms=5, mfc="white", mec="#444444", mew=1.4,
               label="start (t = %g s)" % t_start),
        Line2D([], [], ls="", marker="s", ms=5, color="#444444", label="end (t = %g s)" % t_end),
        Line2D([], [], ls="", marker="o", ms=2.6, mfc="white", mec="#444444", mew=0.9,
               label="every %g s (times on %s)" % (tick_s, vehicle_label(labelled))),
    ]
    subtitle = ""
    if snap is not None:
        marker_handles += snap.draw(ax, colour)
        subtitle = "failure: " + snap.label if snap.failed else "success: no picture, no collision"
    title = args.title or args.poses
    ax.set_title(title + ("\n" + subtitle if subtitle else ""), loc="left")

    if close_up:
        t0, xlim, ylim = snap.window(tracks)
        axes_in_metres(zoom, adjustable="box")  # square limits: a square close-up, exactly the box
        zoom.set_xlim(*xlim)
        zoom.set_ylim(*ylim)
        zoom.set_autoscale_on(False)
        draw_tracks(zoom, tracks, colour, t0, snap.t, ends=False)
        span = snap.t - t0
        mover = max(snap.involved, key=lambda tr: path_length(tr, t0, snap.t))
        draw_times(zoom, tracks, colour, t0, snap.t, nice_step(span, 10), nice_step(span, 4), mover)
        snap.draw(zoom, colour)
        zoom.set_title("close-up (the box on the left):\nthe %g s up to the %s" % (round(span, 1), snap.kind),
                       loc="left")
        marker_handles.insert(3, Line2D([], [], ls="", marker="o", ms=2.6, mfc="white", mec="#444444", mew=0.9,
                                        label="close-up: every %g s (times on %s)" %
                                        (nice_step(span, 10), vehicle_label(mover))))
        # A box in the overview shows where the close-up is.
        ax.add_patch(Rectangle((xlim[0], ylim[0]), xlim[1] - xlim[0], ylim[1] - ylim[0],
                                                  fill=False, ec="#444444", lw=0.8, ls="-", zorder=9))
        fig.tight_layout()
        # Below both panels: the vehicles, and beside them what the marks mean.
        vehicles = fig.legend(handles=vehicle_handles, title="vehicles", loc="upper left", frameon=False,
                              bbox_to_anchor=(0.06, 0.0), ncol=1 if len(vehicle_handles) <= 5 else 2,
                              alignment="left")
        fig.canvas.draw()
        right = vehicles.get_window_extent().transformed(fig.transFigure.inverted()).x1
        fig.legend(handles=marker_handles, loc="upper left", bbox_to_anchor=(right + 0.03, 0.0), ncol=2,
                   frameon=False)
    else:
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
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)  # clear of the data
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
