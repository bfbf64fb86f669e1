"""Test and example meshes, generated with gmsh (or TetGen) at run time (no
committed data of unclear origin), the paper's deformations (§3.2), and the
mesh arithmetic the tests, examples and benchmarks share (faces, boundary
masks, the moving sphere's displacement).

numpy only at import: the functions that build or read VTK grids import VTK
when called (from ParaView's pvpython, or any python3 with vtk). The command
`pvpython Examples/meshes.py --size 0.1 --deform shear -o sheared.vtu` writes
these meshes as .vtu files.
"""
import os
import subprocess
import tempfile

import numpy as np

CUBE_GEO = """
lc = {size};
Point(1) = {{0, 0, 0, lc}};
l[] = Extrude {{1, 0, 0}} {{ Point{{1}}; }};
s[] = Extrude {{0, 1, 0}} {{ Line{{l[1]}}; }};
v[] = Extrude {{0, 0, 1}} {{ Surface{{s[1]}}; }};
Physical Volume(1) = {{v[1]}};
"""


DUCT_GEO = """
SetFactory("OpenCASCADE");
Box(1) = {{0, 0, 0, 4, 2, 2}};
Sphere(2) = {{1.5, 1, 1, 0.3}};
BooleanDifference(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};
Mesh.CharacteristicLengthMax = {size};
Mesh.CharacteristicLengthMin = {size};
Physical Volume(1) = {{3}};
"""

SPHERE_CENTRE = np.array([1.5, 1.0, 1.0])
SPHERE_RADIUS = 0.3

# The same duct as a .geo file with Physical Surfaces (inlet, outlet, walls,
# sphere) and a Physical Volume; size and sphere centre set by -setnumber.
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "Examples", "Data")
SPHERE_DUCT_GEO = os.path.join(DATA, "sphere_duct.geo")

# The faces of a tet (v0, v1, v2, v3), each opposite one node, outward for a positive tet.
FACES = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]


def gmsh_mesh(geo_text, msh_path):
    """Runs gmsh (3D, one thread: deterministic) on a .geo text."""
    with tempfile.NamedTemporaryFile("w", suffix=".geo", delete=False) as geo:
        geo.write(geo_text)
    try:
        subprocess.run(["gmsh", "-3", "-nt", "1", "-format", "msh2", "-v", "1",
                        "-o", msh_path, geo.name], check=True, stdout=subprocess.DEVNULL)
    finally:
        os.unlink(geo.name)


def read_msh2(msh_path):
    """Nodes, linear tets (type 4) with their physical volume tag, and triangles
    (type 2) with their physical surface tag, of an ASCII gmsh 2.2 file."""
    with open(msh_path) as f:
        lines = f.read().split("\n")
    i = lines.index("$Nodes")
    n = int(lines[i + 1])
    nodes = np.array([l.split() for l in lines[i + 2:i + 2 + n]], dtype=float)
    ids = nodes[:, 0].astype(np.int64)
    index = np.full(ids.max() + 1, -1, dtype=np.int64)
    index[ids] = np.arange(n)
    j = lines.index("$Elements")
    m = int(lines[j + 1])
    cells = {"4": ([], []), "2": ([], [])}  # tets, triangles: (nodes, physical tag)
    for line in lines[j + 2:j + 2 + m]:
        fields = line.split()
        if fields[1] in cells:
            ntags = int(fields[2])
            size = 4 if fields[1] == "4" else 3
            cells[fields[1]][0].append(fields[3 + ntags:3 + ntags + size])
            cells[fields[1]][1].append(int(fields[3]))
    tets = index[np.array(cells["4"][0], dtype=np.int64).reshape(-1, 4)]
    triangles = index[np.array(cells["2"][0], dtype=np.int64).reshape(-1, 3)]
    return (nodes[:, 1:4].copy(), tets, np.array(cells["4"][1], dtype=np.int32),
            triangles, np.array(cells["2"][1], dtype=np.int32))


def read_msh2_tets(msh_path):
    """Nodes and linear tets of an ASCII gmsh 2.2 file."""
    points, tets = read_msh2(msh_path)[:2]
    return points, tets


