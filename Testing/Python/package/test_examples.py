"""The README's Python loop (Examples/python_loop.py, the lines README.md shows):
run as a user would, on the sphere duct meshed by gmsh at a coarse size, it
writes a mesh meshio reads back, of tets only, every one positive."""
import os
import subprocess
import sys

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("LOCALREMESH_SOURCE_DIR",
                            os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
EXAMPLE = os.path.join(SOURCE_DIR, "Examples", "python_loop.py")


def loop_lines():
    with open(EXAMPLE) as f:
        text = f.read()
    return text.split("# --- the README's loop ---\n")[1].split("# --- end ---")[0].strip().splitlines()


def test_readme_shows_the_loop():
    with open(os.path.join(SOURCE_DIR, "README.md")) as f:
        readme = f.read()
    missing = [line for line in loop_lines() if line.strip() and line not in readme]
    assert not missing, "README.md does not show these lines of Examples/python_loop.py: %s" % missing


@pytest.mark.skipif(not __import__("shutil").which("gmsh"), reason="gmsh meshes the duct")
def test_the_loop_runs(tmp_path):
    meshio = pytest.importorskip("meshio")
    sys.path.insert(0, os.path.join(SOURCE_DIR, "tools"))
    from localremesh_tools import meshes
    points, tets = meshes.sphere_duct_mesh(0.25, cache_dir=str(tmp_path))
    msh = next(p for p in os.listdir(tmp_path) if p.endswith(".msh"))
    out = str(tmp_path / "out.vtu")
    done = subprocess.run([sys.executable, EXAMPLE, str(tmp_path / msh), out], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    steps = [line for line in done.stdout.splitlines() if line.strip()]  # (meshio 5 prints a blank line)
    assert len(steps) == 8 and steps[-1].startswith("8 "), done.stdout
    result = meshio.read(out)
    tets_out = np.concatenate([b.data for b in result.cells if b.type == "tetra"])
    assert len(tets_out) == sum(len(b.data) for b in result.cells)
    p = result.points[tets_out]
    volume = np.einsum("ij,ij->i", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    assert (volume > 0).all()
    # the duct's walls are where they were: its bounding box is the input's
    assert np.array_equal(result.points.min(axis=0), points.min(axis=0))
    assert np.array_equal(result.points.max(axis=0), points.max(axis=0))
