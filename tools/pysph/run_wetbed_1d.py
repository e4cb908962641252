"""Run PySPH's installed 1D wet-bed dam break example and save its final fluid particles.

Driver for tools/compare_pysph.py. It imports the example that Debian's python3-pysph ships,
pysph/examples/shallow_water/rectangular_dambreak_wetbed_1d.py, builds its Application, runs it with the
command-line options given after "--" (the example's own options: --hdx, --dx1, --dx2, --dw01, --dw02, --l1,
--l2, and PySPH's: --tf, -d, --no-openmp, ...), and writes the fluid particles at the final time to an .npz
file. The example is not changed; running it this way only skips its post_process(), which plots with
matplotlib (not needed here, and not a dependency of python3-pysph).

    /usr/bin/python3 tools/pysph/run_wetbed_1d.py --result final.npz -- --dw02 1.0 --dx1 0.1375 ...

The .npz holds: x (m), depth (m, PySPH's dw), velocity (m/s, u), time (s, the solver's final time),
steps (solver steps taken), solve_seconds (wall time of the time loop alone, Application.solve),
setup_seconds (option parsing, particle creation and loading or compiling the generated Cython code).
"""
import argparse
import sys
import time

import numpy

from pysph.examples.shallow_water import rectangular_dambreak_wetbed_1d as wetbed_example


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--result", required=True, help="the .npz file to write the final particles to")
    parser.add_argument("example_args", nargs=argparse.REMAINDER,
                        help="options for the PySPH example, after --")
    options = parser.parse_args()
    example_args = options.example_args
    if example_args and example_args[0] == "--":
        example_args = example_args[1:]

    app = wetbed_example.RectangularDamBreak(fname="wetbed_1d")
    setup_start = time.perf_counter()
    app.setup(example_args)
    setup_seconds = time.perf_counter() - setup_start
    solve_start = time.perf_counter()
    app.solve()
    solve_seconds = time.perf_counter() - solve_start

    fluid = next(array for array in app.particles if array.name == "fluid")
    numpy.savez(
        options.result,
        x=numpy.asarray(fluid.x, dtype=float),
        depth=numpy.asarray(fluid.dw, dtype=float),
        velocity=numpy.asarray(fluid.u, dtype=float),
        time=float(app.solver.t),
        steps=int(app.solver.count),
        solve_seconds=solve_seconds,
        setup_seconds=setup_seconds,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