def deform(points, kind):
    """The distortions of §3.2 (z' = 3z, z' = z/3) and the volume-preserving
    form of its shear (z' = z + 1.5 y; the printed z' = 1.5 y flattens the mesh)."""
    p = points.copy()
    if kind == "stretch":
        p[:, 2] *= 3.0
    elif kind == "compress":
        p[:, 2] /= 3.0
    elif kind == "shear":
        p[:, 2] += 1.5 * p[:, 1]
    elif kind != "none":
        raise ValueError("unknown deformation " + kind)
    return p


def to_unstructured_grid(points, tets):
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_TETRA, vtkCellArray, vtkUnstructuredGrid

    grid = vtkUnstructuredGrid()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    grid.SetPoints(pts)
    cells = vtkCellArray()
    offsets = np.arange(0, 4 * len(tets) + 1, 4, dtype=np.int64)
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(tets, dtype=np.int64).ravel(), deep=True))
    grid.SetCells(VTK_TETRA, cells)
    return grid


def write_vtu(grid, path):
    # Inline base64, not appended raw data: ParaView 5.11's reader fails on the
    # latter with Debian's expat (see docs/setup.md).
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()
    writer.Write()


def cached_msh(name, geo_text, cache_dir):
    cache_dir = cache_dir or tempfile.gettempdir()
    os.makedirs(cache_dir, exist_ok=True)
    msh = os.path.join(cache_dir, name)
    if not os.path.exists(msh):
        gmsh_mesh(geo_text, msh + ".part")
        os.replace(msh + ".part", msh)
    return read_msh2_tets(msh)


def read_tetgen(base):
    """(points, tets) of TetGen's base.node / base.ele, tets as 0-based point indices."""
    with open(base + ".node") as f:
        n = int(f.readline().split()[0])
        nodes = np.loadtxt(f, max_rows=n, comments="#")
    with open(base + ".ele") as f:
        m = int(f.readline().split()[0])
        ele = np.loadtxt(f, max_rows=m, dtype=np.int64, comments="#")
    index = {int(k): i for i, k in enumerate(nodes[:, 0])}
    tets = np.vectorize(index.get)(ele[:, 1:5])
    return nodes[:, 1:4], tets


CUBE_POLY = """8 3 0 0
1 0 0 0
2 1 0 0
3 1 1 0
4 0 1 0
5 0 0 1
6 1 0 1
7 1 1 1
8 0 1 1
6 0
1
4 1 2 3 4
1
4 5 6 7 8
1
4 1 2 6 5
1
4 2 3 7 6
1
4 3 4 8 7
1
4 4 1 5 8
0
0
"""


def tetgen_cube(switches="pq1.414a0.00033", deformation="none", cache_dir=None):
    """The unit cube meshed by TetGen (the paper's §3.2 mesh is about this size:
    -pq1.414a0.00033 gives ~6,800 tets), then deformed."""
    folder = cache_dir or tempfile.mkdtemp()
    base = os.path.join(folder, "cube_tetgen_%s" % switches.replace(".", "_"))
    if not os.path.exists(base + ".1.ele"):
        with open(base + ".poly", "w") as f:
            f.write(CUBE_POLY)
        subprocess.run(["tetgen", "-" + switches + "Q", base + ".poly"], check=True, capture_output=True)
    points, tets = read_tetgen(base + ".1")
    return deform(points, deformation), tets


def cube_mesh(size, deformation="none", cache_dir=None):
    """(points, tets) of the deformed unit cube, cached as .msh in cache_dir."""
    points, tets = cached_msh("cube_%g.msh" % size, CUBE_GEO.format(size=size), cache_dir)
    return deform(points, deformation), tets


def sphere_in_duct(size, shift, cache_dir=None):
    """A 4 x 2 x 2 duct around a sphere of radius 0.3 at (1.5, 1, 1), the sphere
    moved by `shift` along the duct (the paper's Fig. 11 case). Nodes within
    0.3 of the sphere move with it rigidly; the motion fades out (smoothly,
    as (1 - s)^2) over the next 0.6, so the duct walls stay where they are and
    the tets between sphere and walls are squeezed and stretched."""
    points, tets = cached_msh("duct_%g.msh" % size, DUCT_GEO.format(size=size), cache_dir)
    distance = np.linalg.norm(points - SPHERE_CENTRE, axis=1)
    s = np.clip((distance - SPHERE_RADIUS - 0.3) / 0.6, 0.0, 1.0)
    moved = points.copy()
    moved[:, 0] += shift * (1.0 - s) ** 2
    return moved, tets


