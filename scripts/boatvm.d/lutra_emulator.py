#!/usr/bin/env python3
"""The Platypus Lutra e-board for scripts/boatvm, on the host side of a qemu chardev (a TCP socket that qemu
serves; the VM sees it as /dev/hvc0). Speaks docs/HARDWARE.md's protocol: reads the daemon's
{"m0":{"v":t},"s0":{"p":r}} lines, moves a simple boat with them (surge speed follows thrust * 2 m/s with a 1 s
time constant, yaw rate = rudder * 1 rad/s, positive = counter-clockwise: the platypus.* defaults), and sends
$GPRMC fixes (valid checksum), an imu heading and a battery report at 10 Hz, like the real board.
Usage: lutra_emulator.py PORT LAT0 LON0 STATE_FILE [X0 Y0]   (runs until killed; STATE_FILE gets one line a
second: "t_s x_m y_m heading_rad speed_mps thrust rudder commands" in the frame anchored at LAT0,LON0; the boat
starts at X0,Y0 m east and north of it, default 0,0)."""
import math
import re
import socket
import sys
import time

EARTH_M = 6371008.8


def nmea(body):
    checksum = 0
    for ch in body.encode():
        checksum ^= ch
    return "$%s*%02X" % (body, checksum)


def coordinate(deg, width):
    a = abs(deg)
    whole = int(a)
    return "%0*d%010.7f" % (width, whole, (a - whole) * 60.0)


def main():
    port, lat0, lon0, state_path = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    sock = None
    for _ in range(600):
        try:
            sock = socket.create_connection(("127.0.0.1", port), timeout=2)
            break
        except OSError:
            time.sleep(0.5)
    if sock is None:
        sys.exit("lutra_emulator: no chardev socket on 127.0.0.1:%d" % port)
    sock.setblocking(False)
    thrust = rudder = 0.0
    x = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0
    y = float(sys.argv[6]) if len(sys.argv) > 6 else 0.0
    heading = speed = 0.0
    commands = 0
    pending = b""
    start = time.monotonic()
    last = start
    next_state = start
    number = re.compile(r'"(m0|s0)":\{"(v|p)":(-?[0-9.eE+-]+)\}')
    state = open(state_path, "w", buffering=1)
    while True:
        time.sleep(0.1)
        now = time.monotonic()
        dt, last = now - last, now
        try:
            while True:
                chunk = sock.recv(4096)
                if not chunk:
                    sys.exit("lutra_emulator: qemu closed the chardev")
                pending += chunk
        except BlockingIOError:
            pass
        while b"\n" in pending:
            line, pending = pending.split(b"\n", 1)
            for name, _field, value in number.findall(line.decode(errors="replace")):
                v = max(-1.0, min(1.0, float(value)))
                if name == "m0":
                    thrust = v
                else:
                    rudder = v
                commands += 1
        speed += (thrust * 2.0 - speed) * min(1.0, dt / 1.0)
        heading += rudder * 1.0 * dt
        x += speed * math.cos(heading) * dt
        y += speed * math.sin(heading) * dt
        lat = lat0 + math.degrees(y / EARTH_M)
        lon = lon0 + math.degrees(x / (EARTH_M * math.cos(math.radians(lat0))))
        t = int((now - start) * 10)
        course = (90.0 - math.degrees(heading)) % 360.0
        rmc = "GPRMC,12%02d%02d.%d,A,%s,%s,%s,%s,%.3f,%.1f,010124,,,A" % (
            (t // 600) % 60, (t // 10) % 60, t % 10, coordinate(lat, 2), "N" if lat >= 0 else "S",
            coordinate(lon, 3), "E" if lon >= 0 else "W", abs(speed) / 0.514444, course)
        out = '{"s1":{"type":"gps","data":"%s"}}\n{"s2":{"type":"imu","data":"%.2f"}}\n' % (nmea(rmc), course)
        if t % 10 == 0:
            out += '{"s3":{"type":"battery","data":"15.6 0.0 0"}}\n'
        try:
            sock.send(out.encode())
        except BlockingIOError:
            pass  # nobody reads the port yet (the VM's side is not open): drop, as a real board's USB would
        if now >= next_state:
            state.write("%.1f %.3f %.3f %.4f %.3f %.3f %.3f %d\n" % (now - start, x, y, heading, speed, thrust,
                                                                    rudder, commands))
            next_state = now + 1.0


if __name__ == "__main__":
    main()
