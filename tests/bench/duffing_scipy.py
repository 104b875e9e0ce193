#!/usr/bin/env python3
"""Peer of BM_DuffingScipyPeer (bench_dynamics.cpp): the stepped sine of SPEC §1.2 with scipy's
solve_ivp DOP853 on the base-excited Duffing isolator of test_dynamics.cpp.

    z'' + 2ζωn z' + ωn² z + k3 z³ = Y ω² sin ωt,  ωn = 2π, k3 = 150 ωn², ζ = 0.02, Y = 2 mm

120 frequencies log-spaced 0.6 … 1.8 Hz, swept up and then down (one thread: scipy holds the
GIL), carrying the absolute state (x, x') from one frequency to the next; at each frequency
whole periods with 64 samples each until the fundamental of x = z + y changes by less than
1e-6 relative between consecutive periods twice (at least 3 periods, at most 4000); rtol 1e-8,
atol 1e-12·Y. No bisection of the jumps (isolab's figure includes it: the ratio is conservative).

Run: python3 tests/bench/duffing_scipy.py   (prints the wall time and the jumps it saw)
"""
import math
import time

import numpy as np
from scipy.integrate import solve_ivp

WN = 2 * math.pi
K1 = WN * WN
K3 = 150 * K1
ZETA = 0.02
C = 2 * ZETA * WN
Y = 0.002
N = 64
STEADY_TOL = 1e-6
MIN_PERIODS, CALM_NEEDED, MAX_PERIODS = 3, 2, 4000


def solve(f, carried):
    w = 2 * math.pi * f
    P = 1.0 / f
    s = np.array([carried[0], carried[1] - Y * w])  # relative z' = x' − Yω
    drive = Y * w * w

    def rhs(t, u):
        z, v = u
        return [v, drive * math.sin(w * t) - C * v - K1 * z - K3 * z * z * z]

    ph = 2 * math.pi * np.arange(N) / N
    cs, sn = np.cos(ph), np.sin(ph)
    prev, calm, first = -1.0, 0, P / 50
    for k in range(MAX_PERIODS):
        t = P * (k + np.arange(N + 1) / N)
        sol = solve_ivp(rhs, (t[0], t[-1]), s, method="DOP853", t_eval=t, rtol=1e-8,
                        atol=1e-12 * Y, first_step=first)
        z = sol.y[0]
        s = sol.y[:, -1]
        if len(sol.t) > 1:
            first = min(P, float(np.min(np.diff(sol.t))))
        x = z[:N] + Y * sn
        amp = 2.0 / N * math.hypot(float(x @ cs), float(x @ sn))
        calm = calm + 1 if k > 0 and abs(amp - prev) <= STEADY_TOL * amp + 1e-12 * Y else 0
        prev = amp
        if k + 1 >= MIN_PERIODS and calm >= CALM_NEEDED:
            break
    return amp / Y, (s[0], s[1] + Y * w)


def sweep(freqs):
    w0 = 2 * math.pi * freqs[0]
    Z = Y * w0 * w0 / complex(K1 - w0 * w0, C * w0)
    state = (Z.imag, w0 * Z.real + Y * w0)
    out = []
    for f in freqs:
        T, state = solve(f, state)
        out.append(T)
    return out


def jumps(freqs, T):
    d = [abs(math.log(T[i + 1] / T[i])) for i in range(len(T) - 1)]
    i = max(range(len(d)), key=d.__getitem__)
    return freqs[i], freqs[i + 1]


def main():
    f = list(np.geomspace(0.6, 1.8, 120))
    t0, c0 = time.perf_counter(), time.process_time()
    up = sweep(f)
    down = sweep(f[::-1])
    secs, cpu = time.perf_counter() - t0, time.process_time() - c0
    print(f"scipy solve_ivp DOP853 stepped sine, 120 frequencies up + down: {secs:.2f} s wall, "
          f"{cpu:.2f} s CPU")
    print("up-sweep jump between %.4f and %.4f Hz" % jumps(f, up))
    print("down-sweep jump between %.4f and %.4f Hz" % jumps(f[::-1], down))


if __name__ == "__main__":
    main()
