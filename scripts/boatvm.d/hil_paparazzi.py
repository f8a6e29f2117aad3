#!/usr/bin/env python3
"""The hardware-in-the-loop Paparazzi fleet of scripts/boatvm: four SIL boats on the host (flotillad hal=sim,
real time, started directly, no lockstep launcher) gossip by unicast with the VM's hal=platypus daemon, agent
p1, whose boat is the Lutra emulator. The vip holds at (0,0), the photographer stalks it from (25,0), and the
protectors p1 (the VM), p2 and p3 keep a line between them (assign=dynamic: each protector picks its slot from
the others' gossiped positions and claims). Samples both fleets' knowledge once a second, then prints what it
judged as two lines for boatvm:
  hil-gossip OK DETAIL       the host's knowledge of p1 follows the emulated boat, the VM's of the host boats
                             follows theirs
  hil-paparazzi OK DETAIL    the three protectors claim three distinct slots (seen by the host and by the VM),
                             the emulated boat keeps within 3 m of its slot (median), the photographer's sight
                             line to the vip is blocked by a protector in at least 80 % of the samples in which
                             it is within camera range
OK is 1 or 0. With --self-test, p1 is a fifth SIL daemon on the host (no VM): a check of this script alone.
Usage: hil_paparazzi.py --flotillad BIN --flotctl BIN --run DIR --base-port N
         (--vm-shell PORT --lutra-state FILE | --self-test) [--duration S] [--window S]
Host ports: gossip N+1..N+4 (vip, photographer, p2, p3; N+5 for p1 under --self-test), shells N+11..N+15,
all on 127.0.0.1. The VM's daemon must send to 10.0.2.2:N+1..N+4 (slirp's address of the host's loopback) and
the host's datagrams reach it through qemu's hostfwd udp:127.0.0.1:N-:40000: gossip carries the sender's id in
its header and never looks at the source address, so slirp's NAT of the source does not matter."""
import argparse
import math
import os
import signal
import subprocess
import sys
import time

LINE_ARGS = {"vip": "vip", "photographer": "photographer", "protectors": "p1,p2,p3", "buffer": "2",
             "distance": "0.5", "assign": "dynamic"}
# id, start (fleet frame, m), algorithm, its args. p1 is the VM's unless --self-test.
HOST_FLEET = [
    ("vip", "0,0", "hold", {}),
    ("photographer", "25,0", "stalk", {"vip": "vip", "camera_range": "10", "speed": "0.8",
                                       "avoid": "vip,p1,p2,p3"}),
    ("p2", "3,2.5", "line", LINE_ARGS),
    ("p3", "-3,-2.5", "line", LINE_ARGS),
]
SELF_TEST_P1 = ("p1", "-3,2.5", "line", LINE_ARGS)
PROTECTORS = ["p1", "p2", "p3"]
PROTECT_RADIUS_M = 1.5  # scenarios/paparazzi-line.conf's outcome.protect_radius_m
CAMERA_RANGE_M = 12.0   # and its outcome.camera_range_m
BUFFER_M = 2.0


def parse_list(text):
    """`list agent.` lines -> {key: value text}."""
    out = {}
    for line in text.splitlines():
        key, sep, value = line.partition("=")
        if sep:
            out[key] = value
    return out


def location(view, agent):
    value = view.get("agent.%s.location" % agent)
    if not value:
        return None
    try:
        parts = [float(p) for p in value.strip("[]").split(",")]
    except ValueError:
        return None
    return (parts[0], parts[1]) if len(parts) >= 2 else None


def slot(view, agent):
    try:
        return int(view.get("agent.%s.slot" % agent, "-1"))
    except ValueError:
        return -1


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def segment_distance(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    n = ax * ax + ay * ay
    t = 0.0 if n == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / n))
    return dist(p, (a[0] + t * ax, a[1] + t * ay))


def slot_point(vip, photographer, index):
    """algorithms/formation_slots.cpp's line slot `index` (distance 0.5, buffer 2, no prediction)."""
    bearing = math.atan2(photographer[1] - vip[1], photographer[0] - vip[0])
    side = index // 2 if index % 2 == 0 else -(index + 1) // 2
    mx, my = 0.5 * (vip[0] + photographer[0]), 0.5 * (vip[1] + photographer[1])
    return (mx - math.sin(bearing) * side * BUFFER_M, my + math.cos(bearing) * side * BUFFER_M)


