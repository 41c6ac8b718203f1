"""docs/cli.md against the command line itself: every command and every option is documented,
every option the page names exists, and no help text loses words to rich's markup.

Which part of docs/cli.md is about a command:

- a section whose heading names only that command (`` `bolero graph run FILE` ``), with its
  sub-sections;
- the section's own text (up to its first sub-heading) when the heading names several
  commands or a group (`` `bolero graph` `` speaks for every ``bolero graph ...`` command,
  the page's title `` `bolero` `` for all of them: the conventions, ``--verbose``);
- a table row whose first cell names the command.

A command is named by a backticked span ``bolero WORDS ...``; the longest run of words that is a
command of the CLI counts.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import typer
from rich.markup import render

from bolero_app.cli import app

DOC = Path(__file__).resolve().parent.parent / "docs" / "cli.md"
_SPAN = re.compile(r"`bolero(?: ([^`]*))?`")
_OPTION = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def command_tree() -> dict[tuple[str, ...], object]:
    """Command path (``("graph", "run")``; ``()`` for ``bolero``) -> click command."""
    root = typer.main.get_command(app)
    found: dict[tuple[str, ...], object] = {}

    def walk(command, path: tuple[str, ...]) -> None:
        found[path] = command
        if hasattr(command, "list_commands"):
            for name in command.list_commands(None):
                walk(command.get_command(None, name), (*path, name))

    walk(root, ())
    return found


COMMANDS = command_tree()
LEAVES = sorted(p for p, c in COMMANDS.items() if not hasattr(c, "list_commands"))


def long_options(path: tuple[str, ...]) -> set[str]:
    """The ``--name`` spellings of a command's options (both of a ``--x/--no-x`` flag)."""
    names = set()
    for param in COMMANDS[path].params:
        if param.param_type_name == "option":
            names.update(o for o in (*param.opts, *param.secondary_opts) if o.startswith("--"))
    return names - {"--help"}


def named_commands(text: str) -> list[tuple[str, ...]]:
    """The commands that the backticked ``bolero ...`` spans of ``text`` name, in order."""
    out = []
    for match in _SPAN.finditer(text):
        words = (match.group(1) or "").split()
        path: tuple[str, ...] = ()
        for word in words:
            if (*path, word) not in COMMANDS:
                break
            path = (*path, word)
        out.append(path)
    return out


@dataclass
class Section:
    level: int
    heading: str
    own: list[str] = field(default_factory=list)  # lines up to the first sub-heading
    all: list[str] = field(default_factory=list)  # lines with the sub-sections


@dataclass
class Doc:
    preamble: str
    sections: list[Section]
    rows: list[str]  # every table row


def parse(text: str) -> Doc:
    preamble: list[str] = []
    sections: list[Section] = []
    open_sections: list[Section] = []
    in_code = False
    for line in text.splitlines():
        if line.startswith("```"):
            in_code = not in_code
        heading = None if in_code else re.match(r"(#+) (.*)", line)
        if heading:
            level = len(heading.group(1))
            open_sections = [s for s in open_sections if s.level < level]
            section = Section(level, heading.group(2))
            sections.append(section)
            open_sections.append(section)
            continue
        if not sections:
            preamble.append(line)
        for section in open_sections:
            section.all.append(line)
        if open_sections:
            open_sections[-1].own.append(line)
    rows = [line for line in text.splitlines() if line.startswith("|")]
    return Doc("\n".join(preamble), sections, rows)


def first_cell(row: str) -> str:
    return row.strip("|").split("|")[0]


def text_about(doc: Doc, path: tuple[str, ...]) -> str:
    """Everything docs/cli.md says about one command (see the module docstring)."""
    parts = [doc.preamble]
    for section in doc.sections:
        named = named_commands(section.heading)
        if named == [path] and path in LEAVES:
            parts.append("\n".join(section.all))
        elif any(path[:len(n)] == n for n in named):
            parts.append("\n".join(section.own))
    parts += [row for row in doc.rows if named_commands(first_cell(row))[:1] == [path]]
    return "\n".join(parts)


