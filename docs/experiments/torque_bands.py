#!/usr/bin/env python3
"""RMS of the sent torque's norm, band by band, from a run's log.csv (docs/results.md,
"Recursive estimator"). Analysis only, not part of the build: needs python3-numpy.

    python3 docs/experiments/torque_bands.py runs/A/log.csv runs/B/log.csv

log.csv keeps loop.log_rate_hz rows per second (500 in the shipped session file); bands above
half that rate need a session file with log_rate_hz: 2000 (every tick), or they fold into the
lower ones.
"""
import csv
import sys

import numpy as np

BANDS_HZ = [(0, 1), (1, 5), (5, 10), (10, 20), (20, 50), (50, 100), (100, 300), (300, 1000)]


def sent_torque(path):
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        columns = [header.index(f"tau_sent{j}_nm") for j in range(1, 8)]
        t_column = header.index("t_s")
        data = np.array([[float(r[t_column])] + [float(r[c]) for c in columns] for r in rows])
    if len(data) < 2:
        sys.exit(f"{path}: fewer than two rows")
    return data[:, 0], data[:, 1:]


def band_rms(t, tau):
    dt = float(np.median(np.diff(t)))  # the rows log.csv keeps (loop.log_rate_hz)
    n = len(t)
    spectrum = np.fft.rfft(tau - tau.mean(axis=0), axis=0)
    power = (np.abs(spectrum) ** 2).sum(axis=1) * 2.0 / n**2  # Parseval, summed over joints
    freq = np.fft.rfftfreq(n, dt)
    return [float(np.sqrt(power[(freq >= lo) & (freq < hi)].sum())) for lo, hi in BANDS_HZ]


def main(paths):
    if not paths:
        sys.exit(__doc__)
    print("band (Hz)".ljust(12) + "".join(f"{lo}-{hi}".rjust(9) for lo, hi in BANDS_HZ))
    for path in paths:
        print(path)
        print("  N·m".ljust(12) + "".join(f"{v:9.3f}" for v in band_rms(*sent_torque(path))))


if __name__ == "__main__":
    main(sys.argv[1:])