def median(values):
    s = sorted(values)
    if not s:
        return None
    m = len(s) // 2
    return s[m] if len(s) % 2 else 0.5 * (s[m - 1] + s[m])


def fmt(x):
    return "?" if x is None else "%.2f" % x


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--flotillad", required=True)
    ap.add_argument("--flotctl", required=True)
    ap.add_argument("--run", required=True)
    ap.add_argument("--base-port", type=int, required=True)
    ap.add_argument("--vm-shell", type=int)
    ap.add_argument("--lutra-state")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("--duration", type=float, default=75)
    ap.add_argument("--window", type=float, default=30)
    ap.add_argument("--deaf-p1", action="store_true", help="--self-test's negative control: p1 gossips to no one")
    a = ap.parse_args()
    if not a.self_test and (a.vm_shell is None or a.lutra_state is None):
        ap.error("--vm-shell and --lutra-state, or --self-test")
    os.makedirs(a.run, exist_ok=True)
    fleet = HOST_FLEET + ([SELF_TEST_P1] if a.self_test else [])
    gossip = {v[0]: a.base_port + 1 + i for i, v in enumerate(fleet)}
    shell = {v[0]: a.base_port + 11 + i for i, v in enumerate(fleet)}
    vm_forward = "127.0.0.1:%d" % a.base_port  # qemu's hostfwd to the VM's transport.port
    procs = []

    def stop(*_):
        for p in procs:
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=5)
            except subprocess.TimeoutExpired:
                p.kill()

    signal.signal(signal.SIGTERM, lambda *_: (stop(), sys.exit(1)))
    for agent, start, algorithm, args in fleet:
        peers = ["127.0.0.1:%d" % gossip[o] for o in gossip if o != agent]
        if agent == "p1" and a.deaf_p1:
            peers = ["127.0.0.1:%d" % (a.base_port + 9)]  # nobody listens there
        if not a.self_test:
            peers.append(vm_forward)
        sets = {"agent.id": agent, "fleet.domain": "paparazzi", "hal": "sim", "sim.model": "boat",
                "sim.start": start, "sim.seed": str(len(procs) + 1), "loop.hz": "10", "send.hz": "5",
                "transport.mode": "unicast", "transport.bind": "127.0.0.1", "transport.port": str(gossip[agent]),
                "transport.peers": ",".join(peers), "shell.bind": "127.0.0.1", "shell.port": str(shell[agent]),
                "algorithm": algorithm, "log.level": "warn"}
        for k, v in args.items():
            sets["algorithm.args." + k] = v
        cmd = [a.flotillad]
        for k, v in sets.items():
            cmd += ["--set", "%s=%s" % (k, v)]
        log = open(os.path.join(a.run, "hil-%s.log" % agent), "w")
        procs.append(subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT))

    def view(port):
        try:
            r = subprocess.run([a.flotctl, "-h", "127.0.0.1", "-p", str(port), "--timeout-ms", "2000", "list",
                                "agent."], capture_output=True, text=True, timeout=5)
            return parse_list(r.stdout)
        except (subprocess.TimeoutExpired, OSError):
            return {}

    def truth_p1():
        if a.self_test:
            return location(view(shell["p1"]), "p1")
        try:
            with open(a.lutra_state) as f:
                last = f.read().splitlines()[-1].split()
            return (float(last[1]), float(last[2]))
        except (OSError, IndexError, ValueError):
            return None

    vm_port = shell["p1"] if a.self_test else a.vm_shell
    samples = []
    out = open(os.path.join(a.run, "hil.samples"), "w", buffering=1)
    out.write("# t_s p1_truth host:p1 vm:vip vm:photographer vm:p2 vm:p3 host:vip host:photographer host:p2"
              " host:p3 slots(host p1,p2,p3) slots(vm p1,p2,p3)\n")
    start = time.monotonic()
    path_m = 0.0
    p1_last = None
    try:
        while time.monotonic() - start < a.duration:
            time.sleep(1.0)
            if any(p.poll() is not None for p in procs):
                break
            host, vm, p1 = view(shell["vip"]), view(vm_port), truth_p1()
            if p1 and p1_last:
                path_m += dist(p1, p1_last)
            p1_last = p1 or p1_last
            s = {"t": time.monotonic() - start, "p1": p1, "host": host, "vm": vm}
            samples.append(s)
            cells = [fmt(s["t"]), str(p1), str(location(host, "p1"))]
            cells += [str(location(vm, x)) for x in ("vip", "photographer", "p2", "p3")]
            cells += [str(location(host, x)) for x in ("vip", "photographer", "p2", "p3")]
            cells += [",".join(str(slot(host, x)) for x in PROTECTORS), ",".join(str(slot(vm, x)) for x in PROTECTORS)]
            out.write(" ".join(c.replace(" ", "") for c in cells) + "\n")
    finally:
        dead = [fleet[i][0] for i, p in enumerate(procs) if p.poll() is not None]
        stop()
    if dead:
        print("hil-gossip 0 host daemon(s) %s exited early (logs: %s/hil-*.log)" % (",".join(dead), a.run))
        print("hil-paparazzi 0 not run: a host daemon exited early")
        return 0

    final = [s for s in samples if s["t"] >= a.duration - a.window]
    # Knowledge both ways: the host's copy of p1's location against the emulated boat, and the VM's copies of
    # the host boats against the host's own view (the vip's daemon's KB), over the judged window.
    host_p1 = [dist(location(s["host"], "p1"), s["p1"]) for s in final
               if location(s["host"], "p1") and s["p1"]]
    vm_host = []
    vm_missing = 0
    for s in final:
        for x in ("vip", "photographer", "p2", "p3"):
            mine, theirs = location(s["vm"], x), location(s["host"], x)
            if mine and theirs:
                vm_host.append(dist(mine, theirs))
            else:
                vm_missing += 1
    m_host, m_vm = median(host_p1), median(vm_host)
    ok = (len(final) >= 5 and len(host_p1) == len(final) and vm_missing == 0 and m_host is not None and
          m_host <= 2.0 and m_vm is not None and m_vm <= 2.0 and path_m >= 5.0)
    print("hil-gossip %d over the last %d samples (1 s apart): host's agent.p1.location vs the emulated boat "
          "median %s m (%d/%d samples had it); VM's vip/photographer/p2/p3 vs the host's median %s m (%d missing); "
          "the emulated boat travelled %s m" %
          (ok, len(final), fmt(m_host), len(host_p1), len(final), fmt(m_vm), vm_missing, fmt(path_m)))

    # The mission: distinct slots, the emulated boat at its slot, the sight line blocked.
    distinct_host = distinct_vm = 0
    to_slot = []
    blocked = in_range = 0
    for s in final:
        hs = [slot(s["host"], x) for x in PROTECTORS]
        vs = [slot(s["vm"], x) for x in PROTECTORS]
        distinct_host += min(hs) >= 0 and len(set(hs)) == 3
        distinct_vm += min(vs) >= 0 and len(set(vs)) == 3
        vip, ph = location(s["host"], "vip"), location(s["host"], "photographer")
        if vip and ph and s["p1"] and hs[0] >= 0:
            to_slot.append(dist(s["p1"], slot_point(vip, ph, hs[0])))
        if vip and ph and dist(vip, ph) <= CAMERA_RANGE_M:
            in_range += 1
            bodies = [s["p1"], location(s["host"], "p2"), location(s["host"], "p3")]
            blocked += any(b and segment_distance(b, ph, vip) <= PROTECT_RADIUS_M for b in bodies)
    m_slot = median(to_slot)
    n = len(final)
    # Slots are BUFFER_M (2 m) apart and move with the circling photographer, so 3 m says the emulated boat keeps
    # with the formation (the line 5 m out from the vip, where the photographer is), not that it sits on its
    # exact slot. One VM sample may miss (its shell answers through TCG and slirp, a request can time out).
    ok = (n >= 5 and distinct_host == n and distinct_vm >= n - 1 and m_slot is not None and m_slot <= 3.0 and
          in_range > 0 and blocked >= 0.8 * in_range)
    last = final[-1] if final else None
    print("hil-paparazzi %d over the last %d s of a %d s mission: slots (p1,p2,p3) distinct in %d/%d host samples, "
          "%d/%d VM samples (last: host %s, VM %s); the emulated boat's median distance to its slot %s m (<= 3); "
          "photographer within %g m of the vip in %d samples, sight line blocked (a protector within %g m) in %d" %
          (ok, int(a.window), int(a.duration), distinct_host, n, distinct_vm, n,
           ",".join(str(slot(last["host"], x)) for x in PROTECTORS) if last else "?",
           ",".join(str(slot(last["vm"], x)) for x in PROTECTORS) if last else "?",
           fmt(m_slot), CAMERA_RANGE_M, in_range, PROTECT_RADIUS_M, blocked))
    return 0


if __name__ == "__main__":
    sys.exit(main())
