"""The command line, built from the loaded filters' proxies: one option per property
(its documentation, domain, range and default from the XML), grouped by filter."""
import argparse

from .common import REGION_ARRAYS, SET_BY, SHARED, STAGES, kebab, one_line


class Option:
    """One property of a filter proxy, as a command-line option."""

    def __init__(self, role, name, prop):
        from paraview import servermanager
        smproperty = prop.SMProperty
        self.role, self.name, self.xml_name = role, name, smproperty.GetXMLName()
        # An input array selection (SetInputArrayToProcess: 5 elements, the name last).
        self.selection = isinstance(prop, servermanager.ArraySelectionProperty)
        self.doc = one_line(smproperty.GetDocumentation().GetDescription()) if smproperty.GetDocumentation() else ""
        self.kind, self.entries, self.range = "value", [], None
        it = smproperty.NewDomainIterator()
        it.Begin()
        while not it.IsAtEnd():
            domain = it.GetDomain()
            if domain.IsA("vtkSMBooleanDomain"):
                self.kind = "bool"
            elif domain.IsA("vtkSMEnumerationDomain"):
                self.kind = "enum"
                self.entries = [(domain.GetEntryText(i), domain.GetEntryValue(i)) for i in range(domain.GetNumberOfEntries())]
            elif domain.IsA("vtkSMArrayListDomain"):
                self.kind = "array"
            elif domain.IsA("vtkSMIntRangeDomain") or domain.IsA("vtkSMDoubleRangeDomain"):
                low = domain.GetMinimum(0) if domain.GetMinimumExists(0) else None
                high = domain.GetMaximum(0) if domain.GetMaximumExists(0) else None
                self.range = (low, high)
            it.Next()
        self.type = {"vtkSMDoubleVectorProperty": float, "vtkSMIntVectorProperty": int,
                     "vtkSMIdTypeVectorProperty": int}.get(smproperty.GetClassName(), str)
        self.repeat = bool(smproperty.GetRepeatCommand())
        self.count = smproperty.GetNumberOfElements()
        self.default = [smproperty.GetElement(i) for i in range(smproperty.GetNumberOfElements())]
        if self.selection:
            self.kind, self.count, self.default = "array", 1, self.default[4:5]

    def flag(self):
        return "--" + SHARED.get(self.name, STAGES[self.role][1] + kebab(self.name))

    def show(self, value):
        if self.kind == "bool":
            return "on" if int(value) else "off"
        if self.kind == "enum":
            return next((text for text, v in self.entries if v == int(value)), str(value))
        if isinstance(value, float):
            return "%g" % value
        return str(value) if str(value) else "none"

    def parse(self, text):
        if self.kind == "array" and text.lower() == "none":
            return "(none)"
        if self.kind == "bool":
            word = text.lower()
            if word in ("1", "on", "true", "yes"):
                return 1
            if word in ("0", "off", "false", "no"):
                return 0
            raise argparse.ArgumentTypeError("on or off, not %r" % text)
        if self.kind == "enum":
            for entry, value in self.entries:
                if text.lower() == entry.lower() or text == str(value):
                    return value
            raise argparse.ArgumentTypeError("one of %s, not %r" % (", ".join(e for e, _ in self.entries), text))
        try:
            value = self.type(text)
        except ValueError:
            raise argparse.ArgumentTypeError("a number, not %r" % text)
        if self.range and self.type is not str:
            low, high = self.range
            if (low is not None and value < low) or (high is not None and value > high):
                raise argparse.ArgumentTypeError("%s is outside %s to %s" % (text, low, high))
        return value

    def help(self):
        parts = ["[%s]" % self.name, self.doc.replace("%", "%%")]
        if self.kind == "enum":
            parts.append("Choices: %s." % ", ".join("%s (%d)" % (t, v) for t, v in self.entries))
        elif self.range and self.range != (None, None):
            parts.append("Range %s to %s." % tuple("%g" % x if x is not None else "any" for x in self.range))
        default = " ".join(self.show(v) for v in self.default) if self.default else "none"
        parts.append("Default: %s." % default.replace("%", "%%"))
        return " ".join(p for p in parts if p)

    def metavar(self):
        if self.kind == "bool":
            return "{on,off}"
        if self.kind == "enum":
            return "CHOICE"
        if self.kind == "array" or self.type is str:
            return "ARRAY" if self.kind == "array" else "TEXT"
        return "X" if self.type is float else "N"



def stage_options(role):
    """The Options of a stage's proxy, or None when the plugin has no such filter."""
    from paraview import servermanager
    name = STAGES[role][0]
    if not hasattr(servermanager.filters, name):
        return None, None
    proxy = getattr(servermanager.filters, name)()
    options = []
    for pname in proxy.ListProperties():
        prop = proxy.GetProperty(pname)
        if prop.SMProperty.IsA("vtkSMProxyProperty") or prop.SMProperty.GetInformationOnly():
            continue  # the input: IN
        options.append(Option(role, pname, prop))
    return proxy, options


