#!/usr/bin/env python3
"""The repository's shape, checked: every include in Core points to the
file's own tier folder or a lower one, no file refers outside the
repository (to the reference folder beside it, which a clone does not have),
and the Python keeps one helper package: no Python file over 600 lines, the
shared helpers (producer, fetch, ...) defined in tools/localremesh_tools only,
and no script using Examples/meshes.py (a command) as a library.

    python3 scripts/check-structure.py      (exit status 1 and one line per violation)
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORE = os.path.join(ROOT, "Core")
# Lowest first. Tiers of equal rank (Motion, Reconnect) do not include each other.
RANK = {"Base": 0, "Quality": 1, "Mesh": 2, "Motion": 3, "Reconnect": 3, "Repair": 4, "Size": 5, "Remesh": 6, "Api": 7}
# (written in two parts, so that this file does not match the search itself)
OUTSIDE = ".." + "/shared"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
# The Python: the longest file, the helpers only the helper package defines.
PYTHON_LINES = 600
HELPERS = "tools/localremesh_tools/"
SHARED_HELPERS = re.compile(r"^\s*def (producer|fetch|point_array|cell_array|field_tuple|load_plugin|boundary_faces|"
                            r"boundary_node_mask|interface_faces|signed_volumes|to_unstructured_grid)\(", re.M)
MESHES_AS_LIBRARY = re.compile(r"^\s*import meshes\b", re.M)


def tier_violations():
    found = []
    for tier in sorted(os.listdir(CORE)):
        folder = os.path.join(CORE, tier)
        if not os.path.isdir(folder):
            continue
        if tier not in RANK:
            found.append("Core/%s: a folder that is not a tier (add it to RANK)" % tier)
            continue
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for include in INCLUDE.findall(text):
                other = include.split("/")[0] if "/" in include else None
                where = "Core/%s/%s includes \"%s\"" % (tier, name, include)
                if other is None:
                    found.append(where + ": not by its tier folder")
                elif other not in RANK:
                    found.append(where + ": no such tier")
                elif other != tier and RANK[other] >= RANK[tier]:
                    found.append(where + ": %s is not below %s" % (other, tier))
                elif not os.path.exists(os.path.join(CORE, include)):
                    found.append(where + ": no such file")
    loose = [n for n in os.listdir(CORE) if os.path.isfile(os.path.join(CORE, n)) and n != "CMakeLists.txt"]
    found += ["Core/%s: outside every tier folder" % n for n in sorted(loose)]
    return found


def repository_files():
    """The repository's own files (without git: a fresh machine may not have
    it), leaving out build folders and what git keeps for itself."""
    for folder, subfolders, names in os.walk(ROOT):
        subfolders[:] = [d for d in subfolders if not d.startswith((".git", "build", "__pycache__"))]
        for name in names:
            yield os.path.relpath(os.path.join(folder, name), ROOT)


def outside_references():
    found = []
    for rel in sorted(repository_files()):
        try:
            with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, FileNotFoundError, IsADirectoryError):
            continue  # binary data, or deleted in the work tree
        found += ["%s:%d refers outside the repository: %s" % (rel, i + 1, line.strip())
                  for i, line in enumerate(lines) if OUTSIDE in line]
    return found


def python_violations():
    found = []
    for rel in sorted(repository_files()):
        if not (rel.endswith(".py") or rel == os.path.join("scripts", "localremesh.in")):
            continue
        with open(os.path.join(ROOT, rel), encoding="utf-8") as f:
            text = f.read()
        lines = text.count("\n")
        if lines > PYTHON_LINES:
            found.append("%s: %d lines (at most %d)" % (rel, lines, PYTHON_LINES))
        if not rel.startswith(HELPERS):
            found += ["%s defines %s(): the helper package's (%s)" % (rel, name, HELPERS)
                      for name in SHARED_HELPERS.findall(text)]
            if MESHES_AS_LIBRARY.search(text):
                found.append("%s imports Examples/meshes.py: use localremesh_tools.meshes" % rel)
    return found


def main():
    found = tier_violations() + outside_references() + python_violations()
    for line in found:
        print(line)
    print("structure: %d violation(s)" % len(found))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
