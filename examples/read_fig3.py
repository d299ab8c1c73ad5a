#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Re-plot Fig. 3 (right column: h/c and p/E0 against angle, for HS, SH, SS) from data/fig3.h5.

    python3 examples/read_fig3.py [data/fig3.h5] [out.png]

Needs python3-h5py and python3-matplotlib (Debian). Reads only the data: it never re-solves.
Scalars may be stored as group attributes or scalar datasets, as 1-element arrays or true scalars;
arrays are read by name. Units: theta [rad], h and c [m], p and E0 [Pa].
"""
import sys

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def scalar(group, name):
    """A number stored as an attribute or a dataset, scalar or 1-element array."""
    if name in group.attrs:
        x = group.attrs[name]
    elif name in group:
        x = group[name][()]
    else:
        raise KeyError(f"no scalar {name!r} in {group.name}")
    if isinstance(x, bytes):
        return x.decode()
    if isinstance(x, str):
        return x
    return np.asarray(x).reshape(-1)[0].item()


def array(group, name):
    return np.asarray(group[name][()], dtype=float).reshape(-1)


def main(argv):
    src = argv[1] if len(argv) > 1 else "data/fig3.h5"
    out = argv[2] if len(argv) > 2 else "build/read_fig3.png"
    with h5py.File(src, "r") as f:
        E0 = scalar(f["/"], "E0")
        fig, axes = plt.subplots(3, 1, figsize=(6.4, 8), sharex=True)
        for ax, case in zip(axes, ("HS", "SH", "SS")):
            g = f[case]
            c = scalar(g, "c")
            th = np.degrees(array(g, "theta"))
            ax.plot(th, array(g, "h") / c, color="#0072B2", lw=2)
            ax.set_ylabel("h/c", color="#0072B2")
            ax.set_ylim(0, 1.2)
            ax2 = ax.twinx()
            ax2.plot(th, array(g, "p") / E0, color="#D55E00", lw=2)
            ax2.set_ylabel("p/E$_0$", color="#D55E00")
            ax2.set_ylim(0, 0.004)
            ax.set_title(f"{case}: eps = {scalar(g, 'eps'):.3f}, attitude = "
                         f"{np.degrees(scalar(g, 'attitude')):.1f} deg, N = {int(scalar(g, 'N'))}")
        axes[-1].set_xlim(180, 360)
        axes[-1].set_xlabel("theta [deg]")
        fig.suptitle(f"Fig. 3 from {src}")
        fig.tight_layout()
        fig.savefig(out, dpi=100)
    print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
