"""The Python module's build for pip: CMake builds the target drpack_python (python/CMakeLists.txt)
for the Python that runs pip, and setuptools packs it. The version is the CMake project's."""
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent


def cmake_project_version():
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(drpack VERSION ([0-9.]+)", text).group(1)


class CMakeModule(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class BuildWithCMake(build_ext):
    def build_extension(self, ext):
        build = Path(self.build_temp).resolve() / "cmake"
        subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-G", "Ninja",
                        "-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}",
                        "-DDRPACK_PYTHON=ON", "-DDRPACK_BUILD_TESTS=OFF", "-DDRPACK_BUILD_BENCH=OFF"],
                       check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "drpack_python"], check=True)
        built = next((build / "python").glob("drpack*.so"))
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


Path("build/pip").mkdir(parents=True, exist_ok=True)  # setuptools wants its folders to exist
setup(version=cmake_project_version(),
      ext_modules=[CMakeModule("drpack")],
      cmdclass={"build_ext": BuildWithCMake},
      # setuptools' own build folder apart from CMake's build/ of scripts/build.sh
      options={"build": {"build_base": "build/pip"}, "egg_info": {"egg_base": "build/pip"}},
      zip_safe=False)
