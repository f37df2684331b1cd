"""Builds the MatterSim, emnav and emnav_agent extension modules with the project's CMake build and packs
them into a wheel (pip install --no-build-isolation . from the repository root).
The CMake build folder is build-python/ at the root, or EMNAV_CMAKE_BUILD_DIR (an existing
build, e.g. tools/test.sh's build/, is reused as it is: only the two module targets are built)."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(os.path.abspath(__file__)).resolve().parents[2]
BUILD = Path(os.environ.get("EMNAV_CMAKE_BUILD_DIR", ROOT / "build-python")).resolve()


class CMakeExtension(Extension):
    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not (BUILD / "CMakeCache.txt").exists():
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython3_EXECUTABLE={sys.executable}", *generator], check=True)
        subprocess.run(["cmake", "--build", str(BUILD), "--target", ext.target, "-j", str(os.cpu_count() or 2)],
                       check=True)
        built = sorted((BUILD / "python").glob(ext.name + ".*.so"))
        if not built:
            sys.exit(f"emnav: error: {BUILD / 'python'}: the build made no {ext.name} module")
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], dest)


scratch = BUILD / "setuptools"
scratch.mkdir(parents=True, exist_ok=True)
setup(
    name="emnav",
    version="0.1.0",
    description="emnav: a headless indoor navigation simulator (scenes, rendering, nav graphs, metrics) "
                "and a MatterSim-compatible Simulator",
    python_requires=">=3.9",
    install_requires=["numpy"],
    ext_modules=[CMakeExtension("MatterSim", "MatterSim"), CMakeExtension("emnav", "emnav_python"),
                 CMakeExtension("emnav_agent", "emnav_agent_python")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(scratch / "build")}, "egg_info": {"egg_base": str(scratch)}},
    zip_safe=False,
)
