"""The help text of the ``cando`` command: one plain line describing each subcommand, and its examples.

The parsers are built where their commands live (``cando_sim.cli``, ``physics/cli.py``,
``render/cli.py``, ``evaluation/cli.py``, ...); :func:`finish_help` then walks the finished
parser once and gives every subcommand a description (where its module set none) and an
epilog of examples, printed as written. ``tests/test_cli_help.py`` holds every subcommand
and every option to having help, and runs the examples that need neither a model nor physics.
The docs' CLI reference page is generated from the same parser (``docs/hooks/cli_reference.py``).
"""

from __future__ import annotations

import argparse

__all__ = ["DESCRIPTION", "EPILOG", "DESCRIPTIONS", "EXAMPLES", "finish_help", "subcommands"]

#: The top-level ``cando --help`` description.
DESCRIPTION = "Judge plans for household robots symbolically and in MuJoCo physics (the cando-sim benchmark)."

#: The top-level epilog: a first session, the exit codes and where the docs are.
EPILOG = """\
examples:
  cando scenes --source builtin                    # the 49 built-in scenes
  cando show builtin/green_pear                    # one scene: instruction, states, reference plan
  cando plan builtin/green_pear                    # the A* engine's shortest plan
  cando run builtin/green_pear --engine astar      # that plan in physics: both verdicts
  cando eval --planner reference,astar --scenes builtin --out results/builtin.sqlite
  cando report results/builtin.sqlite --out results/builtin-report

Every command takes --json. Exit codes: 0 success or a valid plan, 1 an invalid plan
(or no plan found), 2 a usage or input error. "cando COMMAND --help" shows each
command's options and examples; the docs (mkdocs serve, in docs/) say more."""

#: One line for each subcommand whose module gives no description, by command path.
DESCRIPTIONS = {
    "scenes": "List the scenes of a source: the Can-Do release, the built-in scenes, your scene files, or all.",
    "show": "Show one scene: its instruction, locations, objects, initial and goal states, and reference plan.",
    "validate": "Validate a plan symbolically against a scene: valid only if every action applies and the goal holds.",
    "plan": "Plan for a scene with the optimal A* engine, or with a planner (a model, a baseline, your own).",
    "stats": "Count scenes by category and aspect, check the reference plans, and histogram the A* plan lengths.",
    "scene": "Work with scene files (format cando-scene/1).",
    "data": "Manage the local copy of the Can-Do release.",
    "data fetch": "Download the Can-Do release (its data page and images), verified and resumable.",
}

#: The examples of every subcommand, by command path; printed under "examples:" as written.
EXAMPLES = {
    "scenes": """\
  cando scenes --source builtin
  cando scenes --source cando --json > release.json
  CANDO_SCENES=./my_scenes cando scenes --source user""",
    "show": """\
  cando show builtin/spill_cleanup
  cando show 70 --json                     # cando/70: the release's row 70
  cando show my_scene.yaml                 # a scene file anywhere: user/my_scene""",
    "validate": """\
  cando validate builtin/green_pear --plan "go(fruit bowl), pick(green pear), go(user), put(green pear), done()"
  cando validate builtin/green_pear --plan @answer.txt --raw      # a model's raw answer
  echo "go(user), done()" | cando validate builtin/green_pear --plan - --validator both""",
    "plan": """\
  cando plan builtin/spill_cleanup                                # A*: the shortest valid plan
  cando plan cando/4 --planner direct --model openai:gpt-4o
  cando plan cando/4 --planner cot --model vllm:Qwen/Qwen2.5-VL-7B-Instruct   # a local vLLM server
  cando plan cando/4 --planner direct --model ollama:llava:13b --base-url http://gpu-box:11434/v1
  cando plan cando/4 --planner rap --model gemini:gemini-1.5-pro --option iterations=20
  PYTHONPATH=examples cando plan builtin/turn_off_stove --planner my_planner:BudgetPlanner""",
    "stats": """\
  cando stats --source builtin --no-engine
  cando stats                               # the 400 release scenes, with A* plan lengths""",
    "scene": """\
  cando scene check scenes/
  cando scene check my_scenes/*.yaml""",
    "scene check": """\
  cando scene check scenes/
  cando scene check my_scene.yaml other_scenes/ --json""",
    "render": """\
  cando render builtin/spill_cleanup --out renders/
  cando render cando/4 --views overview,locations,robot --size 640x480 --kinds rgb,depth,seg,marks --out renders/
  cando render --contact-sheet 16 --fast --out sheet/""",
    "run": """\
  cando run builtin/green_pear --engine astar
  cando run cando/4 --reference --seed 1
  cando run builtin/pantry_shelves --reference --robot ideal   # the upper-bound robot, not Stretch 3
  cando run builtin/green_pear --plan "go(fruit bowl), pick(green pear), go(user), put(green pear), done()" \\
            --video runs/green_pear.mp4        # H.264, and runs/green_pear.last.png""",
    "eval": """\
  cando eval --planner reference --planner astar --scenes builtin --physics --workers 2 --out results/builtin.sqlite
  cando eval --planner direct --model openai:gpt-4o --scenes cando:safety --out results/gpt4o.sqlite
  cando eval --planner astar --scenes builtin --robot ideal --out results/ideal.sqlite   # robot limits aside
  cando eval --planner direct --model llamacpp:local --scenes builtin --out results/local.sqlite  # no key
  cando eval --plans plans.jsonl --out results/plans.sqlite --video
  cando eval --planner astar --scenes cando --backend ray --address auto --out results/astar.sqlite""",
    "report": """\
  cando report results/builtin.sqlite --out results/builtin-report
  cando report results/a.sqlite results/b.sqlite --out results/ab-report --price openai:gpt-4o=2.5,10""",
    "reproduce": """\
  cando reproduce paper --model openai:gpt-4o --out runs/paper --dry-run     # calls and tokens, then stop
  cando reproduce paper --model openai:gpt-4o --model anthropic:claude-3-opus-20240229 --out runs/paper""",
    "data": """\
  cando data fetch
  cando data fetch --dest ~/data/cando && export CANDO_DATA=~/data/cando""",
    "data fetch": """\
  cando data fetch                                        # into ~/.cache/cando-sim/release
  cando data fetch --dest ~/data/cando
  cando data fetch --source https://embodied-planning.github.io --dest ~/data/cando""",
}


def subcommands(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()):
    """Yields ``(path, parser)`` for ``parser`` and every subcommand below it, depth first.

    Args:
        parser: the ``cando`` parser (or any parser with subparsers).
        path: the command path of ``parser`` (``()`` for ``cando`` itself).
    """
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from subcommands(sub, (*path, name))


def finish_help(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Gives ``cando`` and each subcommand its description and examples; returns ``parser``.

    A module's own description stays; an epilog a module wrote (``cando judge``'s) is kept,
    with its examples.
    """
    for path, p in subcommands(parser):
        key = " ".join(path)
        if not path:
            p.description, p.epilog = DESCRIPTION, EPILOG
        else:
            p.description = p.description or DESCRIPTIONS.get(key)
            if not p.epilog and key in EXAMPLES:
                p.epilog = "examples:\n" + EXAMPLES[key]
        p.formatter_class = argparse.RawDescriptionHelpFormatter
    return parser
