"""Reading bpmcal results in Python: run.h5 with h5py and pandas (docs/python.md).

Usage: python3 recipes.py SIMULATE_RUN COMPRESS_RUN DISCHARGE_RUN OUT_DIR
(each *_RUN a run folder with its run.h5; the plot goes to OUT_DIR/force_time.png).
Every dataset in run.h5 carries its SI unit in the attribute "units"; layout: docs/output.md.
"""
import sys
from pathlib import Path

import h5py
import pandas as pd


def label(name, dataset):
    """A column name with the dataset's unit: "force [N]"; plain for dimensionless ("1")."""
    units = dataset.attrs["units"]
    return name if units == "1" else f"{name} [{units}]"


def describe(run_h5):
    """Recipe 1: open run.h5, say what wrote it, list every dataset with shape and unit."""
    with h5py.File(run_h5, "r") as f:
        print(f"{run_h5}: {f.attrs['command']}, bpmcal {f.attrs['version']},"
              f" dt = {f.attrs['dt']} s, {f.attrs['frame_count']} frames")
        rows = []
        f.visititems(lambda name, obj: rows.append((name, obj.shape, obj.attrs["units"]))
                     if isinstance(obj, h5py.Dataset) else None)
        for name, shape, units in rows[:5]:
            print(f"  /{name} {shape} [{units}]")
        return rows


def positions(run_h5, frame):
    """Recipe 2: the spheres of frame N as a DataFrame, columns named with their units."""
    with h5py.File(run_h5, "r") as f:
        g = f[f"frames/{frame:06d}"]
        pos = g["position"]
        df = pd.DataFrame(pos[:], columns=[label(c, pos) for c in "xyz"])
        df.insert(0, "id", g["id"][:])
        df[label("radius", g["radius"])] = g["radius"][:]
        return g.attrs["time"], df


def compression_curve(run_h5):
    """Recipe 3: the force-time curve of a compression (/timeseries) as a DataFrame."""
    with h5py.File(run_h5, "r") as f:
        ts = f["timeseries"]
        curve = pd.DataFrame({label(k, ts[k]): ts[k][:] for k in ts})
        peak = f["compression/peak_force"]
        return curve, float(peak[()]), peak.attrs["units"]


def plot_force_time(curve, png):
    """Recipe 3, continued: force vs time to a PNG (matplotlib without a display)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ax = curve.plot(x="time [s]", y="force [N]", legend=False)
    ax.set_ylabel("force [N]")
    plt.savefig(png, dpi=100)
    plt.close()


def discharge_metrics(run_h5):
    """Recipe 4: a discharge's metrics (as in metrics.json) and its time series."""
    with h5py.File(run_h5, "r") as f:
        metrics = {}
        f["discharge/metrics"].visititems(
            lambda name, obj: metrics.__setitem__(name, (obj[()], obj.attrs["units"]))
            if isinstance(obj, h5py.Dataset) else None)
        s = f["discharge/samples"]
        samples = pd.DataFrame({label(k, s[k]): s[k][:] for k in s})
        z = f["discharge/zones"]
        zones = pd.DataFrame({label(k, z[k]): z[k][:] for k in z})
        return metrics, samples, zones


def main(simulate_run, compress_run, discharge_run, out_dir):
    for run in (simulate_run, compress_run, discharge_run):
        rows = describe(Path(run) / "run.h5")
        assert all(units for _, _, units in rows), "a dataset without units"

    t, spheres = positions(Path(simulate_run) / "run.h5", 3)
    print(f"frame 3 at t = {t} s:\n{spheres}")
    assert list(spheres.columns) == ["id", "x [m]", "y [m]", "z [m]", "radius [m]"]

    curve, peak, unit = compression_curve(Path(compress_run) / "run.h5")
    print(f"compression: {len(curve)} samples, peak {peak} {unit}")
    assert list(curve.columns) == ["displacement [m]", "force [N]", "time [s]"]
    assert curve["force [N]"].max() == peak
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    plot_force_time(curve, Path(out_dir) / "force_time.png")

    metrics, samples, zones = discharge_metrics(Path(discharge_run) / "run.h5")
    value, unit = metrics["discharged_mass_kg"]
    print(f"discharge: landed {value} {unit}; CV {metrics['cv_percent'][0]} %")
    print(samples.tail(3))
    print(zones)
    assert unit == "kg" and "mass_flow [kg/s]" in samples.columns


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
