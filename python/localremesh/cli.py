"""localremesh IN OUT [--deform ARRAY] [--property value ...]

The batch command of the Python package, for solver loops without ParaView: read
IN with meshio -> (Pseudo-Elastic Deform by the point array ARRAY, with --deform)
-> Local Remesh -> write OUT with meshio, in the format read (or the one OUT's
extension names). Its options are those of the pvpython command
<build>/bin/localremesh (scripts/localremesh.in) that apply here: each Local
Remesh property as --kebab-case (--size-array, --split-above, ...), each
Pseudo-Elastic Deform one as --deform-kebab-case, --region-array for both.

A localremesh.Mesh holds tetrahedra only: a file with other cells (Gmsh's
boundary triangles) is refused unless --drop-other-cells (the pvpython command
keeps them, and locks their faces).

ParaView's own formats, which meshio reads and writes none of (.pvtu, .pvd, .vtm,
.pvti, ...; PARAVIEW_FORMATS), go to the pvpython command instead: when IN or OUT
has such an extension this command execs the pvpython one with the same arguments
(--threads N as VTK_SMP_MAX_THREADS=N, --drop-other-cells left out: the pvpython
command keeps other cells). It is the program $LOCALREMESH_PVPYTHON_COMMAND, else
localremesh-pvpython on PATH (the build writes <build>/bin/localremesh-pvpython,
a link to <build>/bin/localremesh), else a one-line error naming both.

The parser is built before numpy or meshio is imported, so --help is quick.
"""
import argparse
import os
import re
import sys
import time

# Cell arrays used as the region array when the input has them (region ids of solver formats).
REGION_ARRAYS = ["gmsh:physical", "medit:ref"]
# The stages' options set by another option of this command.
SET_BY = {"region_array": "--region-array", "threads": "--threads", "displacement": "--deform",
          "displacement_array": "--deform"}
# ParaView's formats that meshio (5.x: .vtu and legacy .vtk only) neither reads nor writes:
# handed over to the pvpython command, found by this variable or else this name on PATH.
PARAVIEW_FORMATS = (".pvtu", ".pvd", ".vtm", ".pvti", ".vtmb", ".series", ".vti", ".pvts", ".vts",
                    ".pvtr", ".vtr", ".pvtp", ".vtp")
PVPYTHON_COMMAND_VARIABLE = "LOCALREMESH_PVPYTHON_COMMAND"
PVPYTHON_COMMAND_NAME = "localremesh-pvpython"
# Set in the environment of the handed-over command: a command that hands it back (not the
# pvpython one) is an error, not an endless loop.
HANDED_OVER_VARIABLE = "LOCALREMESH_HANDED_OVER"
class Failure(Exception):
    """A one-line error for the user."""


def kebab(name):
    """MaxRingSize -> max-ring-size, SEThreshold -> se-threshold, TypeIBreakPoint -> type-i-break-point
    (as the pvpython command names its options)."""
    s = re.sub(r"([a-z0-9])([A-Z])", r"\1-\2", name)
    s = re.sub(r"([A-Z]+)([A-Z][a-z])", r"\1-\2", s)
    return s.lower()


def on_off(text):
    word = text.lower()
    if word in ("1", "on", "true", "yes"):
        return True
    if word in ("0", "off", "false", "no"):
        return False
    raise argparse.ArgumentTypeError("on or off, not %r" % text)


def array_name(text):
    return None if text.lower() in ("none", "(none)") else text


def choice(entries):
    def parse(text):
        for value, entry in enumerate(entries):
            if text.lower() == entry.lower() or text.lower().replace(" ", "") == entry.lower().replace(" ", ""):
                return entry
        if text.isdigit() and int(text) < len(entries):
            return int(text)
        raise argparse.ArgumentTypeError("one of %s, not %r" % (", ".join(entries), text))
    return parse


def show(value):
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, float):
        return "%g" % value
    if isinstance(value, list):
        return " ".join(show(v) for v in value)
    return "none" if value is None else str(value)


