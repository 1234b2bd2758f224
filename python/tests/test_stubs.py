"""The type stubs name exactly what the extension module has, so editors
complete and check what exists."""

import ast
import pathlib

import benchdragon
import benchdragon._benchdragon as native

STUB = pathlib.Path(benchdragon.__file__).with_name("__init__.pyi")


def stub_tree() -> ast.Module:
    assert STUB.is_file(), f"{STUB}: the stubs are not installed with the package"
    return ast.parse(STUB.read_text())


def public(names) -> set[str]:
    return {n for n in names if not n.startswith("_")}


def test_the_stubs_list_every_public_name_and_only_those():
    tree = stub_tree()
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    stubbed |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    typed_dicts = {"Comparison", "Sweep"}  # stub-only types of returned dicts
    assert stubbed - typed_dicts == public(dir(native))
    assert set(benchdragon.__all__) == stubbed - typed_dicts


def test_the_stubs_list_every_method_and_property_of_each_class():
    tree = stub_tree()
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and hasattr(native, node.name) and node.name != "SceneError":
            stubbed = {m.name for m in node.body if isinstance(m, ast.FunctionDef)}
            assert stubbed == public(dir(getattr(native, node.name))), node.name


def test_every_function_and_method_has_a_docstring():
    for name in public(dir(native)):
        obj = getattr(native, name)
        if callable(obj):
            assert obj.__doc__, name
        if isinstance(obj, type):
            for member in public(vars(obj)):
                assert getattr(obj, member).__doc__, f"{name}.{member}"
