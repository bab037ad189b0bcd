"""Builds the _scoretrack extension with the project's CMake build (option SCORETRACK_PYTHON)."""

import os
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


def _progress_stream():
    """Where CMake's progress goes: pip captures a build's output (shown with -v), so a terminal, when
    there is one, gets it directly."""
    try:
        return open("/dev/tty", "w", buffering=1)
    except OSError:
        return None


def _run(command, tty):
    if tty is None:
        subprocess.run(command, check=True)
        return
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as p:
        for line in p.stdout:
            sys.stdout.write(line)
            tty.write(line)
    if p.returncode:
        raise subprocess.CalledProcessError(p.returncode, command)


def _cache_entries(cache: Path) -> dict:
    entries = {}
    for line in cache.read_text(errors="replace").splitlines():
        if line.startswith(("//", "#")) or "=" not in line:
            continue
        key, _, value = line.partition("=")
        entries[key.partition(":")[0]] = value
    return entries


def _reusable_build_dir():
    """build/ of this checkout (scripts/build.sh's and demo.sh's tree) when it is a plain Release tree of
    this source: the library is position-independent in every tree, so the module links the objects
    already there and only python/src/*.cpp is compiled. SCORETRACK_PIP_REUSE_BUILD=0 turns this off."""
    if os.environ.get("SCORETRACK_PIP_REUSE_BUILD", "1") == "0":
        return None
    build_dir = ROOT / "build"
    cache = build_dir / "CMakeCache.txt"
    if not cache.exists():
        return None
    e = _cache_entries(cache)
    same_source = Path(e.get("CMAKE_HOME_DIRECTORY", "/nonexistent")).resolve() == ROOT
    plain = (e.get("CMAKE_BUILD_TYPE") == "Release" and e.get("SCORETRACK_SANITIZE", "OFF") == "OFF"
             and e.get("SCORETRACK_FUZZ", "OFF") == "OFF" and not e.get("CMAKE_CXX_FLAGS", "").strip())
    return build_dir if same_source and plain else None


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        # SCORETRACK_CMAKE_BUILD_DIR reuses a configured build tree (scripts/test.sh builds the module and
        # the CLI there first): nothing is compiled twice. Otherwise build/ when it is a Release tree of this
        # checkout (demo.sh's), else a Release tree under build-pip/, kept between installs.
        given = os.environ.get("SCORETRACK_CMAKE_BUILD_DIR")
        reused = None if given else _reusable_build_dir()
        if given:
            build_dir = Path(given).resolve()
        elif reused:
            build_dir = reused
        else:
            build_dir = Path(self.build_temp).resolve() / "cmake"
        target = Path(self.get_ext_fullpath(ext.name)).resolve()
        tty = _progress_stream()
        if tty:
            tty.write(f"scoretrack: building the extension and the CLI in {build_dir}\n")
        cache = build_dir / "CMakeCache.txt"
        if not cache.exists():
            configure = [
                "cmake", "-S", str(ROOT), "-B", str(build_dir),
                "-DCMAKE_BUILD_TYPE=Release",
                "-DSCORETRACK_PYTHON=ON",
                "-DSCORETRACK_BUILD_TESTS=OFF",
                "-DSCORETRACK_BUILD_BENCH=OFF",
                # The interpreter running the build, whatever its path.
                f"-DPython_EXECUTABLE={sys.executable}",
            ]
            _run(configure, tty)
        elif _cache_entries(cache).get("SCORETRACK_PYTHON", "OFF") != "ON" or reused:
            # A tree configured without the module (or build/, whose interpreter may be another): the
            # module is added; the library's objects stay.
            _run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DSCORETRACK_PYTHON=ON",
                  f"-DPython_EXECUTABLE={sys.executable}"], tty)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        _run(["cmake", "--build", str(build_dir), "--target", "_scoretrack", "scoretrack",
              "scoretrack_completion", "-j", jobs], tty)
        built = next((build_dir / "python" / "scoretrack").glob("_scoretrack*.so"))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))
        # The CLI, the presets and the plotting scripts, laid out as `cmake --install` lays out a prefix:
        # the `scoretrack` console script and `python3 -m scoretrack` run this binary.
        prefix = target.parent / "_prefix"
        _run(["cmake", "--install", str(build_dir), "--prefix", str(prefix)], tty)
        if tty:
            tty.close()


class BuildPy(build_py):
    # scripts/render_curves.py (the CLI's `eval --render-curves`) goes into the package as
    # scoretrack._render_curves, for TrackingEval.main(render_curves=True), with the interpreter rule it
    # imports as scoretrack._plotting_interpreter: one copy of the plotting code.
    def run(self) -> None:
        super().run()
        package = Path(self.build_lib) / "scoretrack"
        package.mkdir(parents=True, exist_ok=True)
        for source, name in (("render_curves.py", "_render_curves.py"),
                             ("plotting_interpreter.py", "_plotting_interpreter.py")):
            self.copy_file(str(ROOT / "scripts" / source), str(package / name))


setup(
    packages=["scoretrack"],
    package_dir={"": "python"},
    package_data={"scoretrack": ["py.typed", "*.pyi"]},
    ext_modules=[CMakeExtension("scoretrack._scoretrack")],
    cmdclass={"build_ext": CMakeBuild, "build_py": BuildPy},
    # Not build/: that is the CLI's build directory.
    options={"build": {"build_base": "build-pip"}},
    zip_safe=False,
)
