"""Render engine inputs from the Jinja templates in ``templates/``.

Second line of defence after config validation: every value printed into a deck or script
must be a finite number or a token from a small safe alphabet (file names made by the
workflow), so a stray newline, quote or shell word cannot reach an engine whatever the caller
passes. Undefined names are errors (StrictUndefined), never empty strings.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import numbers
import re
from pathlib import Path

import jinja2
from jinja2 import nodes

from dempipe.atomic import write_text

TEMPLATE_DIR = Path(__file__).resolve().parent.parent / "templates"
SAFE_TOKEN = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.+/-]{0,199}$")


class RenderError(ValueError):
    """A template that cannot be rendered with the values given."""


def _finalize(value):
    """Format one ``{{ expression }}``; refuse anything that is not a number or safe token."""
    if isinstance(value, jinja2.Undefined):
        str(value)  # StrictUndefined raises UndefinedError naming the missing variable
    if isinstance(value, bool):
        raise RenderError(f"boolean {value!r} in a template: pass 0 or 1")
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        if not math.isfinite(value):
            raise RenderError(f"non-finite number {value!r} in a template")
        return repr(float(value))
    if isinstance(value, str) and SAFE_TOKEN.match(value):
        return value
    raise RenderError(f"value {value!r} cannot be rendered: only finite numbers and names made "
                      "of letters, digits and _ . + / - are allowed")


def _environment(directory: Path = TEMPLATE_DIR) -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(directory)),
        undefined=jinja2.StrictUndefined,
        finalize=_finalize,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=False,
    )


def render(template: str, context: dict) -> str:
    """Render ``templates/<template>`` with ``context`` and return the text."""
    try:
        return _environment().get_template(template).render(**context)
    except jinja2.UndefinedError as exc:
        raise RenderError(f"template {template}: {exc}") from None
    except jinja2.TemplateNotFound:
        raise RenderError(f"no template {template} under {TEMPLATE_DIR}") from None


def render_to(template: str, context: dict, out: str | Path) -> str:
    """Render to ``out`` atomically; return the sha256 of the rendered text."""
    text = render(template, context)
    write_text(out, text)
    return sha256_text(text)


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _referenced(env: jinja2.Environment, source: str) -> list[str]:
    """The templates a template's includes and imports may name. A name built while
    rendering may be any template with its constant ends (``"yade/triaxial_" ~ boundary ~
    ".py.j2"``: those of yade/ that start ``triaxial_``)."""
    names = []
    for node in env.parse(source).find_all((nodes.Extends, nodes.Include, nodes.Import,
                                            nodes.FromImport)):
        name = node.template
        if isinstance(name, nodes.Const):
            names.append(name.value)
            continue
        parts = name.nodes if isinstance(name, nodes.Concat) else [name]
        ends = [part.value if isinstance(part, nodes.Const) else "" for part in (parts[0], parts[-1])]
        names += [other for other in env.list_templates()
                  if other.startswith(ends[0]) and other.endswith(ends[1])]
    return names


def template_sources(root: str, directory: Path = TEMPLATE_DIR) -> dict[str, str]:
    """``root`` and every template it includes, at any depth: name -> source text."""
    env = _environment(directory)
    sources, waiting = {}, [root]
    while waiting:
        name = waiting.pop()
        if name in sources:
            continue
        sources[name] = env.loader.get_source(env, name)[0]
        waiting += _referenced(env, sources[name])
    return sources


@functools.lru_cache
def templates_sha256(root: str, directory: Path = TEMPLATE_DIR) -> str:
    """The sha256 of ``root``'s templates (``template_sources``): it changes with any line
    that any of them would render. Read once a process (a plan asks for it at every path)."""
    return sha256_text(json.dumps(template_sources(root, directory), sort_keys=True))
