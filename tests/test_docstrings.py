# test_docstrings.py - every public object has a numpydoc docstring that documents every parameter
"""The docstring gate, in the manner of python-control's ``docstrings_test.py``.

For every module of the package, every function and class in its
``__all__`` that the module defines (a re-export is checked where it is
defined), and every public method and property of such a class, must have
a numpydoc docstring (parsed by :mod:`numpydoc.docscrape`) whose summary is
one line of at most :data:`SUMMARY_CHARS` characters, and whose Parameters
section names every parameter of the signature (``self`` and ``cls``
excluded; ``*args`` and ``**kwargs`` as ``*args``/``args`` and
``**kwargs``/``kwargs``) and nothing else.  A frozen dataclass documents
its fields in Attributes instead.  One failure message lists every offender
of the package, so that they can all be fixed in one pass.
"""

import dataclasses
import importlib
import inspect
import pkgutil
import warnings

import pytest
from numpydoc.docscrape import NumpyDocString

import optaccel

#: Longest summary line [characters].
SUMMARY_CHARS = 70

#: Modules that are not part of the library's API (``python -m optaccel`` runs the CLI).
SKIPPED_MODULES = {"optaccel.__main__"}


def package_modules():
    """Every module of the package, the package itself first."""
    names = [optaccel.__name__] + [info.name for info in pkgutil.walk_packages(optaccel.__path__, "optaccel.")]
    return [importlib.import_module(name) for name in names if name not in SKIPPED_MODULES]


def _parse(docstring):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an unknown section or a malformed entry is an offence
        return NumpyDocString(docstring)


def _documented_names(doc, section):
    names = set()
    for entry in doc[section]:
        names.update(part.strip() for part in entry.name.split(",") if part.strip())
    return names


def _expected_names(function):
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return None
    expected = {}
    for name, parameter in signature.parameters.items():
        if name in ("self", "cls"):
            continue
        if parameter.kind is parameter.VAR_POSITIONAL:
            expected[name] = {name, "*" + name}
        elif parameter.kind is parameter.VAR_KEYWORD:
            expected[name] = {name, "**" + name}
        else:
            expected[name] = {name}
    return expected


def docstring_problems(obj, *, parameters=True):
    """What is wrong with the docstring of ``obj`` (empty when nothing is)."""
    docstring = inspect.getdoc(obj)
    if not docstring:
        return ["no docstring"]
    try:
        doc = _parse(docstring)
    except Exception as error:  # numpydoc raises ValueError or warns on malformed sections
        return [f"docstring does not parse: {error}"]
    problems = []
    summary = doc["Summary"]
    if len(summary) != 1:
        problems.append(f"summary is {len(summary)} lines, not one")
    elif len(summary[0]) > SUMMARY_CHARS:
        problems.append(f"summary is {len(summary[0])} characters (> {SUMMARY_CHARS}): {summary[0]!r}")
    if not parameters:
        return problems
    expected = _expected_names(obj)
    if expected is None:
        return problems
    documented = _documented_names(doc, "Parameters")
    missing = [name for name, spellings in expected.items() if not spellings & documented]
    allowed = set().union(*expected.values()) if expected else set()
    extra = sorted(documented - allowed)
    if missing:
        problems.append(f"parameters not documented: {', '.join(missing)}")
    if extra:
        problems.append(f"documented but not in the signature: {', '.join(extra)}")
    return problems


def _field_problems(cls):
    """The fields of a dataclass that its Attributes section does not name."""
    doc = _parse(inspect.getdoc(cls) or "")
    documented = _documented_names(doc, "Attributes")
    # private fields (a leading underscore) are implementation, not part of the result's contract
    missing = [field.name for field in dataclasses.fields(cls)
               if field.name not in documented and not field.name.startswith("_")]
    return [f"fields not in Attributes: {', '.join(missing)}"] if missing else []


