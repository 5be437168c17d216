"""Results as frozen dataclasses and their JSON form, one convention for every
result file (the bench's bench.json, the experiments' experiments.json).

- to_json(x): a dataclass becomes an object of its fields (a field made with
  omit() is left out when it is None), dicts and lists recursively;
- from_json(cls, d, **conv): cls from the keys of d that are its fields (a field
  with a default may be absent; keys that are no field are not read), `conv`
  converting some of them (nested dataclasses).  A renamed or missing number
  fails here, by name, not in a template.
"""
from __future__ import annotations

import dataclasses
from dataclasses import field


def omit(default=None):
    """An optional field: left out of the JSON when it is None."""
    return field(default=default, metadata={"omit_none": True})


def to_json(x):
    """The JSON form: dataclasses as objects of their fields (optional ones left out when None)."""
    if dataclasses.is_dataclass(x):
        return {f.name: to_json(getattr(x, f.name)) for f in dataclasses.fields(x)
                if not f.metadata.get("omit")
                and not (f.metadata.get("omit_none") and getattr(x, f.name) is None)}
    if isinstance(x, dict):
        return {k: to_json(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [to_json(v) for v in x]
    return x


def from_json(cls, d: dict, **conv):
    """cls from the keys of d that are its fields; conv[name](value) converts a field."""
    kw = {}
    for f in dataclasses.fields(cls):
        if f.name in d:
            kw[f.name] = conv[f.name](d[f.name]) if f.name in conv else d[f.name]
    missing = [f.name for f in dataclasses.fields(cls) if f.name not in kw
               and f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
    if missing:
        raise KeyError(f"{cls.__name__}: {', '.join(missing)} missing in the results")
    return cls(**kw)