@pytest.fixture(scope="module")
def doc() -> Doc:
    return parse(DOC.read_text(encoding="utf-8"))


# ------------------------------------------------------------------------------ the checks
def test_the_cli_has_the_commands_this_test_expects():
    assert ("graph", "run") in LEAVES and ("evolve",) in LEAVES and len(LEAVES) >= 20


@pytest.mark.parametrize("path", LEAVES, ids=" ".join)
def test_every_command_is_documented(doc, path):
    named = {p for s in doc.sections for p in named_commands(s.heading)}
    named |= {p for row in doc.rows for p in named_commands(first_cell(row))[:1]}
    assert path in named, f"docs/cli.md has no heading or table row for bolero {' '.join(path)}"


@pytest.mark.parametrize("path", [(), *LEAVES], ids=lambda p: " ".join(p) or "bolero")
def test_every_option_is_documented(doc, path):
    text = text_about(doc, path)
    missing = sorted(o for o in long_options(path)
                     if not re.search(rf"(?<![\w-]){re.escape(o)}(?![\w-])", text)
                     and not o.startswith("--no-"))
    assert not missing, f"docs/cli.md does not document {missing} of bolero {' '.join(path)}"


def test_every_option_the_page_names_for_a_command_exists(doc):
    """Options in a command's syntax (a heading, a row's first cell) and in the option
    tables of its own section belong to that command."""
    wrong = []
    claims: list[tuple[tuple[str, ...], str]] = []
    for section in doc.sections:
        named = named_commands(section.heading)
        for span_path, span in zip(named, _SPAN.findall(section.heading), strict=True):
            claims.append((span_path, span))
        if len(named) == 1 and named[0] in LEAVES:
            header = None
            for line in section.own:
                if not line.startswith("|"):
                    header = None
                    continue
                if header is None:
                    header = first_cell(line).strip()
                elif header == "option":
                    claims.append((named[0], first_cell(line)))
    for row in doc.rows:
        named = named_commands(first_cell(row))
        if named:
            claims.append((named[0], _SPAN.search(first_cell(row)).group(1) or ""))
    for path, text in claims:
        for option in _OPTION.findall(text):
            if option not in long_options(path):
                wrong.append(f"bolero {' '.join(path)} {option}")
    assert not wrong, f"docs/cli.md names options that do not exist: {wrong}"


@pytest.mark.parametrize("path", sorted(COMMANDS), ids=lambda p: " ".join(p) or "bolero")
def test_help_texts_survive_rich_markup(path):
    """``[default: x]`` in a help string is a markup tag to rich, which drops it silently;
    a default that is not a value goes in ``show_default`` instead."""
    command = COMMANDS[path]
    texts = [command.help or ""] + [getattr(p, "help", None) or "" for p in command.params]
    lost = [t for t in texts if render(t).plain != t]
    assert not lost, f"bolero {' '.join(path)}: rich would print these differently: {lost}"


def test_the_parser_finds_what_the_checks_rely_on():
    doc = parse("# The `bolero` command line\nintro `bolero --verbose`\n"
                "## `bolero graph`\n--search-path\n### `bolero graph run FILE`\n| option | meaning |\n|---|---|\n"
                "| `--steps N` | steps |\n```\n# not a heading\n```\n"
                "## Other\n| `bolero eval GRAPH --json` | score |\n")
    assert [s.heading for s in doc.sections] == ["The `bolero` command line", "`bolero graph`",
                                                 "`bolero graph run FILE`", "Other"]
    run_text = text_about(doc, ("graph", "run"))
    assert "--search-path" in run_text and "--steps" in run_text and "# not a heading" in run_text
    assert "--steps" not in text_about(doc, ("graph", "dot"))
    assert "--json" in text_about(doc, ("eval",)) and "--verbose" in text_about(doc, ())
    assert named_commands("`bolero plot gait GRAPH_OR_RUN -o OUT`") == [("plot", "gait")]
