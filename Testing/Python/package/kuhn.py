"""Small test meshes as numpy arrays, for the tests of the Python package (no
VTK, no pvpython): Testing/Cxx/TestHelpers.h's JitteredBlock, the same points
and tets bit for bit, so that the package's tests and the filters' meet on one
mesh."""
import os
import sys

import numpy as np

# The repository's helper package (tools/localremesh_tools, pure Python, numpy only at import):
# the jittered Kuhn block, the §3.2 deformations, the gmsh cube, faces and boundary masks
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools"))
from localremesh_tools import meshes  # noqa: E402

jittered_block = meshes.jittered_block  # (TestHelpers.h's JitteredBlock, bit for bit)
signed_volumes = meshes.signed_volumes
boundary_faces = meshes.boundary_faces  # faces (sorted node triples) of one tet only


def boundary_nodes(tets, count):
    return meshes.boundary_node_mask(tets, count)


def knife_prism(degrees=6.0, layers=4):
    """A prism whose cross-section has a corner of `degrees` at the z axis, in
    `layers` layers of three tets (TestDegenerateRemoval.cpp's knife edge): the
    tets at that edge can have no dihedral angle above it. Returns (points,
    tets) as jittered_block."""
    knife = np.radians(degrees)
    points = np.array([p for k in range(layers + 1) for p in
                       ((0.0, 0.0, k / layers), (1.0, 0.0, k / layers), (np.cos(knife), np.sin(knife), k / layers))])
    tets = []
    for k in range(layers):
        a, b, c, a1, b1, c1 = range(3 * k, 3 * k + 6)
        tets += [[a, b, c, a1], [b, c, a1, b1], [c, a1, b1, c1]]
    tets = np.array(tets, dtype=np.int64)
    negative = signed_volumes(points, tets) < 0
    tets[negative, :2] = tets[negative, 1::-1]
    return points, tets


def shear(points, amount=0.3):
    """A displacement that shears the block in x with height (prescribed on the boundary)."""
    d = np.zeros_like(points)
    d[:, 0] = amount * points[:, 2] / points[:, 2].max()
    return d
