#!/usr/bin/python3
"""The analysis of BM_AnalyzeLoopDiscretePid done with NumPy/SciPy, timed in one process.

python-control is not packaged for Debian, so this is the stand-in a control engineer would write
with scipy.signal: the same plant (bench/design_bench.cpp), the exact ZOH with its fractional input
delay (Åström & Wittenmark, Computer-Controlled Systems, sec. 2.3: Φ, Γ0, Γ1 from matrix
exponentials), the discrete PID of eq. 4.10 and one sample of control delay, then
  - k_max: the largest K with every closed-loop pole inside the unit circle (bisection on np.roots,
    relative tolerance 1e-9, as a user without an exact method would find it),
  - gain and phase margins with their crossovers (sign changes on the 2000-point log grid refined by
    brentq, as python-control's stability_margins does), Ms and Mt (grid maxima refined by a
    bounded scalar search),
  - the 2000-point open-loop, S and T responses,
  - the closed-loop step over the same number of samples as dctsync's.
It reads the loop from a dctsync design configuration (design.plant num/den/input_delay_s in s,
design.sample_time_s, design.control_delay_samples, the first of design.controllers) and prints one
JSON object: the results and the median time per analysis, so that a comparison can check the two
implementations agree before it compares their speed.
Usage: scipy_loop_analysis.py DESIGN_CONFIG.json REPETITIONS STEP_SAMPLES
"""

import json
import sys
import time
import warnings

import numpy as np
from scipy import linalg, optimize, signal

GRID_POINTS = 2000
# ss2tf leaves round-off (≈1e-17) where the delay registers make leading numerator terms vanish.
warnings.filterwarnings("ignore", category=signal.BadCoefficients)


def zoh_with_delay(num, den, tau, t):
    """Returns (num_z, den_z), descending powers of z, of the ZOH equivalent of num/den·e^{-s·tau}."""
    a, b, c, d = signal.tf2ss(num, den)
    n = a.shape[0]

    def phi_gamma(h):  # e^{Ah} and ∫_0^h e^{As} ds B from one matrix exponential
        m = np.zeros((n + 1, n + 1))
        m[:n, :n], m[:n, n:] = a * h, b * h
        e = linalg.expm(m)
        return e[:n, :n], e[:n, n:]

    phi, gamma = phi_gamma(t)
    whole = int(np.ceil(tau / t - 1e-12))  # tau = (whole − 1)·t + tau_frac with 0 < tau_frac <= t
    if whole == 0:
        num_z, den_z = signal.ss2tf(phi, gamma, c, d)
        return np.trim_zeros(num_z[0], "f"), den_z
    tau_frac = tau - (whole - 1) * t
    phi_rest, gamma0 = phi_gamma(t - tau_frac)  # u[k−whole+1] acts over the last t − tau_frac
    gamma1 = phi_rest @ phi_gamma(tau_frac)[1]  # u[k−whole] acts over the first tau_frac
    # x[k+1] = Φ x + Γ1 u[k−whole] + Γ0 u[k−whole+1], with the registers r_i = u[k−i], i = 1…whole.
    size = n + whole
    ad, bd = np.zeros((size, size)), np.zeros((size, 1))
    ad[:n, :n] = phi
    ad[:n, size - 1:] = gamma1
    if whole == 1:
        bd[:n] = gamma0
    else:
        ad[:n, size - 2:size - 1] = gamma0
    bd[n] = 1.0
    for i in range(1, whole):
        ad[n + i, n + i - 1] = 1.0
    num_z, den_z = signal.ss2tf(ad, bd, np.hstack([c, np.zeros((1, whole))]), d)
    return np.trim_zeros(num_z[0], "f"), den_z


def discrete_pid(k, ki, kd, t):
    return (np.array([k * (t + ki * t * t + kd), -k * (t + 2 * kd), k * kd]), np.array([t, -t, 0.0]))


