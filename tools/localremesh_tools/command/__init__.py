"""localremesh IN OUT [--deform ARRAY] [--property value ...]

The batch command <build>/bin/localremesh (made from scripts/localremesh.in, which
calls main here): repairs a tetrahedral mesh file with the LocalRemesh ParaView plugin,
for solver loops: read IN -> (Pseudo-Elastic Deform by the point array ARRAY, with
--deform) -> Local Remesh -> write OUT, in the format read (or the one OUT's extension
names).

Formats: what ParaView reads (.vtu, .pvtu, .vtk, ...; written back by VTK's writers, binary
inline data) and, through meshio, the solver formats ParaView cannot write (Gmsh .msh 2.2 and
4.1, Medit .mesh, Abaqus .inp, ...). Non-tet cells (e.g. Gmsh's boundary triangles with their
physical tags) stay in the grid as they are: the filters pass them through and lock their faces.

The modules, in the order of a run: common (the stages, the arrays this command adds, the
one-line Failure), options (the command line from the filters' proxies), messages
(ParaView's errors and the progress bar), formats (format choice, writers), meshio_io
(meshio meshes to and from VTK grids), run (the steps), summary (the closing paragraph).
"""
import os
import sys

from .common import Failure, one_line


def plugin_path(baked):
    """The plugin baked into the command by CMake, or $LOCALREMESH_PLUGIN when the template
    runs as it is (its placeholder unreplaced)."""
    if not baked or baked.startswith("@") or baked.startswith("$"):
        return os.environ.get("LOCALREMESH_PLUGIN", "")
    return baked


def main(argv, plugin=None):
    """Runs the command on argv (without the program name); returns its exit status.
    plugin: the path the launcher has baked in (see plugin_path)."""
    # pvpython routes sys.stdout/stderr through vtkOutputWindow, which this command
    # captures: print to the real streams (and ask them whether they are terminals).
    sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
    debug = "--debug" in argv
    try:
        from .run import run
        return run(argv, plugin_path(plugin))
    except Failure as error:
        if debug:
            raise
        print("localremesh: error: %s" % error, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("localremesh: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug here or an unexpected ParaView failure
        if debug:
            raise
        print("localremesh: error: %s: %s (--debug for the traceback)" % (type(error).__name__, one_line(str(error))),
              file=sys.stderr)
        return 1
