"""The package's shape: the compiled module's stub names what it has, help() explains it."""

import ast
import pathlib

import flightsim
from flightsim import _flightsim


def stub_names(node):
    return {n.name for n in node.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}


def test_the_stub_names_exactly_what_the_compiled_module_has():
    stub = ast.parse((pathlib.Path(_flightsim.__file__).parent / "_flightsim.pyi").read_text())
    public = {n for n in dir(_flightsim) if not n.startswith("_")}
    assert stub_names(stub) == public
    for cls in (n for n in stub.body if isinstance(n, ast.ClassDef)):
        members = {n for n in dir(getattr(_flightsim, cls.name)) if not n.startswith("_")}
        exceptions = {"args", "with_traceback", "add_note"}
        assert stub_names(cls) == members - exceptions, cls.name


def test_every_public_name_has_a_docstring():
    for name in flightsim.__all__:
        assert getattr(flightsim, name).__doc__, name


def test_every_public_method_and_property_of_the_classes_has_a_docstring():
    classes = [getattr(flightsim, name) for name in flightsim.__all__]
    for cls in (c for c in classes if isinstance(c, type)):
        for name in (n for n in dir(cls) if not n.startswith("_")):
            member = getattr(cls, name)
            if callable(member) or isinstance(member, property):
                assert member.__doc__, f"{cls.__name__}.{name}"