def build_parser(stages):
    parser = argparse.ArgumentParser(
        prog="localremesh", allow_abbrev=False,
        usage="localremesh IN OUT [--deform ARRAY] [--property value ...]",
        description="Repairs the tetrahedral mesh IN (degraded by a large deformation) by Local Remesh "
                    "(Moyle & Ventikos), after moving it by Pseudo-Elastic Deform with --deform, and writes "
                    "OUT in the format read (or the one OUT's extension names). Formats: what ParaView reads "
                    "(.vtu, .pvtu, .vtk, ...), and through meshio Gmsh .msh 2.2/4.1 (the version read), Medit "
                    ".mesh, Abaqus .inp and the other meshio formats. Non-tet cells (Gmsh boundary triangles "
                    "with their physical tags) pass through unchanged and lock their faces.",
        epilog="Exit status 0 on success, 1 with a one-line message on stderr on bad input or a filter "
               "error, 2 on bad options. Without ParaView, for meshio's formats: the Python package's command "
               "localremesh (pip install . at the repository's top; python/README.md), which hands ParaView's "
               "own formats back to this one.")
    add_command_options(parser)
    for role, (proxy, options) in stages.items():
        add_stage_options(parser, role, proxy, options)
    return parser


def add_command_options(parser):
    """IN, OUT and this command's own options."""
    parser.add_argument("input", metavar="IN", help="the mesh to repair")
    parser.add_argument("output", metavar="OUT", help="where to write the result")
    general = parser.add_argument_group("command options")
    general.add_argument("--deform", metavar="ARRAY",
                         help="first move the mesh by Pseudo-Elastic Deform with this point array of displacements "
                              "(its DisplacementArray); its properties are the --deform-... options")
    general.add_argument("--region-array", metavar="ARRAY",
                         help="[RegionArray] of every stage: the cell array of region ids whose interfaces never "
                              "change; 'none' for none. Default: %s when the input has it, else, for a file "
                              "with cell sets (Abaqus *ELSET ...), one region per combination of sets, "
                              "else none" % " or ".join(REGION_ARRAYS))
    general.add_argument("--output-format", metavar="FORMAT",
                         help="vtu, pvtu, vtk or a meshio format name (gmsh22, gmsh (4.1), medit, abaqus, ...); "
                              "default: the format read when OUT has IN's extension, else by OUT's extension")
    general.add_argument("--input-format", metavar="FORMAT", help="a meshio format name, to read IN with meshio")
    general.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                         help="a progress bar on stderr (default: when stderr is a terminal)")
    general.add_argument("--quiet", "-q", action="store_true", help="no summary, no warnings")
    general.add_argument("--verbose", "-v", action="store_true", help="also the filters' own reports (stderr)")
    general.add_argument("--debug", action="store_true", help="a traceback on errors")
    general.add_argument("--plugin", metavar="SO", help="the LocalRemesh plugin (default: the one built with this program)")


def add_stage_options(parser, role, proxy, options):
    """One group of options: a stage's properties (options None: the plugin has no such filter)."""
    name = STAGES[role][0]
    if options is None:
        parser.add_argument_group("%s properties" % name, "(this plugin has no %s filter)" % name)
        return
    label = proxy.SMProxy.GetXMLLabel()
    doc = proxy.SMProxy.GetDocumentation()
    intro = one_line(doc.GetDescription()) if doc else ""
    if role == "deform":
        intro = "With --deform ARRAY only. " + intro
    group = parser.add_argument_group("%s (%s) properties" % (label, name), intro)  # not %-formatted
    for option in options:
        if option.name in SHARED or (role, option.name) in SET_BY:
            by = SET_BY.get((role, option.name), option.flag())
            group._group_actions.append(_Listed(option, by))  # help only: another option sets it
            continue
        kwargs = dict(dest="prop_%s_%s" % (role, option.name), metavar=option.metavar(),
                      type=option.parse, help=option.help(), default=None)
        if option.repeat:
            kwargs["nargs"] = "+"
        elif option.count > 1:
            kwargs["nargs"] = option.count
        group.add_argument(option.flag(), **kwargs)


class _Listed(argparse.Action):
    """A help line for a property that another option sets (it parses nothing)."""

    def __init__(self, option, by):
        super().__init__(option_strings=[by.split()[0]], dest=argparse.SUPPRESS, metavar=option.metavar(),
                         help=option.help() + " Set by %s." % by)

    def __call__(self, *args):
        pass