def add_stage_options(parser, stage, prefix, title, intro):
    """Adds the options of a stage (from the module's table: the core's defaults) to
    a group; returns {dest: keyword}."""
    from . import _core
    group = parser.add_argument_group(title, intro)
    dests = {}
    for keyword, (default, prop, doc, _) in _core.options(stage).items():
        if keyword in SET_BY:
            continue
        flag = "--" + prefix + (kebab(prop) if prop else keyword.replace("_", "-"))
        dest = "%s%s" % (prefix.replace("-", "_"), keyword)
        text = "%s%s. Default: %s." % ("[%s] " % prop if prop else "", doc, show(default))
        kwargs = dict(dest=dest, default=None, help=text.replace("%", "%%"))
        if isinstance(default, bool):
            kwargs.update(type=on_off, metavar="{on,off}")
        elif keyword in _core.CHOICES:
            kwargs.update(type=choice(_core.CHOICES[keyword]), metavar="CHOICE")
            kwargs["help"] = kwargs["help"][:-1] + " (choices: %s)." % ", ".join(_core.CHOICES[keyword])
        elif isinstance(default, list):
            kwargs.update(type=float, nargs="+", metavar="X")
        elif isinstance(default, int):
            kwargs.update(type=int, metavar="N")
        elif isinstance(default, float):
            kwargs.update(type=float, metavar="X")
        else:
            kwargs.update(type=array_name, metavar="ARRAY")
        group.add_argument(flag, **kwargs)
        dests[dest] = keyword
    return dests


def build_parser():
    parser = argparse.ArgumentParser(
        prog="localremesh", allow_abbrev=False,
        usage="localremesh IN OUT [--deform ARRAY] [--property value ...]",
        description="Repairs the tetrahedral mesh IN (degraded by a large deformation) by Local Remesh "
                    "(Moyle & Ventikos), after moving it by Pseudo-Elastic Deform with --deform, and writes "
                    "OUT in the format read (or the one OUT's extension names). Formats: meshio's (.vtu, "
                    "Gmsh .msh, Medit .mesh, Abaqus .inp, ...). The Python package's command: no ParaView.",
        epilog="ParaView's own formats (%s) go to the pvpython command, with the same arguments: "
               "$%s, else %s on PATH (<build>/bin/ of a ParaView build). "
               "Exit status 0 on success, 1 with a one-line message on stderr on bad input or a stage "
               "error, 2 on bad options." % (", ".join(PARAVIEW_FORMATS[:4]) + ", ...", PVPYTHON_COMMAND_VARIABLE,
                                             PVPYTHON_COMMAND_NAME))
    parser.add_argument("input", metavar="IN", help="the mesh to repair")
    parser.add_argument("output", metavar="OUT", help="where to write the result")
    general = parser.add_argument_group("command options")
    general.add_argument("--deform", metavar="ARRAY",
                         help="first move the mesh by Pseudo-Elastic Deform with this point array of "
                              "displacements (its DisplacementArray); its properties are the --deform-... options")
    general.add_argument("--region-array", metavar="ARRAY",
                         help="[RegionArray] of every stage: the cell array of region ids whose interfaces never "
                              "change; 'none' for none. Default: %s when the input has it, else none"
                              % " or ".join(REGION_ARRAYS))
    general.add_argument("--threads", metavar="N", type=int,
                         help="threads every stage runs on; the result does not depend on it. Default: every core")
    general.add_argument("--drop-other-cells", action="store_true",
                         help="leave out the cells that are not tetrahedra (else such a file is refused)")
    general.add_argument("--output-format", metavar="FORMAT",
                         help="a meshio format name (vtu, gmsh22, gmsh (4.1), medit, abaqus, ...); default: the "
                              "format read when OUT has IN's extension, else by OUT's extension")
    general.add_argument("--input-format", metavar="FORMAT", help="a meshio format name, to read IN with")
    general.add_argument("--quiet", "-q", action="store_true", help="no summary, no warnings")
    general.add_argument("--debug", action="store_true", help="a traceback on errors")
    remesh = add_stage_options(parser, "local_remesh", "", "Local Remesh (LocalRemesh) properties",
                               "The whole local remeshing workflow (paper 3.1, Fig. 11), iterated.")
    deform = add_stage_options(parser, "pseudo_elastic_deform", "deform-",
                               "Pseudo-Elastic Deform (PseudoElasticDeform) properties",
                               "With --deform ARRAY only. Moves a tet mesh with its boundary (paper 2.4).")
    return parser, remesh, deform


