"""Small test meshes as numpy arrays, for the tests of the Python package (no
VTK, no pvpython): Testing/Cxx/TestHelpers.h's JitteredBlock, the same points
and tets bit for bit, so that the package's tests and the filters' meet on one
mesh."""
import os
import sys

import numpy as np

# The repository's helper package (tools/localremesh_tools, pure Python, numpy only at import):
# the §3.2 deformations, the gmsh cube, faces and boundary masks
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools"))
from localremesh_tools import meshes  # noqa: E402

# the six Kuhn tets of a cube: the axes stepped along, in order
_AXES = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def jittered_block(n, squash=3.0, jitter=0.4):
    """n^3 cubes of six Kuhn tets each, interior nodes jittered (JitteredBlock's
    linear congruential generator), z divided by `squash`: poor tets for the
    stages. Returns (points (n+1)^3 x 3 float64, tets 6 n^3 x 4 int64)."""
    state = 12345

    def rand():
        nonlocal state
        state = (state * 1103515245 + 12345) & 0xFFFFFFFF
        return ((state >> 8) % 1000) / 1000.0 - 0.5

    def pid(i, j, k):
        return i + (n + 1) * (j + (n + 1) * k)

    points = []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                inside = 0 < i < n and 0 < j < n and 0 < k < n
                d = jitter if inside else 0.0
                x = i + d * rand()
                y = j + d * rand()
                z = (k + d * rand()) / squash
                points.append((x, y, z))
    tets = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                for a in _AXES:
                    c = [i, j, k]
                    ids = [pid(*c)]
                    for s in range(3):
                        c[a[s]] += 1
                        ids.append(pid(*c))
                    if (a[0] + 1) % 3 != a[1]:  # odd permutation: swap for positive orientation
                        ids[1], ids[2] = ids[2], ids[1]
                    tets.append(ids)
    return np.array(points, dtype=np.float64), np.array(tets, dtype=np.int64)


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
