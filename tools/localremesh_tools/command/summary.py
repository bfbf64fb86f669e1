"""The paragraph the command prints when it is done: the counts before and after and
what the filters' field data tells (whatever of it is there)."""


def field_values(grid):
    """{name: {component name or index: value}} of the field data's numeric arrays (the
    first tuple), with "all" the sum over every tuple and component."""
    data = grid.GetFieldData()
    values = {}
    for i in range(data.GetNumberOfArrays()):
        array = data.GetAbstractArray(i)
        if array is None or not array.GetName() or not hasattr(array, "GetTuple") or not array.GetNumberOfTuples():
            continue
        first = array.GetTuple(0)
        entry = {(array.GetComponentName(c) or c): first[c] for c in range(len(first))}
        entry["all"] = sum(sum(array.GetTuple(t)) for t in range(array.GetNumberOfTuples()))
        values[array.GetName()] = entry
    return values




def summary(args, kind, before, after, fields, deform_fields, seconds):
    """One paragraph from the grids' (tets, nodes, other cells) and the filters' field data."""
    (tets0, nodes0, other0), (tets1, nodes1, other1) = before, after
    text = ["%s -> %s (%s): nodes %d -> %d, tets %d -> %d" % (args.input, args.output, kind, nodes0, nodes1, tets0, tets1)
            + (", other cells %d -> %d" % (other0, other1) if other0 or other1 else "") + "."]
    if deform_fields:
        text.append(deform_line(deform_fields))
    text += [line for line in (quality_line(fields), changes_line(fields)) if line]
    stage = fields.get("StageSeconds", {}).get("Total")
    if stage is None:
        timed = [v["all"] for name, v in fields.items() if name.endswith("Seconds")]
        stage = sum(timed) if timed else None
    label = args.remesh_label
    text.append(("%s %.2f s, " % (label, stage) if stage is not None else "") + "%.2f s in all." % seconds)
    return " ".join(text)


def deform_line(deform_fields):
    inverted = deform_fields.get("InvertedTets", {})
    part = "Pseudo-Elastic Deform:"
    if deform_fields.get("DeformIterations", {}).get("all"):
        part += " %d iterations," % deform_fields["DeformIterations"]["all"]
    if inverted:
        part += " inverted tets %d -> %d," % (inverted.get("Before", inverted.get(0, 0)), inverted.get("After", inverted.get(1, 0)))
    if "DeformSeconds" in deform_fields:
        part += " %.2f s," % deform_fields["DeformSeconds"]["all"]
    return part.rstrip(",:") + "."


def quality_line(fields):
    counts = [fields.get("DegenerateTypeCounts" + when) for when in ("Before", "After")]
    part = []
    if all(counts):
        types = ("TypeI", "TypeII", "TypeIII", "TypeIV")
        part.append("degenerate tets %d -> %d, inverted %d -> %d" % (
            sum(counts[0].get(t, 0) for t in types), sum(counts[1].get(t, 0) for t in types),
            counts[0].get("Inverted", 0), counts[1].get("Inverted", 0)))
    elif "DegenerateFound" in fields and "DegenerateLeft" in fields:
        part.append("degenerate tets found %d, left %d" % (fields["DegenerateFound"]["all"], fields["DegenerateLeft"]["all"]))
    angle = fields.get("MinDihedralAngle")
    if angle and "Before" in angle:
        part.append("min dihedral angle %.2f -> %.2f deg" % (angle["Before"], angle["After"]))
    if not part:
        return None
    line = ", ".join(part)
    return line[0].upper() + line[1:] + "."


def changes_line(fields):
    changes = fields.get("NodeChanges")
    if not changes:
        return None
    get = lambda name, index: int(changes.get(name, changes.get(index, 0)))  # noqa: E731
    line = "Nodes created %d, moved %d, deleted %d" % (get("Created", 1), get("Moved", 0), get("Deleted", 2))
    size = fields.get("SizeChanges")
    if size and "Splits" in size:
        line += "; %d long edges split, %d short collapsed" % (size["Splits"], size.get("Collapses", 0))
    return line + "."