def class_problems(cls):
    """Offences of a class, its constructor and its public methods and properties, by name."""
    found = {}
    if dataclasses.is_dataclass(cls):
        problems = docstring_problems(cls, parameters=False) + _field_problems(cls)
    elif "__init__" in vars(cls) and not getattr(cls, "_is_protocol", False):
        # the constructor's parameters are documented on the class (numpydoc's convention)
        problems = docstring_problems(cls, parameters=False)
        expected = _expected_names(cls.__init__)
        documented = _documented_names(_parse(inspect.getdoc(cls) or ""), "Parameters")
        missing = [name for name, spellings in (expected or {}).items() if not spellings & documented]
        if missing:
            problems.append(f"constructor parameters not documented: {', '.join(missing)}")
    else:
        problems = docstring_problems(cls, parameters=False)
    if problems:
        found[cls.__qualname__] = problems
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        if isinstance(member, property):
            problems = docstring_problems(member.fget, parameters=False)
        elif isinstance(member, (staticmethod, classmethod)):
            problems = docstring_problems(member.__func__)
        elif inspect.isfunction(member):
            problems = docstring_problems(member)
        else:
            continue
        if problems:
            found[f"{cls.__qualname__}.{name}"] = problems
    return found


def module_problems(module):
    """Offences of the functions and classes a module defines and lists in ``__all__``."""
    found = {}
    for name in getattr(module, "__all__", ()):
        obj = getattr(module, name)
        if getattr(obj, "__module__", None) != module.__name__:
            continue  # a constant, or a re-export checked where it is defined
        if inspect.isclass(obj):
            found.update(class_problems(obj))
        elif callable(obj):
            problems = docstring_problems(obj)
            if problems:
                found[name] = problems
    return found


def test_every_public_object_has_a_complete_numpydoc_docstring():
    """Check every module's public functions, classes, methods and properties at once."""
    report = []
    for module in package_modules():
        for name, problems in module_problems(module).items():
            report.append(f"{module.__name__}.{name}: " + "; ".join(problems))
    assert not report, f"{len(report)} public objects with incomplete docstrings:\n" + "\n".join(report)


def test_every_module_has_a_docstring_and_all():
    """Check that each module says what it holds (docstring) and what it exports (``__all__``)."""
    bad = [module.__name__ for module in package_modules()
           if not (module.__doc__ or "").strip() or not hasattr(module, "__all__")]
    assert not bad, f"modules without a docstring or __all__: {bad}"


# --- the gate itself: it must catch what it is meant to catch -------------------------------


def _documented(theta0, tf, *, vmax=1.0):
    """Something planned.

    Parameters
    ----------
    theta0, tf : float
        Start and duration.
    vmax : float
        Limit.
    """


def _undocumented(theta0, tf, *, vmax=1.0):
    """Something planned.

    Parameters
    ----------
    theta0 : float
        Start.
    amax : float
        Not a parameter.
    """


def _by_reference(theta0, tf, **options):
    """Something planned; the parameters are those of plan."""


def _variadic(*profiles, **options):
    """Profiles side by side.

    Parameters
    ----------
    *profiles : Profile
        The profiles.
    **options
        Passed on.
    """


def _long_summary():
    """A summary line that goes on and on well beyond the seventy characters allowed."""


@dataclasses.dataclass(frozen=True)
class _Result:
    """A result.

    Attributes
    ----------
    a : float
        Acceleration.
    """

    a: float
    vc: float

    @property
    def peak(self):
        """Peak."""
        return self.a

    def sample(self, t):
        """Sample at ``t``."""
        return t


@pytest.mark.parametrize("function, expected", [
    (_documented, []),
    (_variadic, []),
    (_undocumented, ["parameters not documented: tf, vmax", "documented but not in the signature: amax"]),
    (_by_reference, ["parameters not documented: theta0, tf, options"]),
    (_long_summary, ["summary is 78 characters (> 70): 'A summary line that goes on and on well beyond "
                     "the seventy characters allowed.'"]),
], ids=lambda x: getattr(x, "__name__", ""))
def test_gate_finds_what_a_docstring_leaves_out(function, expected):
    """Check the checker on small functions: complete ones pass, each omission is named."""
    assert docstring_problems(function) == expected, function.__name__


def test_gate_checks_dataclass_fields_and_methods():
    """Check that a field missing from Attributes and a method's parameter are both reported."""
    assert class_problems(_Result) == {
        "_Result": ["fields not in Attributes: vc"],
        "_Result.sample": ["parameters not documented: t"],
    }
