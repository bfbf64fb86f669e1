"""Tests of the package's command localremesh (python/localremesh/cli.py), with plain
python3 and pytest (no ParaView): --help without numpy, a deform-and-remesh run, errors,
Gmsh 4.1 with physical groups, and the hand-over of ParaView's formats to the pvpython
command. LOCALREMESH_TEST_PVPYTHON_COMMAND (<build>/bin/localremesh, set by CTest) runs
that hand-over into the real pvpython command; without it a fake one is used."""
import os
import re
import resource
import shutil
import subprocess
import sys

import numpy as np
import pytest

import kuhn
import localremesh as lr

# ----------------------------------------------------------------------------- the command
def command(*args, env=None, timeout=600, **kwargs):
    """Runs the command; env: variables to set, None values to unset."""
    environment = dict(os.environ)
    for name, value in (env or {}).items():
        if value is None:
            environment.pop(name, None)
        else:
            environment[name] = str(value)
    return subprocess.run([sys.executable, "-m", "localremesh.cli"] + [str(a) for a in args],
                          capture_output=True, text=True, env=environment, timeout=timeout, **kwargs)


def test_help_starts_without_numpy_and_quickly():
    code = ("import sys\nimport localremesh.cli as c\ntry:\n    c.main(['--help'])\nexcept SystemExit:\n    pass\n"
            "print('IMPORTED', 'numpy' in sys.modules, 'meshio' in sys.modules)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert "IMPORTED False False" in result.stdout
    assert "--split-above X" in result.stdout and "--deform-rigid-layers N" in result.stdout
    assert "Default: 1.7." in result.stdout  # the core's default
    cpu = []
    for _ in range(3):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        assert command("--help").returncode == 0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
    assert min(cpu) < 0.3, cpu


def test_command_deforms_and_remeshes(tmp_path):
    meshio = pytest.importorskip("meshio")
    points, tets = kuhn.jittered_block(5)
    d = kuhn.shear(points, 0.8)
    path_in, path_out = tmp_path / "in.vtu", tmp_path / "out.vtu"
    meshio.write(str(path_in), meshio.Mesh(points, [("tetra", tets)], point_data={"D": d}))
    result = command(path_in, path_out, "--deform", "D", "--max-iterations", "3", "--deform-rigid-layers", "1")
    assert result.returncode == 0, result.stderr
    assert re.search(r"in\.vtu -> .*out\.vtu \(vtu\): nodes \d+ -> \d+, tets \d+ -> \d+\. Pseudo-Elastic Deform:",
                     result.stdout), result.stdout
    out = lr.from_meshio(meshio.read(str(path_out)))
    expected = lr.local_remesh(lr.pseudo_elastic_deform(lr.Mesh(points, tets, point_data={"D": d}), "D",
                                                        rigid_layers=1), max_iterations=3)
    np.testing.assert_array_equal(out.points, expected.points)
    np.testing.assert_array_equal(out.tets, expected.tets)
    # the loop goes on with the output
    again = command(path_out, path_out, "-q")
    assert again.returncode == 0 and again.stdout == "", again.stderr


def test_command_errors(tmp_path):
    meshio = pytest.importorskip("meshio")
    result = command(tmp_path / "missing.vtu", tmp_path / "out.vtu")
    assert result.returncode == 1 and "no such file" in result.stderr
    points, tets = kuhn.jittered_block(2)
    path = tmp_path / "with_triangles.vtu"
    meshio.write(str(path), meshio.Mesh(points, [("tetra", tets), ("triangle", kuhn.boundary_faces(tets))]))
    result = command(path, tmp_path / "out.vtu")
    assert result.returncode == 1 and "--drop-other-cells" in result.stderr, result.stderr
    assert command(path, tmp_path / "out.vtu", "--drop-other-cells", "-q").returncode == 0
    result = command(path, tmp_path / "out.vtu", "--drop-other-cells", "--split-above", "1")
    assert result.returncode == 1 and "SplitAbove (1) must be at least twice" in result.stderr
    result = command(path, tmp_path / "out.vtu", "--drop-other-cells", "--deform", "D")
    assert result.returncode == 1 and "has no point array D" in result.stderr
    assert command(path, tmp_path / "out.vtu", "--no-such-option").returncode == 2
    assert command(path, tmp_path / "out.vtu", "--objective", "best").returncode == 2


def test_command_gmsh_41_with_physical_groups(tmp_path):
    meshio = pytest.importorskip("meshio")
    if shutil.which("gmsh") is None:
        pytest.skip("no gmsh")
    geo = tmp_path / "cube.geo"
    geo.write_text(kuhn.meshes.CUBE_GEO.format(size=0.25))
    msh = tmp_path / "cube.msh"
    subprocess.run(["gmsh", "-3", "-nt", "1", "-v", "1", "-format", "msh41", "-o", str(msh), str(geo)], check=True,
                   stdout=subprocess.DEVNULL)
    source = meshio.read(str(msh))
    sheared = source.points.copy()
    sheared[:, 2] += 1.5 * sheared[:, 1]
    source.points = sheared
    meshio.write(str(msh), source, file_format="gmsh")
    result = command(msh, tmp_path / "out.msh", "--drop-other-cells")
    assert result.returncode == 0, result.stderr
    assert "(gmsh)" in result.stdout
    out = meshio.read(str(tmp_path / "out.msh"))
    assert [b.type for b in out.cells] == ["tetra"]
    assert set(np.unique(out.cell_data["gmsh:physical"][0])) == {1}


# ----------------------------------------------------------------------------- ParaView's formats
FAKE_PVPYTHON_COMMAND = """#!{python}
import json, os, sys
with open({record!r}, "w") as f:
    json.dump({{"argv": sys.argv, "threads": os.environ.get("VTK_SMP_MAX_THREADS"),
               "pid": os.getpid()}}, f)
print("the fake pvpython command")
sys.exit(7)
"""


def fake_pvpython_command(directory, name="fake-localremesh"):
    """A program that records its argv (and VTK's thread count) in directory/record.json."""
    path, record = directory / name, directory / "record.json"
    path.write_text(FAKE_PVPYTHON_COMMAND.format(python=sys.executable, record=str(record)))
    path.chmod(0o755)
    return path, record


def read_record(record):
    import json
    return json.loads(record.read_text())


def test_paraview_formats_go_to_the_pvpython_command_with_the_same_arguments(tmp_path):
    fake, record = fake_pvpython_command(tmp_path)
    args = ["in.pvtu", "out.pvtu", "--max-iterations", "3", "--deform", "D", "--plugin", "other.so", "--progress",
            "-q"]
    result = command(*args, env={"LOCALREMESH_PVPYTHON_COMMAND": fake})
    assert result.returncode == 7, result.stderr  # its exit status, its output: the process is the pvpython command's
    assert result.stdout == "the fake pvpython command\n" and result.stderr == ""
    done = read_record(record)
    assert done["argv"] == [str(fake)] + args and done["threads"] is None
    # OUT or --output-format in ParaView's format, any case; this command's own options translated
    for args, expected, threads in (
            (["in.vtu", "out.PVD"], ["in.vtu", "out.PVD"], None),
            (["in.vtm", "out.msh", "--threads", "1", "--drop-other-cells"], ["in.vtm", "out.msh"], "1"),
            (["in.vtu", "out.vtu", "--output-format=pvtu", "--threads=0"], ["in.vtu", "out.vtu", "--output-format=pvtu"],
             None),
            (["--split-above", "2", "a.pvti", "b.vtu"], ["--split-above", "2", "a.pvti", "b.vtu"], None)):
        record.unlink()
        result = command(*args, env={"LOCALREMESH_PVPYTHON_COMMAND": fake})
        assert result.returncode == 7, (args, result.stderr)
        done = read_record(record)
        assert (done["argv"][1:], done["threads"]) == (expected, threads)
    # found on PATH under its name when the variable is not set
    on_path = tmp_path / "bin"
    on_path.mkdir()
    fake, record = fake_pvpython_command(on_path, "localremesh-pvpython")
    result = command("in.pvd", "out.vtu", "--region-array", "none",
                     env={"LOCALREMESH_PVPYTHON_COMMAND": None, "PATH": "%s:%s" % (on_path, os.environ.get("PATH", ""))})
    assert result.returncode == 7, result.stderr
    assert read_record(record)["argv"] == [str(on_path / "localremesh-pvpython"), "in.pvd", "out.vtu", "--region-array",
                                           "none"]


def test_meshio_formats_stay_here(tmp_path):
    fake, record = fake_pvpython_command(tmp_path)
    result = command(tmp_path / "missing.vtu", tmp_path / "out.msh", env={"LOCALREMESH_PVPYTHON_COMMAND": fake})
    assert result.returncode == 1 and "missing.vtu: no such file" in result.stderr
    assert not record.exists()
    assert command("--help", env={"LOCALREMESH_PVPYTHON_COMMAND": fake}).returncode == 0 and not record.exists()


def test_no_pvpython_command_is_a_clear_error(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    result = command("in.pvtu", "out.vtu", env={"LOCALREMESH_PVPYTHON_COMMAND": None, "PATH": empty})
    assert result.returncode == 1 and result.stdout == ""
    assert result.stderr == (
        "localremesh: error: in.pvtu: ParaView's format .pvtu (not meshio's) needs the pvpython command, and none "
        "is found: set LOCALREMESH_PVPYTHON_COMMAND to it (<build>/bin/localremesh) or put localremesh-pvpython on "
        "PATH\n")
    result = command("in.vtu", "out.vtu", "--output-format", "pvtu",
                     env={"LOCALREMESH_PVPYTHON_COMMAND": None, "PATH": empty})
    assert result.returncode == 1 and result.stderr.startswith("localremesh: error: --output-format pvtu: ParaView's")
    result = command("in.pvtu", "out.vtu", env={"LOCALREMESH_PVPYTHON_COMMAND": tmp_path / "nothing"})
    assert result.returncode == 1 and result.stderr == (
        "localremesh: error: LOCALREMESH_PVPYTHON_COMMAND=%s: no such executable file (the pvpython command "
        "<build>/bin/localremesh)\n" % (tmp_path / "nothing"))
    # a command that hands it back (this one, by mistake) is an error, not a loop
    loop = tmp_path / "loop"
    loop.write_text("#!%s\nimport sys\nfrom localremesh.cli import main\nsys.exit(main())\n" % sys.executable)
    loop.chmod(0o755)
    result = command("in.pvtu", "out.vtu", env={"LOCALREMESH_PVPYTHON_COMMAND": loop}, timeout=60)
    assert result.returncode == 1 and "handed the command back" in result.stderr, result.stderr


def test_a_pvtu_through_the_real_pvpython_command(tmp_path):
    meshio = pytest.importorskip("meshio")
    real = os.environ.get("LOCALREMESH_TEST_PVPYTHON_COMMAND")
    if not real:
        pytest.skip("no pvpython command (LOCALREMESH_TEST_PVPYTHON_COMMAND)")
    points, tets = kuhn.jittered_block(4)
    meshio.write(str(tmp_path / "in.vtu"), meshio.Mesh(points, [("tetra", tets)]))
    result = command(tmp_path / "in.vtu", tmp_path / "out.pvtu", "--max-iterations", "2",
                     env={"LOCALREMESH_PVPYTHON_COMMAND": real})
    assert result.returncode == 0, result.stderr
    assert re.search(r"out\.pvtu \(pvtu\): nodes \d+ -> \d+, tets %d -> \d+\." % len(tets), result.stdout), result.stdout
    assert "<PUnstructuredGrid" in (tmp_path / "out.pvtu").read_text()
    # and back: a .pvtu input goes there too
    result = command(tmp_path / "out.pvtu", tmp_path / "again.vtu", "-q", env={"LOCALREMESH_PVPYTHON_COMMAND": real})
    assert result.returncode == 0 and result.stdout == "", result.stderr
    assert len(meshio.read(str(tmp_path / "again.vtu")).points) > 0
