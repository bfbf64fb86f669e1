"""The command's steps: load the plugin and build the command line from its filters,
read IN, check what the work needs, run the pipeline, write OUT, report."""
import argparse
import os
import sys
import time

from .common import INTERNAL, REGION_ARRAYS, SET_REGION, STAGES, VTK_FORMATS, Failure, counts, one_line
from .formats import Input, gmsh_header, meshio_formats, output_format, write_output
from .messages import Messages, Progress
from .meshio_io import read_meshio
from .options import build_parser, stage_options
from .summary import field_values, summary
from ..pipeline import producer


def run(argv, default_plugin):
    started = time.time()
    messages, stages = load(argv, default_plugin)
    args = build_parser(stages).parse_args(argv)
    if args.deform and stages["deform"][1] is None:
        raise Failure("--deform: the plugin has no %s filter" % STAGES["deform"][0])
    source, grid, result, ext = read_input(args, messages)
    before = counts(grid)
    if before[0] == 0:
        raise Failure("%s has no tetrahedra" % args.input)
    out_format = output_format(args, result, ext)
    region = region_array(args, grid)
    if args.deform and grid.GetPointData().GetArray(args.deform) is None:
        raise Failure("--deform: %s has no point array %s" % (args.input, args.deform))
    proxies = pipeline(args, stages, source, grid, region)
    out = update(args, proxies, messages)
    kind = write_output(out, out_format, result, args)
    if not args.quiet:
        deform = proxies.get("deform")
        args.remesh_label = proxies["remesh"].SMProxy.GetXMLLabel()
        deform_fields = field_values(deform.GetClientSideObject().GetOutputDataObject(0)) if deform else None
        print(summary(args, kind, before, counts(out), field_values(out), deform_fields, time.time() - started))
    return 0


def load(argv, default_plugin):
    """Loads the plugin (--plugin, else the built one), with ParaView's messages collected;
    returns (the Messages, {role: (proxy, Options)} of the stages)."""
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--plugin")
    pre.add_argument("--debug", action="store_true")
    known, _ = pre.parse_known_args(argv)
    plugin = known.plugin or default_plugin
    if not plugin or not os.path.exists(plugin):
        raise Failure("the LocalRemesh plugin is not at %r (build it, or give --plugin)" % plugin)

    from paraview import simple
    from vtkmodules.vtkCommonCore import vtkLogger
    messages = Messages()
    if not known.debug:  # VTK also logs every message to stderr, in colour: they are reported here
        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    errors, _, _ = messages.take()
    if errors:
        raise Failure("cannot load the plugin %s: %s" % (plugin, errors[0]))
    stages = {role: stage_options(role) for role in STAGES}
    if stages["remesh"][1] is None:
        raise Failure("the plugin %s has no %s filter" % (plugin, STAGES["remesh"][0]))
    return messages, stages


# ----------------------------------------------------------------------------- reading
def read_input(args, messages):
    """Reads IN: (the source proxy, its unstructured grid, the Input, IN's extension)."""
    if not os.path.isfile(args.input):
        raise Failure("%s: no such file" % args.input)
    out_dir = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(out_dir):
        raise Failure("%s: no such directory" % out_dir)
    result = Input()
    ext = os.path.splitext(args.input)[1].lower()
    if args.input_format or (ext not in VTK_FORMATS and meshio_formats(args.input)):
        source, grid = read_with_meshio(args, result)
    else:
        source, grid = read_with_paraview(args, result, ext, messages)
    source.UpdatePipeline()
    return source, grid, result, ext


def read_with_meshio(args, result):
    formats = [args.input_format] if args.input_format else meshio_formats(args.input)
    version, binary = gmsh_header(args.input)
    if version and (not args.input_format or args.input_format.startswith("gmsh")):
        formats = ["gmsh"]  # meshio reads every version as "gmsh"
    grid = read_meshio(args.input, formats, result, args.quiet)
    if result.format == "gmsh":  # written back in the version read
        result.format, result.binary = ("gmsh22" if version.startswith("2") else "gmsh"), binary
    return producer(grid), grid