def gmsh_sphere_duct(size, centre_x, msh_path, geo=SPHERE_DUCT_GEO, hxt=False):
    """Meshes Data/sphere_duct.geo with gmsh (3D, one thread: the same numbers
    give the same mesh; with `hxt` its parallel HXT mesher on every core, the
    global remesh a user would pick) at edge length `size`, the sphere centred
    at (centre_x, 1, 1); writes msh_path (ASCII 2.2). Returns gmsh's wall time
    in seconds (the subprocess, writing the file included)."""
    import time
    mesher = ["-setnumber", "Mesh.Algorithm3D", "10", "-nt", str(os.cpu_count())] if hxt else ["-nt", "1"]
    command = ["gmsh", "-3"] + mesher + ["-v", "1", "-format", "msh2",
               "-setnumber", "lc", repr(float(size)), "-setnumber", "cx", repr(float(centre_x)),
               "-o", msh_path, geo]
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def sphere_duct_mesh(size, centre_x=SPHERE_CENTRE[0], cache_dir=None):
    """(points, tets) of Data/sphere_duct.geo meshed at `size` with the sphere
    at (centre_x, 1, 1), cached as .msh in cache_dir."""
    cache_dir = cache_dir or tempfile.gettempdir()
    os.makedirs(cache_dir, exist_ok=True)
    msh = os.path.join(cache_dir, "sphere_duct_%r_%r.msh" % (float(size), float(centre_x)))
    if not os.path.exists(msh):
        part = "%s.%d.part.msh" % (msh, os.getpid())  # tests running at once each write their own
        gmsh_sphere_duct(size, centre_x, part)
        os.replace(part, msh)
    return read_msh2_tets(msh)


# the six Kuhn tets of a cube: the axes stepped along, in order
_KUHN_AXES = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]


def jittered_block(n, squash=3.0, jitter=0.4):
    """n^3 cubes of six Kuhn tets each, interior nodes jittered (JitteredBlock's
    linear congruential generator), z divided by `squash`: poor tets for the
    stages (Testing/Cxx/TestHelpers.h's JitteredBlock, the same points and
    tets bit for bit). Returns (points (n+1)^3 x 3 float64, tets 6 n^3 x 4 int64)."""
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
                for a in _KUHN_AXES:
                    c = [i, j, k]
                    ids = [pid(*c)]
                    for s in range(3):
                        c[a[s]] += 1
                        ids.append(pid(*c))
                    if (a[0] + 1) % 3 != a[1]:  # odd permutation: swap for positive orientation
                        ids[1], ids[2] = ids[2], ids[1]
                    tets.append(ids)
    return np.array(points, dtype=np.float64), np.array(tets, dtype=np.int64)


def sorted_faces(tets):
    """The four faces of every tet (tet i's are rows 4i to 4i+3), each as its
    node triple sorted: equal rows are one face."""
    tets = np.asarray(tets, dtype=np.int64)
    return np.sort(tets[:, FACES].reshape(-1, 3), axis=1)


def boundary_faces(tets):
    """The faces (sorted node triples, in sorted order) that belong to one tet only."""
    unique, count = np.unique(sorted_faces(tets), axis=0, return_counts=True)
    return unique[count == 1]


def boundary_node_mask(tets, point_count):
    """True for the nodes on a face that belongs to one tet only."""
    mask = np.zeros(point_count, dtype=bool)
    mask[boundary_faces(tets).ravel()] = True
    return mask


def interface_faces(tets, region):
    """The faces (sorted node triples, in sorted order) between tets of different
    regions (region: one value per tet)."""
    faces = sorted_faces(tets)
    owner = np.repeat(np.asarray(region), 4)
    order = np.lexsort(faces.T[::-1])
    faces, owner = faces[order], owner[order]
    pairs = np.nonzero(np.all(faces[1:] == faces[:-1], axis=1) & (owner[1:] != owner[:-1]))[0]
    return faces[pairs]


def signed_volumes(points, tets):
    """The signed volume of every tet (VTK's order: positive when the fourth node
    is on the side the first three's right-hand normal points to)."""
    p = np.asarray(points, dtype=np.float64)[np.asarray(tets, dtype=np.int64)]
    return np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0]) / 6.0