# ----------------------------------------------------------------------------- ParaView's formats
def paraview_format(argv):
    """(the word, its format) for the first word of argv that is not an option and has an
    extension of PARAVIEW_FORMATS (IN or OUT), or for --output-format when it names one (pvtu);
    else None. Decided on the words alone, before any parsing: the pvpython command has options
    of its own (--plugin, --progress, ...) that this command's parser does not know."""
    options_end = argv.index("--") if "--" in argv else len(argv)
    for i, word in enumerate(argv):
        if i < options_end and (word == "--output-format" or word.startswith("--output-format=")):
            value = word.split("=", 1)[1] if "=" in word else (argv[i + 1] if i + 1 < options_end else "")
            if "." + value.lower() in PARAVIEW_FORMATS:
                return "--output-format " + value, "." + value.lower()
        if i == options_end or (word.startswith("-") and i < options_end):
            continue
        if os.path.splitext(word)[1].lower() in PARAVIEW_FORMATS:
            return word, os.path.splitext(word)[1].lower()
    return None


def pvpython_command():
    """The pvpython command's path: $LOCALREMESH_PVPYTHON_COMMAND, else localremesh-pvpython on
    PATH; None when neither is there."""
    given = os.environ.get(PVPYTHON_COMMAND_VARIABLE)
    if given:
        if not (os.path.isfile(given) and os.access(given, os.X_OK)):
            raise Failure("%s=%s: no such executable file (the pvpython command <build>/bin/localremesh)"
                          % (PVPYTHON_COMMAND_VARIABLE, given))
        return given
    import shutil
    return shutil.which(PVPYTHON_COMMAND_NAME)


def hand_over(argv, word, extension):
    """Execs the pvpython command with argv (this command's own options translated); returns
    only by raising Failure."""
    command = pvpython_command()
    if command is None:
        raise Failure("%s: ParaView's format %s (not meshio's) needs the pvpython command, and none is found: "
                      "set %s to it (<build>/bin/localremesh) or put %s on PATH"
                      % (word, extension, PVPYTHON_COMMAND_VARIABLE, PVPYTHON_COMMAND_NAME))
    if os.environ.get(HANDED_OVER_VARIABLE):
        raise Failure("%s handed the command back (it is not the pvpython command <build>/bin/localremesh)" % command)
    env = dict(os.environ)
    env[HANDED_OVER_VARIABLE] = "1"
    args, i = [], 0
    while i < len(argv):  # this command's own options, which the pvpython one has not
        arg = argv[i]
        if arg == "--":
            args += argv[i:]
            break
        if arg == "--drop-other-cells":  # (the pvpython command keeps them and locks their faces)
            i += 1
            continue
        if arg == "--threads" or arg.startswith("--threads="):
            value = arg.split("=", 1)[1] if "=" in arg else (argv[i + 1] if i + 1 < len(argv) else "")
            i += 1 if "=" in arg else 2
            if not value.isdigit():
                raise Failure("--threads: a number of threads, not %r" % value)
            if int(value) > 0:  # VTK's threads, in the filters
                env["VTK_SMP_MAX_THREADS"] = value
            continue
        args.append(arg)
        i += 1
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        os.execve(command, [command] + args, env)
    except OSError as error:
        raise Failure("cannot run the pvpython command %s: %s" % (command, error.strerror or error))