def read_with_paraview(args, result, ext, messages):
    from paraview import simple
    result.format = VTK_FORMATS.get(ext, "paraview")
    try:
        source = simple.OpenDataFile(args.input)
    except RuntimeError as error:
        source = None
        reason = one_line(str(error))
    else:
        reason = "no reader for it"
    if source is None:
        raise Failure("cannot read %s: %s" % (args.input, reason))
    source.UpdatePipeline()
    errors, _, _ = messages.take()
    grid = source.GetClientSideObject().GetOutputDataObject(0)
    if errors and ext == ".vtu" and meshio_formats(args.input):
        # ParaView 5.11 with Debian's expat fails on appended raw data; meshio reads it.
        grid = read_meshio(args.input, ["vtu"], result, args.quiet)
        result.mesh, result.block_of_cell = None, None  # written back as VTK
        for name in INTERNAL:
            grid.GetCellData().RemoveArray(name)
        source = producer(grid)
    elif errors:
        raise Failure("cannot read %s: %s" % (args.input, errors[0]))
    if grid is not None and grid.IsA("vtkCompositeDataSet"):
        source = simple.MergeBlocks(Input=source)
        source.UpdatePipeline()
        grid = source.GetClientSideObject().GetOutputDataObject(0)
    if grid is None or not grid.IsA("vtkUnstructuredGrid"):
        raise Failure("%s holds %s, not an unstructured grid" % (
            args.input, grid.GetClassName() if grid is not None else "nothing"))
    return source, grid


# ----------------------------------------------------------------------------- the pipeline
def region_array(args, grid):
    """The RegionArray of every stage: --region-array, else the first of REGION_ARRAYS (or
    the cell-set regions) the input has; None: the filters' default, "(none)": none."""
    region = args.region_array
    if region is None:
        names = [grid.GetCellData().GetArrayName(i) for i in range(grid.GetCellData().GetNumberOfArrays())]
        region = next((n for n in REGION_ARRAYS + [SET_REGION] if n in names), None)
    elif region.lower() == "none":
        region = "(none)"
    if region not in (None, "(none)") and grid.GetCellData().GetArray(region) is None:
        raise Failure("--region-array: %s has no cell array %s" % (args.input, region))
    return region


def pipeline(args, stages, source, grid, region):
    """The stages' proxies, each on the previous one, their properties set from the
    options: {role: proxy}, in STAGES' order (Pseudo-Elastic Deform with --deform only)."""
    from paraview import simple
    proxies, upstream = {}, source
    for role in STAGES:
        if role == "deform" and not args.deform:
            continue
        proxy = getattr(simple, STAGES[role][0])(Input=upstream)
        for option in stages[role][1]:
            value = getattr(args, "prop_%s_%s" % (role, option.name), None)
            if option.name == "RegionArray" and region is not None:
                value = region
            if (role, option.name) == ("deform", "DisplacementArray"):
                value = args.deform
            if value is not None:
                set_property(proxy, option, value, grid)
        proxy.UpdateVTKObjects()
        proxies[role] = proxy
        upstream = proxy
    return proxies


def set_property(proxy, option, value, grid):
    values = value if isinstance(value, list) else [value]
    if option.selection:  # association and name
        on_points = grid.GetPointData().GetArray(values[0]) is not None
        proxy.GetProperty(option.name).SetData(["POINTS" if on_points else "CELLS", values[0]])
        return
    smp = proxy.SMProxy.GetProperty(option.xml_name)
    smp.SetNumberOfElements(len(values))
    for i, v in enumerate(values):
        smp.SetElement(i, v)


def update(args, proxies, messages):
    """Runs the pipeline (with the progress bar when asked or on a terminal); returns the
    last stage's output, after the filters' errors (a Failure), warnings and reports."""
    labels = [(proxy.SMProxy.GetXMLLabel(), proxy.GetClientSideObject()) for proxy in proxies.values()]
    last = list(proxies.values())[-1]
    show = args.progress if args.progress is not None else sys.stderr.isatty()
    progress = Progress(labels) if show else None
    try:
        last.UpdatePipeline()
    finally:
        if progress:
            progress.close()
    errors, warnings, info = messages.take()
    out = last.GetClientSideObject().GetOutputDataObject(0)
    if errors:
        raise Failure(errors[0])
    if out is None or out.GetNumberOfCells() == 0:
        raise Failure("the filters gave an empty mesh")
    if not args.quiet:
        for warning in warnings:
            print("localremesh: warning: %s" % warning, file=sys.stderr)
    if args.verbose:
        for line in info:
            print(line, file=sys.stderr)
    return out
