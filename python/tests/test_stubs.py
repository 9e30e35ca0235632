"""The type stubs and docstrings describe the functions as they are (help() and editors read them)."""

import ast
import inspect
import os

import dctsync
import dctsync.config


def stub_functions(module):
    path = os.path.join(os.path.dirname(module.__file__), os.path.basename(module.__file__).replace(".py", ".pyi"))
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read())
    return {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}


def parameters(node):
    a = node.args
    return [p.arg for p in a.args] + ["*"] * bool(a.kwonlyargs) + [p.arg for p in a.kwonlyargs]


def runtime_parameters(function):
    names, star = [], False
    for p in inspect.signature(function).parameters.values():
        if p.kind is p.KEYWORD_ONLY and not star:
            names.append("*")
            star = True
        names.append(p.name)
    return names


def test_every_public_function_has_a_stub_with_its_parameters_and_a_docstring():
    for module in (dctsync, dctsync.config):
        stubs = stub_functions(module)
        public = [n for n, f in vars(module).items()
                  if inspect.isfunction(f) and not n.startswith("_") and f.__module__ == module.__name__]
        assert public
        for name in public:
            function = getattr(module, name)
            assert name in stubs, f"{module.__name__}.{name} has no stub"
            assert parameters(stubs[name]) == runtime_parameters(function), name
            assert function.__doc__ and len(function.__doc__.strip()) > 20, name


def test_input_error_is_a_value_error_with_the_four_parts():
    e = dctsync.InputError("x: plant.fork.mass_kg = -0.4 kg; must be > 0", "plant.fork.mass_kg", "-0.4", "kg", "must be > 0")
    assert isinstance(e, ValueError)
    assert (e.field, e.value, e.unit, e.rule) == ("plant.fork.mass_kg", "-0.4", "kg", "must be > 0")