# ----------------------------------------------------------------------------- formats
def meshio_formats(path):
    """meshio's formats for the file's extension (.msh: Gmsh first)."""
    import meshio
    formats = list(meshio.extension_to_filetypes.get(os.path.splitext(path)[1].lower(), []))
    if "gmsh" in formats:
        formats.remove("gmsh")
        formats.insert(0, "gmsh")
    return formats


def read(path, file_format, quiet):
    """(meshio mesh, format): each format of the extension tried in turn (meshio.read
    itself prints and exits when none reads the file)."""
    import contextlib
    import io
    import meshio
    if not os.path.isfile(path):
        raise Failure("%s: no such file" % path)
    formats = [file_format] if file_format else meshio_formats(path)
    if not formats:
        raise Failure("%s: unknown format (give --input-format)" % path)
    reasons = []
    for fmt in formats:
        try:
            with contextlib.redirect_stdout(io.StringIO()), \
                    contextlib.redirect_stderr(io.StringIO() if quiet else sys.stderr):
                return meshio.read(path, file_format=fmt), fmt
        except Exception as error:  # meshio raises many kinds
            reasons.append("%s: %s" % (fmt, " ".join(str(error).split()) or type(error).__name__))
    raise Failure("cannot read %s (%s)" % (path, "; ".join(reasons)))


def gmsh_entities(mesh):
    """Gmsh 4.1 needs each node's entity (gmsh:dim_tags): a new node takes its tet's
    volume (gmsh:geometrical), a kept one keeps its own."""
    import numpy as np
    tags = mesh.point_data.get("gmsh:dim_tags")
    original = mesh.point_data.get("OriginalPointId")
    if tags is None or original is None:
        return
    geometrical = mesh.cell_data.get("gmsh:geometrical")
    new = np.nonzero(original < 0)[0]
    if len(new):
        tags = tags.copy()
        volume = np.ones(len(mesh.points), np.int64)
        if geometrical is not None:
            volume[mesh.tets.ravel()] = np.repeat(geometrical, 4)
        tags[new] = np.column_stack([np.full(len(new), 3), volume[new]])
        mesh.point_data["gmsh:dim_tags"] = tags


def summary(args, fmt, before, out, deformed, seconds):
    s = out.summary
    text = ["%s -> %s (%s): nodes %d -> %d, tets %d -> %d." % (
        args.input, args.output, fmt, before[0], len(out.points), before[1], len(out.tets))]
    if deformed is not None:
        d = deformed.summary
        part = "Pseudo-Elastic Deform:"
        if d.get("DeformIterations"):
            part += " %d iterations," % sum(d["DeformIterations"].values())
        if "InvertedTets" in d:
            part += " inverted tets %d -> %d," % (d["InvertedTets"]["Before"], d["InvertedTets"]["After"])
        if "DeformSeconds" in d:
            part += " %.2f s," % sum(d["DeformSeconds"].values())
        text.append(part.rstrip(",:") + ".")
    types = ("TypeI", "TypeII", "TypeIII", "TypeIV")
    b, a = s.get("DegenerateTypeCountsBefore"), s.get("DegenerateTypeCountsAfter")
    if b and a:
        text.append("Degenerate tets %d -> %d, inverted %d -> %d, min dihedral angle %.2f -> %.2f deg." % (
            sum(b[t] for t in types), sum(a[t] for t in types), b["Inverted"], a["Inverted"],
            s["MinDihedralAngle"]["Before"], s["MinDihedralAngle"]["After"]))
    if "NodeChanges" in s:
        n, size = s["NodeChanges"], s.get("SizeChanges", {})
        text.append("Nodes created %d, moved %d, deleted %d; %d long edges split, %d short collapsed." % (
            n["Created"], n["Moved"], n["Deleted"], size.get("Splits", 0), size.get("Collapses", 0)))
    total = s.get("StageSeconds", {}).get("Total")
    text.append(("Local Remesh %.2f s, " % total if total is not None else "") + "%.2f s in all." % seconds)
    return " ".join(text)