def sphere_node_mask(points, boundary, centre, radius=SPHERE_RADIUS, tolerance=1e-6):
    """The boundary nodes on the sphere: within tolerance * radius of the
    sphere of that centre and radius (the duct's walls are at least 0.7 away)."""
    distance = np.linalg.norm(np.asarray(points) - np.asarray(centre, dtype=float), axis=1)
    return boundary & (np.abs(distance - radius) <= tolerance * radius)


def sphere_displacement(points, tets, centre, shift, radius=SPHERE_RADIUS, tolerance=1e-6):
    """The prescribed displacement of one step of the Fig. 11 loop, for the
    current mesh (rebuilt every step: remeshing renumbers the nodes): the
    sphere-surface nodes (boundary nodes within tolerance of the sphere at
    `centre`) move by `shift` (a 3-vector), every other node by 0 (the duct's
    walls stay; interior values are not used by Pseudo-Elastic Deform).
    Returns (displacement (n, 3) float64, sphere node mask)."""
    points = np.asarray(points, dtype=np.float64)
    boundary = boundary_node_mask(tets, len(points))
    sphere = sphere_node_mask(points, boundary, centre, radius, tolerance)
    displacement = np.zeros_like(points)
    displacement[sphere] = np.asarray(shift, dtype=np.float64)
    return displacement, sphere


def write_pieces(folder, points, tets, name="cube", point_arrays=None):
    """The mesh cut in two by x = 1/2 (cell centroids) as <folder>/<name>.pvtu,
    one .vtu per piece, with the nodes' global ids (their index in `points`),
    as a partitioner (D3, Redistribute DataSet) gives them, and the point
    arrays of `point_arrays` (name: values per node). Inline binary data
    (appended raw XML does not parse on Debian's VTK 9.2)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import VTK_ID_TYPE
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    x = points[tets].mean(axis=1)[:, 0]
    names = []
    for piece, mask in enumerate([x < 0.5, x >= 0.5]):
        used, inverse = np.unique(tets[mask], return_inverse=True)
        grid = to_unstructured_grid(points[used], inverse.reshape(-1, 4))
        ids = numpy_to_vtk(used.astype(np.int64), deep=True, array_type=VTK_ID_TYPE)
        ids.SetName("GlobalIds")
        grid.GetPointData().SetGlobalIds(ids)
        for array_name, values in (point_arrays or {}).items():
            array = numpy_to_vtk(np.ascontiguousarray(values[used], dtype=np.float64), deep=True)
            array.SetName(array_name)
            grid.GetPointData().AddArray(array)
        names.append("%s_%d.vtu" % (name, piece))
        writer = vtkXMLUnstructuredGridWriter()
        writer.SetFileName(os.path.join(folder, names[-1]))
        writer.SetInputData(grid)
        writer.SetDataModeToBinary()
        writer.Write()
    path = os.path.join(folder, name + ".pvtu")
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="0.1" '
                'byte_order="LittleEndian" header_type="UInt64">\n<PUnstructuredGrid GhostLevel="0">\n'
                '<PPointData GlobalIds="GlobalIds"><PDataArray type="Int64" Name="GlobalIds"/>%s</PPointData>\n'
                '<PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n%s\n'
                '</PUnstructuredGrid>\n</VTKFile>\n' % (
                    "".join('<PDataArray type="Float64" Name="%s" NumberOfComponents="%d"/>' % (
                        n, 1 if np.ndim(v) == 1 else np.shape(v)[1]) for n, v in (point_arrays or {}).items()),
                    "\n".join('<Piece Source="%s"/>' % n for n in names)))
    return path


def grid_arrays(grid):
    """(points (n, 3) float64, tets (m, 4) int64) of a tet-only vtkUnstructuredGrid."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64, copy=False)
    cells = grid.GetCells()
    connectivity = vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64, copy=False)
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    if not np.all(np.diff(offsets) == 4):
        raise ValueError("not a tet-only mesh")
    return points, connectivity.reshape(-1, 4)


def set_point_array(grid, name, values):
    """Adds (or replaces) a float64 point array of the grid."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
    array.SetName(name)
    grid.GetPointData().RemoveArray(name)
    grid.GetPointData().AddArray(array)
    return array
