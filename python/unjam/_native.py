"""Finds and loads the compiled module `_unjam` (python/bindings, built by CMake).

CMake writes it into BUILD/python/, not into the source tree: several build directories can
coexist and `git status` stays clean. It is looked for in, in order: the directory named by
the environment variable UNJAM_BUILD_DIR (its python/ sub-directory, or itself), then the
repository's build/python/ (the README's build), then this package's own directory (where
`cmake --install` puts it). Rejected: copying the .so into python/unjam/
(a stale module from another build would be imported silently).
"""
import importlib.machinery
import importlib.util
import os
import pathlib
import sys

_REPO = pathlib.Path(__file__).resolve().parents[2]


def _candidates():
    build = os.environ.get("UNJAM_BUILD_DIR")
    dirs = []
    if build:
        dirs += [pathlib.Path(build) / "python", pathlib.Path(build)]
    dirs.append(_REPO / "build" / "python")
    # An installed package (cmake --install) carries its module beside itself.
    dirs.append(pathlib.Path(__file__).resolve().parent)
    return dirs


def _load():
    if "unjam._unjam" in sys.modules:
        return sys.modules["unjam._unjam"]
    searched = []
    for d in _candidates():
        for suffix in importlib.machinery.EXTENSION_SUFFIXES:
            path = d / ("_unjam" + suffix)
            searched.append(str(path))
            if path.exists():
                spec = importlib.util.spec_from_file_location("unjam._unjam", path)
                module = importlib.util.module_from_spec(spec)
                sys.modules["unjam._unjam"] = module
                spec.loader.exec_module(module)
                return module
    raise ImportError("unjam's compiled module _unjam not found (build it with cmake; set "
                      "UNJAM_BUILD_DIR to the build directory); looked for " +
                      ", ".join(searched[:2]) + " ...")


native = _load()
