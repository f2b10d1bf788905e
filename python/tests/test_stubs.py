"""The hand-written stubs (.pyi) name what the compiled module has, no more and no less."""
import ast
import pathlib

import bipedgen
from bipedgen import models

PACKAGE = pathlib.Path(bipedgen.__file__).parent


def stub_names(path, scope=None):
    tree = ast.parse(path.read_text())
    body = tree.body
    if scope:
        body = next(n for n in body if isinstance(n, ast.ClassDef) and n.name == scope).body
    names = set()
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
    return {n for n in names if not n.startswith("_") and n not in ("ParamsLike", "GaitLike", "Vector", "ArrayLike")}


def public(module):
    return {n for n in dir(module) if not n.startswith("_")}


def test_the_package_stub_names_the_module():
    compiled = public(bipedgen._bipedgen) - {"models"}
    assert stub_names(PACKAGE / "__init__.pyi") == compiled


def test_the_model_stubs_name_every_function():
    protocol = stub_names(PACKAGE / "models.pyi", "_Model") | stub_names(PACKAGE / "models.pyi", "_ZmpModel")
    for name in models.names:
        assert public(getattr(models, name)) <= protocol, name
    assert public(models.full_ss) == protocol
    assert stub_names(PACKAGE / "models.pyi") - {"Constants"} == public(models)
