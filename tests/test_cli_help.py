"""``cando --help`` and every subcommand's: a plain one-line description, examples that parse, help on every option."""

from __future__ import annotations

import argparse
import re
import shlex
from pathlib import Path

import pytest

from cando_sim.cli import build_parser, main
from cando_sim.cli_help import EXAMPLES, subcommands

REPO = Path(__file__).resolve().parents[1]
PARSER = build_parser()
COMMANDS = [(" ".join(path), p) for path, p in subcommands(PARSER)]
#: Markup that has no place in plain help: reST literals and roles, Markdown code.
MARKUP = re.compile(r"``|:[a-z]+:`|`")


def _example_commands(epilog: str) -> list[list[str]]:
    """The ``cando ...`` commands of an epilog's examples, as argv lists (environment, pipes and comments cut)."""
    text = epilog.split("examples:", 1)[1].split("\n\n", 1)[0].replace("\\\n", " ")
    out = []
    for line in text.splitlines():
        line = re.split(r"\s{2,}#", line)[0]
        for part in re.split(r"&&|\||>", line):
            words = shlex.split(part)
            while words and re.fullmatch(r"[A-Z_]+=\S*", words[0]):
                words.pop(0)  # CANDO_SCENES=... cando ...
            if words and words[0] == "cando":
                out.append(words[1:])
    return out


@pytest.mark.parametrize(("name", "parser"), COMMANDS, ids=[n or "cando" for n, _ in COMMANDS])
def test_every_command_has_a_plain_description_and_examples(name, parser):
    assert parser.description and "\n" not in parser.description and not MARKUP.search(parser.description)
    assert parser.epilog and parser.epilog.startswith("examples:\n"), name
    assert isinstance(parser.formatter_class, type) and issubclass(
        parser.formatter_class, argparse.RawDescriptionHelpFormatter
    )  # the examples print as written
    commands = _example_commands(parser.epilog)
    assert commands, name
    for argv in commands:
        assert argv[: len(name.split())] == name.split() or not name, (name, argv)


@pytest.mark.parametrize(("name", "parser"), COMMANDS, ids=[n or "cando" for n, _ in COMMANDS])
def test_every_option_has_help(name, parser):
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            assert all(a.help for a in action._choices_actions), name  # each subcommand's line in the list
            continue
        assert action.help and action.help != argparse.SUPPRESS, (name, action.option_strings or action.dest)


def test_every_example_parses():
    for name, parser in COMMANDS:
        for argv in _example_commands(parser.epilog):
            try:
                PARSER.parse_args(argv)
            except SystemExit:
                pytest.fail(f"the example `cando {shlex.join(argv)}` of `cando {name}` does not parse")


def test_top_level_help_starts_with_the_description(capsys):
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("usage: cando")
    assert "Judge plans for household robots" in out and "``" not in out and "examples:" in out


def test_a_subcommand_help_prints_its_examples_as_written(capsys):
    assert main(["validate", "--help"]) == 0
    out = capsys.readouterr().out
    assert "\nexamples:\n" in out
    assert EXAMPLES["validate"].splitlines()[0] in out  # not re-wrapped


def test_the_offline_examples_run():
    # The examples that need neither a model, the release, physics nor a file of your own.
    assert main(["scenes", "--source", "builtin", "--json"]) == 0
    assert main(["show", "builtin/spill_cleanup"]) == 0
    plan = "go(fruit bowl), pick(green pear), go(user), put(green pear), done()"
    assert main(["validate", "builtin/green_pear", "--plan", plan]) == 0
    assert main(["scene", "check", str(REPO / "scenes")]) == 0
