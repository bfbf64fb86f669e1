"""What the pvpython tests share beyond the helper package (tools/localremesh_tools):
the built plugin loaded, the output folder, child pvpython runs. The package's
pipeline helpers (producer, fetch, point_array, ...) and meshes are re-exported
here, so that a test reads lrtest.producer(grid), lrtest.meshes.cube_mesh(...)."""
import os
import subprocess
import sys

SOURCE_DIR = os.environ["LOCALREMESH_SOURCE_DIR"]
PLUGIN = os.environ["LOCALREMESH_PLUGIN"]
OUTPUT = os.environ.get("LOCALREMESH_TEST_OUTPUT", "/tmp/localremesh-tests")
os.makedirs(OUTPUT, exist_ok=True)
sys.path.insert(0, os.path.join(SOURCE_DIR, "tools"))
sys.path.insert(1, os.path.join(SOURCE_DIR, "Examples"))  # the examples some tests test

import numpy as np  # noqa: E402
from localremesh_tools import meshes, pipeline  # noqa: E402,F401
from localremesh_tools.pipeline import (cell_array, fetch, field_tuple, point_array, producer,  # noqa: E402,F401
                                        tets_of)
from paraview import servermanager  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402,F401

pipeline.load_plugin(PLUGIN)


def cube_source(size, deformation):
    """A TrivialProducer proxy holding the deformed gmsh cube."""
    points, tets = meshes.cube_mesh(size, deformation, OUTPUT)
    return producer(meshes.to_unstructured_grid(points, tets))


def progress_shown(proxy):
    """Updates proxy and returns the progress (0-100) ParaView's progress handler,
    which the GUI's progress bar follows, reported for the proxy's VTK class."""
    from vtkmodules.vtkCommonCore import vtkCommand
    handler = servermanager.ActiveConnection.Session.GetProgressHandler()
    name = proxy.GetClientSideObject().GetClassName()
    seen = []
    tag = handler.AddObserver(vtkCommand.ProgressEvent, lambda h, _: seen.append(
        (h.GetLastProgressText(), h.GetLastProgress())))
    try:
        proxy.UpdatePipeline()
    finally:
        handler.RemoveObserver(tag)
    return [value for text, value in seen if text == name]


def run_pvpython(code, env=None):
    """Runs code in a child pvpython (with this module importable); returns
    (exit code, stdout + stderr). A crash shows as a negative exit code."""
    full_env = dict(os.environ)
    full_env.update(env or {})
    full_env["PYTHONPATH"] = os.path.dirname(os.path.abspath(__file__))
    result = subprocess.run(["pvpython", "-c", code],
                            capture_output=True, text=True, env=full_env, timeout=600)
    return result.returncode, result.stdout + result.stderr


def results_per_backend(test, name, code):
    """Runs `code` in a child pvpython once per vtkSMPTools backend. The code
    computes an array `result`; returns {backend: result}, asserting on the way
    that the child ran and used the backend asked for."""
    script = ("import lrtest, numpy as np\nfrom lrtest import simple\n"
              "from vtkmodules.vtkCommonCore import vtkSMPTools\n"
              "print('BACKEND', vtkSMPTools.GetBackend())\n" + code + "\nnp.save(%r, result)\n")
    results = {}
    for backend in ["Sequential", "STDThread"]:
        path = "%s/%s_%s.npy" % (OUTPUT, name, backend)
        status, text = run_pvpython(script % path, {"VTK_SMP_BACKEND_IN_USE": backend})
        test.assertEqual(status, 0, text)
        test.assertIn("BACKEND " + backend, text)
        results[backend] = np.load(path)
    return results
