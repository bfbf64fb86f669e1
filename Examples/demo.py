"""The demo (`make demo`): the paper's Fig. 11 case at a small size. A sphere
translates 2.4 diameters along a square duct in 8 steps; every step the mesh is
moved by Pseudo-Elastic Deform and repaired by Local Remesh, each step checked
by Check Mesh Invariants; beside it the same motion without remeshing and a
global gmsh remesh with the sphere at the same place. Writes to --output:
report.txt (per step: counts per type, min dihedral / EAS, nodes moved /
created / deleted, node count against the start, seconds of deform / remesh /
gmsh), quality.png, fig11_a/b/c.png (the paper's three panels) and the time
series remesh.pvd / noremesh.pvd (open in ParaView: coloured by DegenerateType).

    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython Examples/demo.py \\
        --plugin build/lib/paraview-5.11/plugins/LocalRemesh/LocalRemesh.so --output build/demo

The same loop at any size: Examples/sphere_duct.py (e.g. --size 0.165, ~20k tets).
The stages one by one on the bundled sheared cube: Examples/stages_demo.py.
"""
import argparse
import time

import sphere_duct  # (beside this file)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--plugin", required=True, help="path of LocalRemesh.so")
    parser.add_argument("--output", default="demo", help="folder for the report, pictures and series")
    parser.add_argument("--size", type=float, default=0.3, help="gmsh edge length (0.3: ~3,400 tets)")
    parser.add_argument("--steps", type=int, default=8)
    parser.add_argument("--travel", type=float, default=2.4, help="sphere travel in diameters")
    args = parser.parse_args()
    start = time.perf_counter()
    loop_args = sphere_duct.parser().parse_args(
        ["--plugin", args.plugin, "--output", args.output, "--size", repr(args.size),
         "--steps", str(args.steps), "--travel", repr(args.travel), "--check"])
    sphere_duct.run(loop_args)
    print("demo done in %.1f s" % (time.perf_counter() - start))


if __name__ == "__main__":
    main()
