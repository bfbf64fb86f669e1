"""A solver's loop in its own process through the Python package (no ParaView):
meshio in, a Deform and a Local Remesh step per time step, meshio out. The mesh
is the sphere in the duct (Examples/Data/sphere_duct.geo, meshed by gmsh); the
sphere moves 0.07 along x a step, as a solver would move its structure.

    python3 Examples/python_loop.py duct.msh out.vtu
(README.md shows the loop's lines; Testing/Python/package runs this file.)
"""
# --- the README's loop ---
import sys

import meshio
import numpy as np
import localremesh

mesh = localremesh.from_meshio(meshio.read(sys.argv[1]), drop_other_cells=True)  # tets only
centre, shift = np.array([1.5, 1.0, 1.0]), np.array([0.07, 0.0, 0.0])
for step in range(8):
    on_sphere = np.linalg.norm(mesh.points - centre, axis=1) < 0.3 + 1e-6
    mesh.point_data["Displacement"] = np.where(on_sphere[:, None], shift, 0.0)  # the walls stay
    mesh = localremesh.local_remesh(localremesh.pseudo_elastic_deform(mesh, "Displacement"))
    centre = centre + shift
    print(step + 1, len(mesh.tets), "tets, min dihedral %.1f" % mesh.summary["MinDihedralAngle"]["After"])
meshio.write(sys.argv[2], localremesh.to_meshio(mesh))
# --- end ---
