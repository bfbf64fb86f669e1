"""Writes a test mesh (tools/localremesh_tools/meshes.py) as a .vtu file: the
gmsh unit cube under one of the paper's deformations (§3.2), or the sphere in a
duct, moved.

    pvpython Examples/meshes.py --size 0.1 --deform shear -o sheared.vtu
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
from localremesh_tools import meshes  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=float, default=0.1, help="target edge length")
    parser.add_argument("--deform", default="none",
                        choices=["none", "stretch", "compress", "shear", "sphere"],
                        help="a deformation of the unit cube, or 'sphere': the sphere in a duct, moved")
    parser.add_argument("--shift", type=float, default=0.25, help="sphere motion (with --deform sphere)")
    parser.add_argument("-o", "--output", required=True, help=".vtu file to write")
    args = parser.parse_args()
    folder = os.path.dirname(os.path.abspath(args.output))
    if args.deform == "sphere":
        points, tets = meshes.sphere_in_duct(args.size, args.shift, folder)
    else:
        points, tets = meshes.cube_mesh(args.size, args.deform, folder)
    meshes.write_vtu(meshes.to_unstructured_grid(points, tets), args.output)
    print("%s: %d nodes, %d tets" % (args.output, len(points), len(tets)))


if __name__ == "__main__":
    main()
