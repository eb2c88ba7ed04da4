"""Reading plans and states out of model text: the parser lives in :mod:`cando_sim.answers`.

It moved there so that the command line (``cando validate --plan ... --raw``) reads a raw
answer exactly as the planners do, without ``cando_sim`` importing ``policies``.
"""

from cando_sim.answers import (
    PlanParse,
    StateParse,
    extract_actions,
    find_state_section,
    parse_plan_output,
    parse_state_block,
    parse_states,
    unknown_names,
)

__all__ = [
    "PlanParse",
    "StateParse",
    "extract_actions",
    "parse_plan_output",
    "parse_state_block",
    "find_state_section",
    "parse_states",
    "unknown_names",
]
