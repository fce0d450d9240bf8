"""Shows a CoFlume run's particle snapshots in ParaView as a user wants to see them: the fluid only
(role 0), each particle a Point Gaussian disc of diameter sqrt(m/rho) (d0 at rest density), coloured by pressure over the fluid's
range at that time, in a 2D view (x to the right, z up), at a chosen time.

Run with ParaView's Python (Debian: packages paraview and python3-paraview):

    pvbatch scripts/paraview_view.py RUN_DIR [--time T] [--array pressure] [--png OUT.png] [--state OUT.pvsm]

--png writes a picture (pvbatch renders off screen only on a display: under `xvfb-run -a` on a machine
without one); --state writes a ParaView state file that `paraview --state=OUT.pvsm` opens in the
GUI with the same pipeline. Without either, the picture goes to RUN_DIR/view.png. The time defaults
to the last snapshot. Prints the reader's points, cells and times and the colour range, one line each.
"""
import argparse
import os
import sys

from paraview import simple


def particle_side_m(source, time):
    """The side of a fluid particle's square, sqrt(m / rho) (m per m of width), from the mean mass and
    density of the particles shown: d0 for a fluid at rest density."""
    source.UpdatePipeline(time)
    data = source.GetPointDataInformation()
    mass = data.GetArray("mass").GetRange(0)
    rho = data.GetArray("density").GetRange(0)
    return (0.5 * (mass[0] + mass[1]) / (0.5 * (rho[0] + rho[1]))) ** 0.5


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--time", type=float, default=None, help="simulated time [s] (default: the last snapshot)")
    ap.add_argument("--array", default="pressure", help="point array to colour by (pressure, density, velocity, ...)")
    ap.add_argument("--png", default=None)
    ap.add_argument("--state", default=None)
    ap.add_argument("--size", default="1200x600", help="picture size WIDTHxHEIGHT in pixels")
    args = ap.parse_args()

    xdmf = os.path.join(args.run_dir, "snapshots", "particles.xdmf")
    if not os.path.isfile(xdmf):
        sys.exit(f"paraview_view: {xdmf} not found (the run wrote no snapshots: output.snapshot_interval_s)")
    reader = simple.OpenDataFile(xdmf)   # Xdmf3ReaderS, ParaView's default for .xdmf
    times = reader.TimestepValues   # a number for one snapshot, a sequence for several
    times = [times] if isinstance(times, (int, float)) else list(times)
    time = times[-1] if args.time is None else min(times, key=lambda t: abs(t - args.time))
    reader.UpdatePipeline(time)
    info = reader.GetDataInformation()
    print(f"reader {type(reader).__name__}: times {times[0]:g}..{times[-1]:g} s ({len(times)}); at t = {time:g} s "
          f"{info.GetNumberOfPoints()} points, {info.GetNumberOfCells()} cells")

    fluid = simple.Threshold(Input=reader, Scalars=["POINTS", "role"])
    fluid.LowerThreshold = 0
    fluid.UpperThreshold = 0
    view = simple.CreateView("RenderView")
    width, height = (int(v) for v in args.size.split("x"))
    view.ViewSize = [width, height]
    view.ViewTime = time
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    shown = simple.Show(fluid, view)
    shown.SetRepresentationType("Point Gaussian")
    shown.GaussianRadius = 0.5 * particle_side_m(fluid, time)
    shown.ShaderPreset = "Plain circle"
    simple.ColorBy(shown, ("POINTS", args.array))
    fluid.UpdatePipeline(time)
    data_range = fluid.GetPointDataInformation().GetArray(args.array).GetRange(0)
    lut = simple.GetColorTransferFunction(args.array)
    lut.RescaleTransferFunction(data_range[0], data_range[1])
    shown.SetScalarBarVisibility(view, True)
    print(f"fluid at t = {time:g} s: {fluid.GetDataInformation().GetNumberOfPoints()} particles, "
          f"{args.array} {data_range[0]:g}..{data_range[1]:g}")
    simple.Render(view)
    view.ResetCamera(True)   # to the fluid at this time, closely
    simple.Render(view)
    if args.state:
        simple.SaveState(args.state)
    png = args.png or (None if args.state else os.path.join(args.run_dir, "view.png"))
    if png:
        simple.SaveScreenshot(png, view, ImageResolution=[width, height])
        print(f"picture: {png}")


if __name__ == "__main__":
    main()
