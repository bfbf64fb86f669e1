"""`pip install .` as a user runs it, without ParaView (CTest's Python.pip_install, label slow):
a fresh virtual environment over the system's site-packages (numpy, meshio and pytest come from
there), then a plain `pip install SOURCE` with build isolation (scikit-build-core and pybind11
from PyPI; the core and the module are compiled in scikit-build-core's own temporary build
directory, never the shared CMake build's), then the package's pytest suite
(Testing/Python/package) with the environment's python and no PYTHONPATH (so it imports the
installed package) and the console script's --help.

    /usr/bin/python3 test_pip_install.py --source SOURCE --venv VENV [--build-dir BUILD]

pip's own output goes to VENV.log (its tail is printed when pip fails). Exit status 0 when
every step passed; 1 with a one-line reason (and PyPI unreachable is one such reason)."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import tomllib
except ImportError:  # Python < 3.11
    tomllib = None


def say(text):
    print("pip_install: %s" % text, flush=True)


SKIPPED = 77  # (CTest's SKIP_RETURN_CODE for this test)


def fail(text):
    say("FAILED: %s" % text)
    sys.exit(1)


def clean_environment():
    """The caller's environment without what would bend the test: no PYTHONPATH (the build
    tree's package), no scikit-build-core settings (a build-dir among them), no virtual
    environment of the caller's."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PIP_TARGET", "PIP_PREFIX", "PIP_USER",
                        "PIP_NO_BUILD_ISOLATION", "PIP_NO_INDEX")
           and not k.startswith("SKBUILD_")}
    return env


def build_requirements(source):
    """pyproject.toml's [build-system] requires."""
    path = os.path.join(source, "pyproject.toml")
    if tomllib is None:
        return ["scikit-build-core", "pybind11"]
    with open(path, "rb") as f:
        return tomllib.load(f)["build-system"]["requires"]


def run(command, env, log=None, cwd=None, timeout=1800):
    started = time.time()
    if log is None:
        result = subprocess.run(command, env=env, cwd=cwd, timeout=timeout)
    else:
        with open(log, "a") as out:
            out.write("\n$ %s\n" % " ".join(command))
            out.flush()
            result = subprocess.run(command, env=env, cwd=cwd, timeout=timeout, stdout=out, stderr=subprocess.STDOUT)
    return result.returncode, time.time() - started


def tail(path, lines=40):
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-lines:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", required=True, help="the repository's top (pyproject.toml)")
    parser.add_argument("--venv", required=True, help="the virtual environment (recreated)")
    parser.add_argument("--build-dir", help="the shared CMake build, which pip's build must not use")
    args = parser.parse_args()
    source, venv = os.path.abspath(args.source), os.path.abspath(args.venv)
    log = venv + ".log"
    env = clean_environment()
    python, pip = os.path.join(venv, "bin", "python"), [os.path.join(venv, "bin", "python"), "-m", "pip"]
    started = time.time()

    # 1. A fresh virtual environment over the system's packages.
    if os.path.exists(venv):
        shutil.rmtree(venv)
    if os.path.exists(log):
        os.unlink(log)
    code, seconds = run([sys.executable, "-m", "venv", "--system-site-packages", venv], env, log)
    if code:
        fail("%s -m venv --system-site-packages %s: exit status %d (Debian: apt-get install python3-venv); "
             "log %s" % (sys.executable, venv, code, log))
    say("venv %s (%s, system site-packages) in %.1f s" % (venv, sys.executable, seconds))

    # 2. The build requirements from the index: a quick, clear failure when PyPI is unreachable
    #    (pip itself would retry for minutes and then report the first requirement missing).
    requires = build_requirements(source)
    with tempfile.TemporaryDirectory(prefix="pip_install_check.") as scratch:
        code, seconds = run(pip + ["download", "--no-deps", "--only-binary=:all:", "--timeout", "30", "--retries", "1",
                                   "--dest", scratch] + requires, env, log)
    if code:
        # Not the package's failure: a machine without the index cannot run `pip install .`
        # with build isolation at all. CTest reports the test skipped, with the reason.
        reason = [line.strip() for line in tail(log, 15).splitlines() if line.strip()]
        say("SKIPPED: pip cannot fetch the build requirements %s from the package index (PyPI unreachable?): %s; "
            "log %s" % (", ".join(requires), reason[-1] if reason else "exit status %d" % code, log))
        sys.exit(SKIPPED)
    say("build requirements %s fetched in %.1f s" % (", ".join(requires), seconds))

    # 3. pip install SOURCE, with build isolation (the default), verbose into the log.
    code, seconds = run(pip + ["install", "-v", source], env, log)
    if code:
        print(tail(log), end="")
        fail("pip install %s: exit status %d after %.0f s; log %s" % (source, code, seconds, log))
    with open(log, errors="replace") as f:
        text = f.read()
    written = [line.split("written to:", 1)[1].strip() for line in text.splitlines() if "Build files have been written to:" in line]
    if not written:
        fail("pip's log has no CMake 'Build files have been written to:' line (cannot tell where it built); log %s" % log)
    build = os.path.realpath(written[-1])
    say("pip install %s in %.1f s (CMake build directory: %s)" % (source, seconds, written[-1]))
    if args.build_dir and (build + os.sep).startswith(os.path.realpath(args.build_dir) + os.sep):
        fail("pip's build ran in %s, inside the shared build %s" % (build, args.build_dir))
    if (build + os.sep).startswith(source + os.sep):
        fail("pip's build ran in %s, inside the source tree" % build)

    # 4. The installed package, not the build tree's or the source's.
    scratch = tempfile.mkdtemp(prefix="pip_install_run.")
    try:
        where = subprocess.run([python, "-c", "import localremesh, localremesh._core as c; print(localremesh.__file__); "
                                "print(c.__file__)"], env=env, cwd=scratch, capture_output=True, text=True)
        if where.returncode:
            fail("the installed package does not import: %s" % where.stderr.strip().splitlines()[-1:])
        files = where.stdout.split()
        site = os.path.realpath(venv) + os.sep
        if not all(os.path.realpath(f).startswith(site) for f in files):
            fail("localremesh is imported from %s, not from the virtual environment %s" % (files, venv))
        say("imports %s" % files[1])

        # 5. The package's pytest suite on the installed package.
        code, seconds = run([python, "-m", "pytest", "-p", "no:cacheprovider", "-v",
                             os.path.join(source, "Testing", "Python", "package")], env, cwd=scratch)
        if code:
            fail("the package's pytest suite on the installed package: exit status %d" % code)
        say("pytest Testing/Python/package on the installed package in %.1f s" % seconds)

        # 6. The console script.
        script = os.path.join(venv, "bin", "localremesh")
        helped = subprocess.run([script, "--help"], env=env, cwd=scratch, capture_output=True, text=True, timeout=120)
        if helped.returncode or not helped.stdout.startswith("usage: localremesh IN OUT"):
            fail("%s --help: exit status %d: %s" % (script, helped.returncode, (helped.stderr or helped.stdout).strip()[-500:]))
        say("%s --help: %d lines" % (script, len(helped.stdout.splitlines())))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    say("all passed in %.1f s" % (time.time() - started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