def run(argv):
    started = time.time()
    parser, remesh_dests, deform_dests = build_parser()
    args = parser.parse_args(argv)
    # (only now numpy and meshio)
    import contextlib
    import io
    import meshio
    import localremesh

    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        raise Failure("%s: no such directory" % out_dir)
    source, in_format = read(args.input, args.input_format, args.quiet)
    out_ext, in_ext = os.path.splitext(args.output)[1].lower(), os.path.splitext(args.input)[1].lower()
    if args.output_format:
        out_format = args.output_format
    elif out_ext == in_ext:
        out_format = in_format
    elif meshio_formats(args.output):
        out_format = meshio_formats(args.output)[0]
    else:
        raise Failure("%s: unknown output format (give --output-format)" % args.output)
    if out_format not in meshio._helpers._writer_map:
        raise Failure("unknown output format %s" % out_format)

    try:
        mesh = localremesh.from_meshio(source, drop_other_cells=args.drop_other_cells)
    except localremesh.InputError as error:
        raise Failure("%s: %s" % (args.input, str(error).replace("from_meshio(..., drop_other_cells=True)",
                                                               "--drop-other-cells")))
    if len(mesh.tets) == 0:
        raise Failure("%s has no tetrahedra" % args.input)
    region = args.region_array
    if region is None:
        region = next((name for name in REGION_ARRAYS if name in mesh.cell_data), None)
    elif region.lower() in ("none", "(none)"):
        region = None
    if region is not None and region not in mesh.cell_data:
        raise Failure("--region-array: %s has no cell array %s" % (args.input, region))
    if args.deform and args.deform not in mesh.point_data:
        raise Failure("--deform: %s has no point array %s" % (args.input, args.deform))

    before = (len(mesh.points), len(mesh.tets))
    deformed = None
    try:
        if args.deform:
            options = {k: getattr(args, d) for d, k in deform_dests.items()}
            deformed = mesh = localremesh.pseudo_elastic_deform(mesh, args.deform, region_array=region,
                                                                threads=args.threads, **options)
        options = {k: getattr(args, d) for d, k in remesh_dests.items()}
        out = localremesh.local_remesh(mesh, region_array=region, threads=args.threads, **options)
    except (localremesh.InputError, RuntimeError) as error:
        raise Failure(str(error))
    if not args.quiet:
        left = out.summary.get("DegenerateInterior", {}).get("After", 0)
        if left:
            print("localremesh: warning: %d degenerate tets with an interior node are left" % left, file=sys.stderr)

    if out_format == "gmsh":
        gmsh_entities(out)
    written = localremesh.to_meshio(out)
    # Written to a temporary file beside OUT, renamed at the end: a failed write leaves OUT
    # (in a loop, often IN itself) as it was.
    target = "%s.localremesh-%d.part" % (args.output, os.getpid())
    try:
        with contextlib.redirect_stderr(io.StringIO() if args.quiet else sys.stderr):  # meshio's warnings
            meshio.write(target, written, file_format=out_format)
        os.replace(target, args.output)
    except Exception as error:
        raise Failure("cannot write %s as %s: %s" % (args.output, out_format, " ".join(str(error).split())))
    finally:
        if os.path.exists(target):
            os.unlink(target)
    if not args.quiet:
        print(summary(args, out_format, before, out, deformed, time.time() - started))
    return 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    debug = "--debug" in argv
    try:
        paraview = paraview_format(argv)
        if paraview is not None:
            hand_over(argv, *paraview)  # (returns only by raising)
        return run(argv)
    except Failure as error:
        if debug:
            raise
        print("localremesh: error: %s" % error, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("localremesh: interrupted", file=sys.stderr)
        return 130
    except Exception as error:  # a bug here
        if debug:
            raise
        print("localremesh: error: %s: %s (--debug for the traceback)" % (
            type(error).__name__, " ".join(str(error).split())), file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
