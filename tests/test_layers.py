"""The package's layers (docs/design.md, "Imports between the layers"): no module imports a
layer above its own.

Every module under src/polysusp is parsed with :mod:`ast` (nothing is imported): ``import``
and ``from ... import`` statements anywhere in the file (module level, inside functions,
under ``if TYPE_CHECKING``), relative and absolute, and ``importlib.import_module`` /
``__import__`` calls whose argument is a string literal or ``f"{__name__}.<rest>"``. Module
names computed at run time (``cli.COMMAND_MODULES``) are not seen; they sit in the top layer,
which may import everything anyway.

``from P import n`` is an import of the module ``P.n`` when that module exists, else of ``P``
(``from .. import __version__`` imports the root package ``polysusp``). Imports within a layer
are allowed; between the two packages of layer 4, predict may use the house style of figures
(``figures.style``) and nothing else, and figures imports nothing of predict (it reads the
predictions as a table). There is no list of exceptions: a module that needs an exception is
in the wrong layer, or holds something that belongs lower.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGE = "polysusp"

#: layer number -> (name, the modules and packages in it); a package stands for every module
#: under it. The root package ``polysusp`` (``__init__.py``) stands for itself only: it is
#: the Python interface (``polysusp.simulate`` ..., lazily from api), so it is top, and the
#: layers below take the version from ``polysusp.version`` (base), not from the root.
LAYERS = {
    1: ("base", ("errors", "files", "markup", "case", "config", "preflight", "version", "psd",
                 "stats")),
    2: ("sim", ("sim",)),
    3: ("analysis", ("analysis",)),
    4: ("figures/predict", ("figures", "predict")),
    5: ("top", ("", "cli", "api")),
}
#: within layer 4: what predict may take from figures (the house style of its own figures)
PREDICT_USES_OF_FIGURES = ("figures.style",)


@dataclass(frozen=True)
class Import:
    module: str  # the importing module, e.g. polysusp.figures.snippets
    target: str  # the imported module, e.g. polysusp.predict.validate
    path: str  # the file, relative to the source directory (polysusp/figures/snippets.py)
    line: int
    text: str  # the statement as written

    def where(self) -> str:
        return f"{self.path}:{self.line}"


def module_names(src: Path = SRC) -> dict[str, Path]:
    """Dotted name -> file of every module of the package (``__init__`` is its package)."""
    out = {}
    for path in sorted((src / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(src).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _is_package(path: Path) -> bool:
    return path.name == "__init__.py"


def _resolve_from(module: str, path: Path, level: int, name: str | None) -> str:
    """The absolute name of ``from <level dots><name> import ...`` in ``module``."""
    if level == 0:
        return name or ""
    package = module.split(".") if _is_package(path) else module.split(".")[:-1]
    base = package[: len(package) - (level - 1)]
    return ".".join(base + ([name] if name else []))


def _literal_module(call: ast.Call, module: str) -> str | None:
    """The module named by ``importlib.import_module(...)``/``__import__(...)``, if literal."""
    f = call.func
    fname = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
    if fname not in ("import_module", "__import__") or not call.args:
        return None
    arg = call.args[0]
    if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
        return arg.value
    if isinstance(arg, ast.JoinedStr):  # f"{__name__}.predict"
        text = []
        for v in arg.values:
            if isinstance(v, ast.Constant):
                text.append(str(v.value))
            elif (isinstance(v, ast.FormattedValue) and isinstance(v.value, ast.Name)
                  and v.value.id == "__name__"):
                text.append(module)
            else:
                return None
        return "".join(text)
    return None


def imports(module: str, path: Path, known: set[str], src: Path = SRC) -> list[Import]:
    """Every import of a package module by ``module`` (file ``path`` under ``src``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    lines = path.read_text(encoding="utf-8").splitlines()
    found = []

    def add(node, target):
        if target == PACKAGE or target.startswith(PACKAGE + "."):
            found.append(Import(module, target, path.relative_to(src).as_posix(), node.lineno,
                                lines[node.lineno - 1].strip()))

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                add(node, alias.name)
        elif isinstance(node, ast.ImportFrom):
            base = _resolve_from(module, path, node.level, node.module)
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                add(node, sub if sub in known else base)
        elif isinstance(node, ast.Call):
            target = _literal_module(node, module)
            if target:
                add(node, target)
    return found


def layer_of(name: str) -> int | None:
    """Layer of a module (or package) name, None when no layer holds it."""
    rel = name[len(PACKAGE) + 1:] if name != PACKAGE else ""
    best, best_len = None, -1
    for number, (_, members) in LAYERS.items():
        for m in members:
            if m == "":  # the root package itself, not everything under it
                hit = rel == ""
            else:
                hit = rel == m or rel.startswith(m + ".")
            if hit and len(m) > best_len:
                best, best_len = number, len(m)
    return best


def _label(number: int) -> str:
    return f"layer {number} ({LAYERS[number][0]})"


def all_imports(src: Path = SRC) -> list[Import]:
    names = module_names(src)
    known = set(names)
    return [imp for m, p in names.items() for imp in imports(m, p, known, src)]


def upward_imports(src: Path = SRC) -> list[str]:
    """One line per import of a higher layer: module, file:line, statement, both layers."""
    bad = []
    for imp in all_imports(src):
        have, want = layer_of(imp.module), layer_of(imp.target)
        if have is None or want is None:
            continue  # test_every_module_has_a_layer names these
        if want > have:
            bad.append(f"{imp.module} ({imp.where()}: {imp.text}) imports {imp.target}: "
                       f"{_label(have)} may not import {_label(want)}")
    return bad


def _package(name: str) -> str:
    return ".".join(name.split(".")[:2])


def test_every_module_has_a_layer():
    missing = [f"{m} ({p.relative_to(SRC).as_posix()})" for m, p in module_names().items()
               if layer_of(m) is None]
    assert not missing, ("modules in no layer (add them to LAYERS in tests/test_layers.py and "
                         "to docs/design.md, 'Imports between the layers'):\n" + "\n".join(missing))


def test_no_module_imports_a_layer_above_its_own():
    bad = upward_imports()
    assert not bad, "imports of a higher layer:\n" + "\n".join(bad)


def test_figures_import_nothing_of_predict_and_predict_only_the_style_of_figures():
    bad = []
    for imp in all_imports():
        src, dst = _package(imp.module), _package(imp.target)
        rel = imp.target[len(PACKAGE) + 1:]
        if src == f"{PACKAGE}.figures" and dst == f"{PACKAGE}.predict":
            bad.append(f"{imp.module} ({imp.where()}: {imp.text}) imports {imp.target}: "
                       f"figures (layer 4) may not import predict (layer 4); pass the "
                       f"predictions in as data")
        if (src == f"{PACKAGE}.predict" and dst == f"{PACKAGE}.figures"
                and rel not in PREDICT_USES_OF_FIGURES):
            bad.append(f"{imp.module} ({imp.where()}: {imp.text}) imports {imp.target}: "
                       f"predict (layer 4) may use only {', '.join(PREDICT_USES_OF_FIGURES)} "
                       f"of figures (layer 4)")
    assert not bad, "\n".join(bad)


def test_figures_import_nothing_of_sim():
    """docs/design.md: figures read run files as data, they never import the simulator."""
    bad = [f"{imp.module} ({imp.where()}: {imp.text}) imports {imp.target}: figures (layer 4) "
           f"may not import sim (layer 2)" for imp in all_imports()
           if _package(imp.module) == f"{PACKAGE}.figures"
           and _package(imp.target) == f"{PACKAGE}.sim"]
    assert not bad, "\n".join(bad)


# ------------------------------------------------------------------ the checker itself
@pytest.fixture
def tree(tmp_path):
    """A package ``polysusp`` with one module per layer, to check the checker on."""
    root = tmp_path / PACKAGE

    def write(rel, text=""):
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)

    write("__init__.py", '__version__ = "0"\n')
    for pkg in ("psd", "sim", "analysis", "figures", "predict"):
        write(f"{pkg}/__init__.py")
    write("errors.py")
    write("psd/moments.py", "from ..errors import UserError\n")
    write("sim/box.py", "from ..psd.moments import x\nfrom . import run\n")
    write("sim/run.py")
    write("figures/style.py")
    write("api.py", "from .sim import run\n")
    return tmp_path, write


