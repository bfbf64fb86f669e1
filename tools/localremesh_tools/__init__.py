"""The repository's own Python helpers, shared by Examples/, bench/, Testing/Python/
and the batch command <build>/bin/localremesh (scripts/localremesh.in):

- meshes: the synthetic test meshes (gmsh cube, sphere in a duct, TetGen cube),
  the paper's deformations, faces and boundary masks; numpy at import.
- pipeline: pvpython helpers (load the plugin, a producer around a VTK grid,
  fetch, arrays as numpy).
- command: the batch command, in modules (options from the filters' proxies,
  formats and meshio conversion, the run, the summary).

Pure Python: nothing here needs the compiled module localremesh._core (the pip
package python/localremesh), so that pvpython scripts and the batch command run
from a source checkout and a build tree alone. Scripts put this folder's parent
(tools/) on sys.path; the batch command has that path baked in by CMake.
"""
