"""Formats: which one a file is read and written in, the Gmsh header, and the writers
(VTK's for ParaView's formats, meshio's for the solver formats), through a temporary
file so that a failed write leaves OUT as it was."""
import contextlib
import io
import os
import sys

from .common import INTERNAL, SINGLE_FILE, VTK_FORMATS, Failure, one_line


def meshio_formats(path):
    import meshio
    ext = os.path.splitext(path)[1].lower()
    return meshio.extension_to_filetypes.get(ext, [])


def gmsh_header(path):
    """('2.2' or '4.1', binary) from the $MeshFormat line of a .msh file."""
    with open(path, "rb") as f:
        head = f.read(256).split(b"\n")
    for i, line in enumerate(head):
        if line.strip() == b"$MeshFormat" and i + 1 < len(head):
            fields = head[i + 1].split()
            if len(fields) >= 2:
                return fields[0].decode(), fields[1] == b"1"
    return None, False


class Input:
    """What was read: the VTK grid, and for meshio input what the grid cannot carry."""

    def __init__(self):
        self.format = None          # "vtk" kinds or a meshio format name
        self.binary = False
        self.mesh = None            # the meshio mesh
        self.block_of_cell = None   # input cell -> meshio cell block



def write_vtk(grid, path, kind):
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridWriter
    from vtkmodules.vtkIOParallelXML import vtkXMLPUnstructuredGridWriter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter
    if kind == "vtk":
        writer = vtkUnstructuredGridWriter()
        writer.SetFileTypeToBinary()
    else:
        writer = vtkXMLPUnstructuredGridWriter() if kind == "pvtu" else vtkXMLUnstructuredGridWriter()
        # Inline base64, not appended raw data: ParaView 5.11 with Debian's expat cannot
        # read the latter back.
        writer.SetDataModeToBinary()
    writer.SetFileName(path)
    writer.SetInputData(grid)
    if not writer.Write():
        raise Failure("cannot write %s" % path)




def output_format(args, result, ext):
    """The format OUT is written in (checked before the work): --output-format, else the
    one read when OUT has IN's extension (ext), else the one OUT's extension names."""
    out_ext = os.path.splitext(args.output)[1].lower()
    if args.output_format:
        out_format = args.output_format
    elif out_ext == ext and (result.mesh is not None or result.format in VTK_FORMATS.values()):
        out_format = result.format
    elif out_ext in VTK_FORMATS:
        out_format = VTK_FORMATS[out_ext]
    elif out_ext == ".msh":
        out_format = result.format if result.format in ("gmsh", "gmsh22") else "gmsh"
    elif meshio_formats(args.output):
        out_format = meshio_formats(args.output)[0]
    else:
        raise Failure("%s: unknown output format (give --output-format)" % args.output)
    if out_format not in VTK_FORMATS.values():
        import meshio
        if out_format not in meshio._helpers._writer_map:
            raise Failure("unknown output format %s" % out_format)
    return out_format


def write_output(out, out_format, result, args):
    """Writes the output grid to OUT: to a temporary file beside OUT, renamed at the end,
    so that a failed write leaves OUT (in a loop, often IN itself) as it was. Returns the
    name of the format written."""
    target = args.output
    if out_format in SINGLE_FILE:
        target = "%s.localremesh-%d.part" % (args.output, os.getpid())
    try:
        kind = write(out, target, out_format, result, args)
        if target != args.output:
            os.replace(target, args.output)
    finally:
        if target != args.output and os.path.exists(target):
            os.unlink(target)
    return kind


def write(out, target, out_format, result, args):
    """Writes the output grid; returns the name of the format written."""
    if out_format in VTK_FORMATS.values():
        written = out.NewInstance()  # without this command's own arrays
        written.ShallowCopy(out)
        for name in INTERNAL:
            written.GetCellData().RemoveArray(name)
        write_vtk(written, target, out_format)
        kind = out_format
    else:
        import meshio
        from .meshio_io import grid_to_meshio
        mesh, dropped = grid_to_meshio(out, result, out_format)
        if dropped and args.verbose:
            print("localremesh: note: Gmsh 2.2 output without the added cell arrays %s (meshio cannot read "
                  "$ElementData of 2.2 files; write .vtu or Gmsh 4.1 to keep them)" % ", ".join(dropped), file=sys.stderr)
        options = {}
        if out_format in ("gmsh", "gmsh22"):
            options["binary"] = result.binary if result.format == out_format else False
        try:
            with contextlib.redirect_stderr(io.StringIO() if args.quiet else sys.stderr):  # meshio's warnings
                meshio.write(target, mesh, file_format=out_format, **options)
        except Exception as error:
            raise Failure("cannot write %s as %s: %s" % (args.output, out_format, one_line(str(error))))
        kind = {"gmsh22": "Gmsh 2.2", "gmsh": "Gmsh 4.1"}.get(out_format, out_format)
        if options.get("binary"):
            kind += " binary"
    return kind