def test_checker_sees_every_form_of_import(tree):
    src, write = tree
    write("sim/run.py", "def f():\n    from ..analysis import aggregate\n")
    write("analysis/aggregate.py", "import polysusp.figures.style as s\n")
    write("psd/io.py", "import importlib\n\ndef g():\n    return importlib.import_module("
                       "'polysusp.sim.box')\n")
    write("psd/sampling.py", "from .. import __version__\n")
    write("__init__.py", "def __getattr__(name):\n    import importlib\n\n"
                         "    return importlib.import_module(f'{__name__}.api')\n")
    targets = {(i.module, i.target) for i in all_imports(src)}
    assert ("polysusp", "polysusp.api") in targets  # the f-string of the lazy re-export
    assert ("polysusp.sim.box", "polysusp.sim.run") in targets  # from . import <module>
    bad = upward_imports(src)
    text = "\n".join(bad)
    assert len(bad) == 4, text
    assert ("polysusp.sim.run (polysusp/sim/run.py:2: from ..analysis import aggregate) imports "
            "polysusp.analysis.aggregate: layer 2 (sim) may not import layer 3 (analysis)") in bad
    assert "polysusp.analysis.aggregate (polysusp/analysis/aggregate.py:1" in text
    assert "layer 3 (analysis) may not import layer 4 (figures/predict)" in text
    assert "polysusp.psd.io (polysusp/psd/io.py:4" in text and "imports polysusp.sim.box" in text
    # the root package is the top layer: the version comes from it only for the layers above
    assert ("polysusp.psd.sampling (polysusp/psd/sampling.py:1: from .. import __version__) "
            "imports polysusp: layer 1 (base) may not import layer 5 (top)") in bad
    # downward and same-layer imports (api -> sim, sim.box -> psd, sim.box -> sim.run) pass
    assert not any(b.startswith(("polysusp.api ", "polysusp.sim.box ")) for b in bad)


def test_layers_of_names():
    assert layer_of("polysusp") == 5 and layer_of("polysusp.api") == 5
    assert layer_of("polysusp.psd.moments") == 1 and layer_of("polysusp.stats") == 1
    assert layer_of("polysusp.sim.cli") == 2 and layer_of("polysusp.predict.cli") == 4
    assert layer_of("polysusp.newmodule") is None
