#!/usr/bin/env python3
"""Writes a synthetic CARMEN log of one drive round a wide rectangular corridor loop.

The map-memory benchmark of issue 12 (peak RSS of `pfslam run LOG --engine dr,pf`) needs a
run whose bounding box is much larger than the area the laser sees, as on a campus log
whose loop spans several hundred metres; the simulator's big-loop scenario is long but
narrow (~200 m x 60 m). Here: a corridor 3 m wide round a WIDTH x HEIGHT metre rectangle
(default 600 m x 400 m), ribs 0.3 m deep on alternating walls every 4 m (so the corridor
is not featureless), driven once round at 1 m/s; FLASER 180 x 1 deg at 4 Hz (max range
80 m, 0 = no return), ranges with 1 cm noise; odometry with 1 % scale error and a heading
drift, so dead reckoning leaves the loop. No relations are written (memory and speed only).

Usage: bench/wide_loop_log.py OUT.clf [--width M] [--height M] [--seed S]
"""
import argparse
import bisect
import math
import random

CORRIDOR = 3.0  # m
RIB_SPACING = 4.0  # m
RIB_DEPTH = 0.3  # m
SPEED = 1.0  # m/s
SCAN_RATE = 4.0  # Hz
MAX_RANGE = 80.0  # m
BEAMS = 180


def segments(width, height):
    """Axis-aligned wall segments (x0, y0, x1, y1) of the corridor loop and its ribs."""
    outer = [(0, 0, width, 0), (width, 0, width, height), (width, height, 0, height),
             (0, height, 0, 0)]
    c = CORRIDOR
    inner = [(c, c, width - c, c), (width - c, c, width - c, height - c),
             (width - c, height - c, c, height - c), (c, height - c, c, c)]
    ribs = []
    for x0, y0, x1, y1 in outer:
        length = math.hypot(x1 - x0, y1 - y0)
        ux, uy = (x1 - x0) / length, (y1 - y0) / length
        nx, ny = -uy, ux  # into the loop
        s, k = 2 * c, 0
        while s < length - 2 * c:
            bx, by = x0 + ux * s, y0 + uy * s
            if k % 2 == 0:  # on the outer wall, pointing in
                ribs.append((bx, by, bx + nx * RIB_DEPTH, by + ny * RIB_DEPTH))
            else:  # on the inner wall, pointing out
                ix, iy = bx + nx * c, by + ny * c
                ribs.append((ix, iy, ix - nx * RIB_DEPTH, iy - ny * RIB_DEPTH))
            s, k = s + RIB_SPACING, k + 1
    return outer + inner + ribs


class Walls:
    """The segments sorted by their constant coordinate, for ray casting by bisection."""

    def __init__(self, segs):
        def norm(v, lo, hi):
            return (v, min(lo, hi), max(lo, hi))
        self.vertical = sorted(norm(x0, y0, y1) for x0, y0, x1, y1 in segs if x0 == x1)
        self.horizontal = sorted(norm(y0, x0, x1) for x0, y0, x1, y1 in segs if y0 == y1)
        self.vx = [v[0] for v in self.vertical]
        self.hy = [h[0] for h in self.horizontal]

    @staticmethod
    def nearest(lines, keys, p, q, d, e, best):
        """Distance along a ray p + t·d (q + t·e across) to the first of `lines` (at
        constant p, spanning [lo, hi] in q) closer than best."""
        if abs(d) < 1e-12:
            return best
        i = bisect.bisect_right(keys, p) if d > 0 else bisect.bisect_left(keys, p) - 1
        step = 1 if d > 0 else -1
        while 0 <= i < len(lines):
            v, lo, hi = lines[i]
            t = (v - p) / d
            if t >= best:
                break
            if t > 0 and lo <= q + t * e <= hi:
                return t
            i += step
        return best

    def cast(self, x, y, a):
        dx, dy = math.cos(a), math.sin(a)
        best = self.nearest(self.vertical, self.vx, x, y, dx, dy, MAX_RANGE)
        return self.nearest(self.horizontal, self.hy, y, x, dy, dx, best)


def cast(walls, x, y, theta, rng):
    """Ranges of BEAMS beams from -90 deg to +89 deg (0 where nothing within MAX_RANGE)."""
    out = []
    for i in range(BEAMS):
        r = walls.cast(x, y, theta + math.radians(i - 90.0))
        out.append(max(0.0, r + rng.gauss(0.0, 0.01)) if r < MAX_RANGE else 0.0)
    return out


def path(width, height):
    """True poses (x, y, theta) along the corridor's centre line, once round, 1/SCAN_RATE s apart."""
    h = CORRIDOR / 2
    corners = [(h, h), (width - h, h), (width - h, height - h), (h, height - h), (h, h)]
    step = SPEED / SCAN_RATE
    for (ax, ay), (bx, by) in zip(corners, corners[1:]):
        length = math.hypot(bx - ax, by - ay)
        theta = math.atan2(by - ay, bx - ax)
        s = 0.0
        while s < length:
            yield ax + (bx - ax) * s / length, ay + (by - ay) * s / length, theta
            s += step


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--width", type=float, default=600.0)
    p.add_argument("--height", type=float, default=400.0)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    rng = random.Random(a.seed)
    walls = Walls(segments(a.width, a.height))
    scale, drift = 1.01, 2e-4  # odometry: scale error, heading drift rad per metre
    with open(a.out, "w") as f:
        f.write(f"# wide-loop {a.width:g} x {a.height:g} m, seed {a.seed}: bench/wide_loop_log.py\n")
        f.write("PARAM robot_frontlaser_offset 0\n")
        f.write(f"PARAM robot_front_laser_max {MAX_RANGE:g}\n")
        prev = None
        ox = oy = oth = 0.0
        t = 1000.0
        for x, y, th in path(a.width, a.height):
            if prev is not None:  # odometry increment in the previous body frame, with errors
                px, py, pth = prev
                c, s = math.cos(pth), math.sin(pth)
                fwd = c * (x - px) + s * (y - py)
                side = -s * (x - px) + c * (y - py)
                dth = math.atan2(math.sin(th - pth), math.cos(th - pth))
                fwd *= scale * (1 + rng.gauss(0, 0.005))
                dth += drift * abs(fwd) + rng.gauss(0, 0.001)
                ox += math.cos(oth) * fwd - math.sin(oth) * side
                oy += math.sin(oth) * fwd + math.cos(oth) * side
                oth = math.atan2(math.sin(oth + dth), math.cos(oth + dth))
            prev = (x, y, th)
            ranges = " ".join(f"{r:.2f}" for r in cast(walls, x, y, th, rng))
            pose = f"{ox:.4f} {oy:.4f} {oth:.5f}"
            f.write(f"ODOM {pose} 0 0 0 {t:.6f} wide-loop {t:.6f}\n")
            f.write(f"FLASER {BEAMS} {ranges} {pose} {pose} {t + 0.001:.6f} wide-loop {t + 0.001:.6f}\n")
            t += 1.0 / SCAN_RATE


if __name__ == "__main__":
    main()