def analyze(loop_spec, step_samples):
    num_p, den_p, tau, T, control_delay, pid = loop_spec
    out = {}
    num_pz, den_pz = zoh_with_delay(num_p, den_p, tau, T)
    num_c, den_c = discrete_pid(*pid, T)
    shape_num = np.polymul(discrete_pid(1.0, pid[1], pid[2], T)[0], num_pz)
    den_l = np.polymul(np.polymul(den_c, den_pz), [1.0] + [0.0] * control_delay)
    num_l = np.polymul(num_c, num_pz)

    # k_max by bisection on the closed-loop poles of den_l + k·shape_num.
    def stable(k):
        return np.max(np.abs(np.roots(np.polyadd(den_l, k * shape_num)))) < 1.0
    lo, hi = 0.0, 1.0
    while stable(hi):
        lo, hi = hi, 2.0 * hi
    while hi - lo > 1e-9 * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    out["k_max"] = lo

    def loop(w):
        z = np.exp(1j * np.asarray(w) * T)
        return np.polyval(num_l, z) / np.polyval(den_l, z)

    w = np.logspace(np.log10(1e-4 / T), np.log10(np.pi / T), GRID_POINTS)
    lw = loop(w)
    mag = np.abs(lw)
    gain_x = [optimize.brentq(lambda x: abs(loop(x)) - 1.0, w[i], w[i + 1])
              for i in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]]
    phase_x = [optimize.brentq(lambda x: loop(x).imag, w[i], w[i + 1])
               for i in np.nonzero(np.diff(np.sign(lw.imag)))[0] if lw.real[i] < 0.0]
    pm = [(x, 180.0 + np.degrees(np.angle(loop(x)))) for x in gain_x]
    gm = [(x, -20.0 * np.log10(abs(loop(x)))) for x in phase_x]
    out["phase_margin_deg"] = min((abs(p) for _, p in pm), default=None)
    out["gain_crossover_rad_per_s"] = min(pm, key=lambda q: abs(q[1]))[0] if pm else None
    out["gain_margin_dB"] = min(gm, key=lambda q: abs(q[1]))[1] if gm else None
    out["phase_crossover_rad_per_s"] = min(gm, key=lambda q: abs(q[1]))[0] if gm else None

    s = 1.0 / (1.0 + lw)
    tt = lw / (1.0 + lw)
    for name, resp, f in (("ms", s, lambda x: -abs(1.0 / (1.0 + loop(x)))),
                          ("mt", tt, lambda x: -abs(loop(x) / (1.0 + loop(x))))):
        i = int(np.argmax(np.abs(resp)))
        r = optimize.minimize_scalar(f, bounds=(w[max(i - 1, 0)], w[min(i + 1, len(w) - 1)]), method="bounded",
                                     options={"xatol": 1e-10})
        out[name] = -r.fun
    out["response_points"] = int(len(w) + len(s) + len(tt))

    # Closed-loop step T(z) over the same number of samples as dctsync's.
    _, y = signal.dstep((num_l, np.polyadd(den_l, num_l), T), n=step_samples)
    out["step_final"] = float(np.squeeze(y)[-1])
    return out


def read_loop(path):
    """Returns (num, den, delay_s, T, control_delay_samples, (K, Ki, Kd)) of a design configuration."""
    design = json.load(open(path))["design"]
    plant, c = design["plant"], design["controllers"][0]
    return (np.array(plant["num"], float), np.array(plant["den"], float), plant.get("input_delay_s", 0.0),
            design["sample_time_s"], int(design.get("control_delay_samples", 1)),
            (c["K"], c.get("Ki_per_s", 0.0), c.get("Kd_s", 0.0)))


def main():
    loop_spec = read_loop(sys.argv[1])
    repetitions, step_samples = int(sys.argv[2]), int(sys.argv[3])
    times = []
    result = None
    for _ in range(repetitions):
        t0 = time.perf_counter()
        result = analyze(loop_spec, step_samples)
        times.append(time.perf_counter() - t0)
    result["median_s"] = float(np.median(times))
    result["repetitions"] = repetitions
    print(json.dumps(result))


if __name__ == "__main__":
    main()
