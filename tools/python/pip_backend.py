"""The pip build backend of pyproject.toml: setuptools' own, reading tools/python/setup.py
instead of a setup.py at the root (the top level holds only the project's folders)."""
from setuptools import build_meta as _setuptools


class _Backend(_setuptools._BuildMetaBackend):
    def run_setup(self, setup_script="setup.py"):
        super().run_setup(setup_script="tools/python/setup.py")


_backend = _Backend()
get_requires_for_build_wheel = _backend.get_requires_for_build_wheel
get_requires_for_build_sdist = _backend.get_requires_for_build_sdist
prepare_metadata_for_build_wheel = _backend.prepare_metadata_for_build_wheel
build_wheel = _backend.build_wheel
build_sdist = _backend.build_sdist
