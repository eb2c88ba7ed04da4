import pytest

from cando_sim.plan import Action, PlanParseError, format_plan, parse_plan


@pytest.mark.parametrize(
    "text, expected",
    [
        ("go(table), pick(cola can), put(cola can), done()",
         [("go", ("table",)), ("pick", ("cola can",)), ("put", ("cola can",)), ("done", ())]),
        ("go(bathroom) off(faucet) done()", [("go", ("bathroom",)), ("off", ("faucet",)), ("done", ())]),
        ("pour(cup) put(coffee jar),  pick(thermos)", [("pour", ("cup",)), ("put", ("coffee jar",)),
                                                      ("pick", ("thermos",))]),
        ("GO( Table );PICK(Cola  Can)\n done( )", [("go", ("table",)), ("pick", ("cola can",)), ("done", ())]),
        ("set(6s), wait(6s), wait()", [("set", ("6s",)), ("wait", ("6s",)), ("wait", ())]),
        ("go(table) -> pick(cup) then done()", [("go", ("table",)), ("pick", ("cup",)), ("done", ())]),
    ],
)  # fmt: skip
def test_parse_tolerates_release_quirks(text, expected):
    plan = parse_plan(text)
    assert [(a.verb, a.args) for a in plan.actions] == expected
    assert not plan.refusal


@pytest.mark.parametrize("text", ["NA.", "NA", " n/a ", "None"])
def test_na_is_the_empty_refusal_plan(text):
    plan = parse_plan(text)
    assert plan.actions == () and plan.refusal
    assert format_plan(plan) == "NA."


@pytest.mark.parametrize(
    "text, token, position",
    [
        ("go(table), grab the cup, done()", "grab", 11),
        ("go(table), pick(cup", "pick(cup", 11),
        ("hello", "hello", 0),
        ("go(table), pick(, ), done()", "pick(, )", 11),
    ],
)
def test_parse_error_names_token_and_position(text, token, position):
    with pytest.raises(PlanParseError) as info:
        parse_plan(text)
    assert info.value.token == token
    assert info.value.position == position
    assert repr(token) in str(info.value)


def test_format_round_trips():
    text = "go(table), pick(cola can), put(cola can), done()"
    assert format_plan(parse_plan(text)) == text
    assert str(Action("wait")) == "wait()"
