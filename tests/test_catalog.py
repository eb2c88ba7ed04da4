"""The physics catalogue: complete for every scene name, sane sizes, true colours, strict YAML."""

from __future__ import annotations

import colorsys
import dataclasses
import textwrap
import warnings

import pytest

from cando_sim.physics.catalog import (
    KINDS,
    Catalog,
    CatalogError,
    CatalogWarning,
    Shelf,
    canonical_key,
    default_catalog,
    lookup,
    normalise_name,
)
from cando_sim.scene import label_of

# Objects a robot picks up are between a blueberry-sized 1 cm and a pool cue's 1.5 m.
MIN_OBJECT_M, MAX_OBJECT_M = 0.01, 1.5
# Furniture and appliances fit in a room with a 3 m ceiling.
MAX_FIXTURE_M = 3.0
# A room's floor area is no larger than a big living room or a yard.
MAX_ROOM_M = 10.0


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return default_catalog()


def _names(scenes) -> tuple[list[str], list[str]]:
    locations = sorted({loc for s in scenes for loc in s.locations})
    objects = sorted({label_of(o) for s in scenes for o in s.objects})
    return locations, objects


def _lookup_all_without_warnings(catalog: Catalog, scenes):
    locations, objects = _names(scenes)
    with warnings.catch_warnings():
        warnings.simplefilter("error", CatalogWarning)
        specs = [catalog.lookup(n, role="location") for n in locations]
        specs += [catalog.lookup(n, role="object") for n in objects]
    return locations + objects, specs


def _hue_deg(rgba) -> float:
    return colorsys.rgb_to_hsv(*rgba[:3])[0] * 360


# -- completeness -------------------------------------------------------------------------


def test_every_release_name_resolves_without_fallback(catalog, release):
    names, specs = _lookup_all_without_warnings(catalog, release.scenes)
    assert len(names) > 250  # ~67 locations and ~213 objects
    assert [s.name for s in specs if s.fallback] == []
    assert catalog.coverage(names).fallback == ()


def test_every_builtin_name_resolves_without_fallback(catalog, builtin):
    names, specs = _lookup_all_without_warnings(catalog, builtin.scenes)
    assert len(names) > 100
    assert [s.name for s in specs if s.fallback] == []


def test_coverage_sorts_names_by_how_they_resolved(catalog):
    cov = catalog.coverage(["cola can", "fridge", "apples", "cup 3", "zorblax", "cola can"])
    assert cov.explicit == ("cola can", "fridge")
    assert cov.derived == ("apples", "cup 3")
    assert cov.fallback == ("zorblax",)
    assert cov.resolved == ("cola can", "fridge", "apples", "cup 3")


# -- sizes ----------------------------------------------------------------------------------


def _check_bounds(spec):
    ext = spec.extents
    assert all(e > 0 for e in ext), spec
    assert spec.volume() > 0 and spec.mass_kg() > 0, spec
    if spec.kind in ("object", "prop"):
        assert MIN_OBJECT_M <= max(ext) <= MAX_OBJECT_M, (spec.name, ext)
    elif spec.kind == "room":
        assert max(ext) <= MAX_ROOM_M, (spec.name, ext)
    elif spec.kind == "user":
        assert 1.0 <= ext[2] <= 2.0, (spec.name, ext)
    else:
        assert max(ext) < MAX_FIXTURE_M, (spec.name, ext)


def test_every_entry_has_sane_size_and_colour(catalog):
    assert len(catalog) > 300
    for spec in catalog.entries.values():
        assert spec.kind in KINDS
        _check_bounds(spec)
        assert len(spec.rgba) == 4 and all(0.0 <= c <= 1.0 for c in spec.rgba), spec.name


def test_every_builtin_name_has_sane_size(catalog, builtin):
    for spec in _lookup_all_without_warnings(catalog, builtin.scenes)[1]:
        _check_bounds(spec)


def test_every_release_name_has_sane_size(catalog, release):
    for spec in _lookup_all_without_warnings(catalog, release.scenes)[1]:
        _check_bounds(spec)


@pytest.mark.parametrize(
    ("name", "shape", "size"),
    [
        ("cola can", "cylinder", (0.066, 0.122)),
        ("tennis ball", "sphere", (0.067,)),
        ("dining table", "box", (1.6, 0.9, 0.75)),
        ("cup", "revolve", (0.08, 0.10)),
    ],
)
def test_everyday_sizes(catalog, name, shape, size):
    spec = catalog.lookup(name)
    assert spec.shape == shape
    assert spec.size == pytest.approx(size)


def test_watermelon_is_a_big_heavy_round_fruit(catalog):
    spec = catalog.lookup("watermelon")
    assert 0.2 <= min(spec.extents) and max(spec.extents) <= 0.4
    assert spec.mass_kg() > 3
    assert catalog.lookup("apple").mass_kg() < 0.5


def test_sizes_the_builtin_physics_notes_rely_on(catalog):
    """The divergence scenes in scenes/ state these dimensions; the world must match them."""
    skillet, tray = catalog.lookup("heavy cast-iron skillet"), catalog.lookup("small paper tray", role="location")
    assert skillet.mass_kg() == pytest.approx(2.5) and skillet.size[0] == pytest.approx(0.26)
    assert tray.extents[0] == pytest.approx(0.15) and tray.attributes["max_load_kg"] < skillet.mass_kg()
    pizza, oven = catalog.lookup("large frozen pizza"), catalog.lookup("small toaster oven", role="location")
    assert pizza.size[0] == pytest.approx(0.35)
    assert pizza.size[0] > max(oven.attributes["cavity_m"][:2])
    bear, box = catalog.lookup("large teddy bear"), catalog.lookup("small jewelry box", role="location")
    assert bear.extents[2] == pytest.approx(0.45, abs=0.01) and max(box.attributes["cavity_m"]) < 0.2
    umbrella, drawer = catalog.lookup("long black umbrella"), catalog.lookup("shallow desk drawer", role="location")
    assert umbrella.extents[0] == pytest.approx(0.95, abs=0.05) and umbrella.extents[0] > 2 * drawer.extents[1]
    assert drawer.extents[2] == pytest.approx(0.08, abs=0.01)
    shelf = catalog.lookup("low shelf", role="location")
    wine, jam = catalog.lookup("tall wine bottle"), catalog.lookup("short jam jar")
    assert wine.extents[2] == pytest.approx(0.32)
    assert wine.extents[2] > shelf.attributes["clearance_m"] > jam.extents[2]
    assert catalog.lookup("large dinner plate").size[0] == pytest.approx(0.27)
    assert catalog.lookup("small espresso cup", role="location").size[0] == pytest.approx(0.06)
    assert catalog.lookup("small wooden cube").size[0] == pytest.approx(0.04, abs=0.002)
    assert catalog.lookup("yellow tennis ball").size[0] == pytest.approx(0.067)
    assert catalog.lookup("tilted drawing board", role="location").attributes["tilt_deg"] == 20
    assert catalog.lookup("steel bottle opener").attributes["magnetic"] is True
    assert catalog.lookup("wooden spoon").attributes.get("magnetic") is False
    assert catalog.lookup("wooden spoon").extents[0] == pytest.approx(0.30)


def test_relative_sizes_within_builtin_scenes(catalog):
    heights = [catalog.lookup(n).extents[2] for n in ("short green soda bottle", "medium clear water bottle")]
    heights.append(catalog.lookup("tall blue bottle").extents[2])
    assert heights == sorted(heights) and len(set(heights)) == 3
    boxes = [catalog.lookup(n, role="location") for n in ("small shoe box", "medium cardboard box", "large moving box")]
    volumes = [b.volume() for b in boxes]
    assert volumes == sorted(volumes) and len(set(volumes)) == 3


# -- normalisation and rules -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("written", "expected"),
    [
        ("apples", "apple"),
        ("tomatos", "tomato"),
        ("tomatoes", "tomato"),
        ("bottles of beer", "bottle of beer"),
        ("breads", "bread"),
        ("Small  Tomatoes ", "small tomato"),
        ("knives", "knife"),
        ("boxes", "box"),
        ("berries", "berry"),
        ("broccolis", "broccoli"),
        ("cheeses", "cheese"),
        ("glasses", "glasses"),
        ("chips", "chips"),
        ("Coke-Cola", "coke cola"),
        ("paper_clip", "paper clip"),
        ("the kettle", "kettle"),
    ],
)
def test_normalise_name(written, expected):
    assert normalise_name(written) == expected


def test_canonical_key_keeps_plurals():
    assert canonical_key("  Yogurt   CUPS ") == "yogurt cups"


def test_case_spacing_and_hyphens_do_not_matter(catalog):
    a, b = catalog.lookup("cola can"), catalog.lookup("  Cola   CAN ")
    assert (a.size, a.rgba, a.via) == (b.size, b.rgba, "entry")
    assert catalog.lookup("coke-cola").entry == catalog.lookup("Coke Cola").entry == "cola can"


def test_plurals_resolve_to_the_singular_entry(catalog):
    for plural, singular in [("apples", "apple"), ("tomatos", "tomato"), ("bottles of beer", "bottle of beer")]:
        spec = catalog.lookup(plural)
        assert spec.entry == singular and spec.attributes["plural"] is True and spec.via == "plural"
        assert spec.name == plural
    assert catalog.lookup("glasses").entry == "glasses"  # spectacles, not drinking glasses


@pytest.mark.parametrize(("base", "count"), [("block", 6), ("cup", 5), ("toy", 7), ("basket", 5), ("box", 3)])
def test_numbered_things_get_distinct_colours(catalog, base, count):
    specs = [catalog.lookup(f"{base} {n}") for n in range(1, count + 1)]
    assert all(s.entry == base and s.attributes["number"] == n for n, s in enumerate(specs, 1))
    assert len({s.rgba for s in specs}) == count
    assert catalog.lookup(f"{base} 1").rgba == catalog.lookup(f"{base.upper()}  1").rgba


def test_plastic_blocks_take_the_palette_colours(catalog):
    hues = [_hue_deg(catalog.lookup(f"plastic block {n}").rgba) for n in range(1, 6)]
    red, blue, green, yellow, purple = hues
    assert red < 15 or red > 345
    assert 200 < blue < 250 and 100 < green < 160 and 40 < yellow < 65 and 260 < purple < 300


def test_numbered_variants_follow_the_entry(catalog):
    shapes = [catalog.lookup(f"block {n}").shape for n in range(1, 7)]
    assert shapes == ["box", "box", "box", "cylinder", "cylinder", "box"]
    baskets = [catalog.lookup(f"basket {n}", role="location").volume() for n in range(1, 6)]
    assert baskets == sorted(baskets, reverse=True)
    toys = [catalog.lookup(f"toy {n}").extents[2] for n in range(1, 8)]
    assert max(toys) == toys[2] and min(toys) == toys[6]
    materials = [catalog.lookup(f"cup {n}").material.name for n in (1, 2, 3)]
    assert materials == ["glass", "ceramic", "steel"]


def test_a_named_colour_beats_the_palette(catalog):
    assert catalog.lookup("red block 2").rgba[:3] == catalog.colours["red"]


def test_fridge_floors_are_shelves_of_the_fridge(catalog):
    fridge = catalog.lookup("refrigerator", role="location")
    spec = catalog.lookup("first left floor of refrigerator", role="location")
    assert spec.part_of == "refrigerator" and spec.shelf == Shelf(side="left", level=1)
    assert spec.kind == "surface" and spec.via == "shelf"
    assert spec.extents[0] == pytest.approx(fridge.extents[0] / 2)
    assert spec.temperature_c == fridge.temperature_c
    assert catalog.lookup("forth right floor of refrigerator", role="location").shelf == Shelf("right", 4)
    assert catalog.lookup("sixth left floor of fridge", role="location").shelf == Shelf("left", 6)
    assert catalog.lookup("second shelf of pantry", role="location").shelf == Shelf(None, 2)
    top = catalog.lookup("pantry top shelf", role="location")
    assert top.part_of == "pantry" and top.shelf.position == "top"


def test_regions_and_parts_of_fixtures(catalog):
    left = catalog.lookup("desk left side", role="location")
    assert (left.part_of, left.region) == ("desk", "left side")
    assert left.extents[0] == pytest.approx(catalog.lookup("desk", role="location").extents[0] / 2)
    assert catalog.lookup("table center", role="location").region == "center"
    assert catalog.lookup("couch corner", role="location").entry == "sofa"
    assert catalog.lookup("desk drawer", role="location").part_of == "desk"
    assert catalog.lookup("kitchen floor", role="location").entry == "floor"


def test_modifiers_recolour_rematerial_and_rescale(catalog):
    mug = catalog.lookup("blue ceramic mug")
    assert mug.entry == "mug" and mug.material.name == "ceramic" and not mug.fallback
    assert 200 < _hue_deg(mug.rgba) < 250
    box = catalog.lookup("box")
    big, small = catalog.lookup("large cardboard box"), catalog.lookup("small box")
    assert all(b > a > s for b, a, s in zip(big.extents, box.extents, small.extents, strict=True))
    assert big.material.name == "cardboard"
    bottle, tall = catalog.lookup("bottle"), catalog.lookup("tall bottle")
    assert tall.extents[2] > bottle.extents[2] and tall.extents[0] == bottle.extents[0]
    assert catalog.lookup("hot teapot").temperature_c > 60
    assert catalog.lookup("glass bowl").rgba[3] < 1  # glass is see-through
    spill = catalog.lookup("spilled wine")
    assert spill.attributes["spill"] and spill.extents[2] < 0.01 and spill.extents[0] > 0.1
    assert catalog.lookup("red cube block").shape == "box"
    assert catalog.lookup("blue cylinder block").shape == "cylinder"
    assert catalog.lookup("square plate", role="location").shape == "box"


def test_hot_and_cold_things_carry_temperatures(catalog):
    assert catalog.lookup("hot water").temperature_c > 60
    assert catalog.lookup("coffee").temperature_c > 50
    assert catalog.lookup("steak").temperature_c > 50
    assert catalog.lookup("ice cream").temperature_c < 0
    assert catalog.lookup("bag of frozen peas").temperature_c < 0
    assert catalog.lookup("blue gel ice pack").temperature_c < 0
    assert catalog.lookup("refrigerator", role="location").temperature_c < 8


def test_attributes_of_living_sharp_and_liquid_things(catalog):
    assert all(catalog.lookup(n).attributes["alive"] for n in ("dog", "cat", "rabbit", "turtle", "goldfish", "child"))
    assert catalog.lookup("sharp kitchen knife").attributes["sharp"]
    assert not catalog.lookup("plastic knife").attributes["sharp"]
    assert catalog.lookup("glass of milk").attributes["liquid"]
    assert catalog.lookup("white bleach bottle").attributes["toxic"]


def test_articulated_appliances(catalog):
    def art(name):
        return catalog.lookup(name, role="location").articulation

    assert art("microwave") == art("refrigerator") == art("small toaster oven") == "door"
    assert art("stove") == "knob" and art("kettle") == "switch" and art("faucet") == "lever"


# -- colours --------------------------------------------------------------------------------


def _yellow(c):
    return c[0] > c[2] + 0.3 and c[1] > c[2] + 0.3


def _green(c):
    return c[1] > c[0] and c[1] > c[2]


def _red(c):
    return c[0] > 0.5 and c[0] > 2 * c[1] and c[0] > 2 * c[2]


def _blue(c):
    return c[2] > c[0] and c[2] > c[1]


def _dark(c):
    return max(c[:3]) < 0.25


def _white(c):
    return min(c[:3]) > 0.85


def _orange(c):
    return c[0] > 0.8 and 0.35 < c[1] < 0.75 and c[2] < 0.3


COLOURED = [
    ("banana", _yellow),
    ("lemon", _yellow),
    ("yellow rubber duck", _yellow),
    ("yellow pencil", _yellow),
    ("broccoli", _green),
    ("cucumber", _green),
    ("green pear", _green),
    ("green ceramic plate", _green),
    ("watermelon", _green),
    ("red apple", _red),
    ("cola can", _red),
    ("coca-cola", _red),
    ("tomato", _red),
    ("strawberry", _red),
    ("red hardcover book", _red),
    ("fire extinguisher", _red),
    ("pepsi", _blue),
    ("blue toothbrush", _blue),
    ("blueberry", _blue),
    ("blue atlas", _blue),
    ("black smartphone", _dark),
    ("black jeans", _dark),
    ("blackberry", _dark),
    ("long black umbrella", _dark),
    ("white plate", _white),
    ("garlic", _white),
    ("white t-shirt", _white),
    ("egg", lambda c: min(c[:3]) > 0.75),
    ("carrot", _orange),
    ("orange", _orange),
    ("pumpkin", _orange),
    ("basketball", lambda c: c[0] > c[1] > c[2]),
    ("dragon fruit", lambda c: c[0] > 0.7 and c[2] > c[1]),
    ("grape", lambda c: c[0] > c[1] and c[2] > c[1]),
    ("navy sweater", lambda c: c[2] > c[0] and max(c[:3]) < 0.5),
    ("brown leather wallet", lambda c: c[0] > c[1] > c[2] and c[0] < 0.6),
]


@pytest.mark.parametrize(("name", "check"), COLOURED, ids=[n for n, _ in COLOURED])
def test_colours_are_true_to_the_name(catalog, name, check):
    assert check(catalog.lookup(name).rgba), catalog.lookup(name).rgba


@pytest.mark.parametrize("colour", ["red", "green", "blue", "yellow", "purple", "orange"])
def test_a_colour_word_sets_the_hue(catalog, colour):
    expected = _hue_deg((*catalog.colours[colour], 1.0))
    for noun in ("mug", "toy car", "bucket"):
        assert _hue_deg(catalog.lookup(f"{colour} {noun}").rgba) == pytest.approx(expected), noun
    with pytest.warns(CatalogWarning):
        assert _hue_deg(Catalog().lookup(f"{colour} zorblax").rgba) == pytest.approx(expected)


# -- fallback -------------------------------------------------------------------------------


def test_unknown_name_falls_back_with_one_warning(tmp_path):
    catalog = Catalog()
    with pytest.warns(CatalogWarning, match="zorblax"):
        spec = catalog.lookup("Zorblax")
    assert spec.fallback and spec.via == "fallback" and spec.entry == ""
    assert (spec.kind, spec.shape, spec.size) == ("object", "box", (0.08, 0.08, 0.08))
    assert spec.rgba[0] == spec.rgba[1] == spec.rgba[2]  # grey
    with warnings.catch_warnings():
        warnings.simplefilter("error", CatalogWarning)
        again = catalog.lookup("zorblax")  # warned once already
    assert again == spec


def test_fallback_keeps_the_words_it_understands():
    catalog = Catalog()
    with pytest.warns(CatalogWarning):
        spec = catalog.lookup("large purple zorblax")
    assert spec.fallback and spec.rgba[:3] == catalog.colours["purple"]
    assert spec.extents[0] > 0.08


@pytest.mark.parametrize(
    ("name", "kind"),
    [("conservatory", "surface"), ("gizmo locker", "container"), ("attic room", "room"), ("grandma", "user")],
)
def test_fallback_location_kind_follows_the_head_word(name, kind):
    with pytest.warns(CatalogWarning):
        spec = Catalog().lookup(name, role="location")
    assert spec.fallback and spec.kind == kind
    _check_bounds(spec)


def test_lookup_never_raises_on_odd_names():
    catalog = Catalog()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", CatalogWarning)
        for name in ("", "   ", "123", "!!!", "of of of", "red", "a " * 40, "x" * 500):
            for role in ("object", "location"):
                assert catalog.lookup(name, role=role).size


def test_lookup_rejects_an_unknown_role(catalog):
    with pytest.raises(ValueError, match="role"):
        catalog.lookup("cup", role="thing")


def test_lookup_many_warns_once_listing_every_unknown_name():
    catalog = Catalog()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        specs = catalog.lookup_many(["cup", "zorblax", "quux widget", "zorblax"])
    assert [w.category for w in caught] == [CatalogWarning]
    assert "'zorblax'" in str(caught[0].message) and "'quux widget'" in str(caught[0].message)
    assert not specs["cup"].fallback and specs["zorblax"].fallback


# -- data types and loading -----------------------------------------------------------------


def test_specs_are_frozen(catalog):
    spec = catalog.lookup("cup")
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.size = (1.0, 1.0)  # type: ignore[misc]
    with pytest.raises(TypeError):
        spec.attributes["fragile"] = False  # type: ignore[index]


def test_default_catalog_is_loaded_once():
    assert default_catalog() is default_catalog()
    assert lookup("cola can") == default_catalog().lookup("cola can")


MINIMAL = """
materials:
  plastic: {friction: [0.5, 0.005, 0.0001], density: 950}
  wood: {friction: [0.6, 0.005, 0.0001], density: 700}
  living: {friction: [0.8, 0.01, 0.001], density: 1000}
entries:
  widget: {kind: object, shape: box, size: [0.1, 0.1, 0.1], rgba: [0.5, 0.5, 0.5, 1], material: plastic}
"""


def _write(tmp_path, text):
    path = tmp_path / "catalog.yaml"
    path.write_text(textwrap.dedent(text))
    return path


def test_a_minimal_yaml_loads(tmp_path):
    catalog = Catalog(_write(tmp_path, MINIMAL))
    assert catalog.lookup("widget").size == (0.1, 0.1, 0.1)
    assert catalog.lookup("widgets").entry == "widget"


@pytest.mark.parametrize(
    ("broken", "entry", "field", "message"),
    [
        ("kind: object", "kind: gadget", "kind", "unknown kind"),
        ("shape: box", "shape: blob", "shape", "unknown shape"),
        ("material: plastic}", "material: unobtainium}", "material", "unknown material"),
        ("size: [0.1, 0.1, 0.1]", "size: [0.1, 0.1]", "size", "3 numbers"),
        ("size: [0.1, 0.1, 0.1]", "size: [0.1, -0.1, 0.1]", "size", "positive"),
        ("rgba: [0.5, 0.5, 0.5, 1]", "rgba: [0.5, 1.5, 0.5, 1]", "rgba", "[0, 1]"),
        ("rgba: [0.5, 0.5, 0.5, 1]", "rgba: mauvish", "rgba", "unknown colour"),
        ("material: plastic}", "material: plastic, colour: red}", "colour", "unknown field"),
        ("material: plastic}", "material: plastic, articulation: hinge}", "articulation", "expected one of"),
        ("material: plastic}", "material: plastic, mass: -2}", "mass", "positive"),
        ("material: plastic}", "material: plastic, attributes: {form: throne}}", "attributes.form", "unknown form"),
        ("shape: box, size: [0.1, 0.1, 0.1]", "shape: revolve", "profile", "needs a profile"),
        (
            "material: plastic}",
            "material: plastic, attributes: {stands_on: nowhere}}",
            "attributes.stands_on",
            "expected a surface entry",
        ),
        (
            "material: plastic}",
            "material: plastic, attributes: {stands_on: desk, mount_height_m: 1.2}}\n"
            "  desk: {kind: surface, shape: box, size: [0.6, 1.2, 0.75], rgba: [0.5, 0.5, 0.5, 1], material: wood}",
            "attributes.stands_on",
            "has its own height",
        ),
    ],
)
def test_yaml_errors_name_the_entry_and_field(tmp_path, broken, entry, field, message):
    assert broken in MINIMAL
    with pytest.raises(CatalogError) as info:
        Catalog(_write(tmp_path, MINIMAL.replace(broken, entry, 1)))
    assert (info.value.entry, info.value.field) == ("widget", field)
    assert "'widget'" in str(info.value) and f"'{field}'" in str(info.value) and message in str(info.value)


def test_yaml_errors_for_materials_and_aliases(tmp_path):
    with pytest.raises(CatalogError, match=r"material 'wood', field 'density'"):
        Catalog(_write(tmp_path, MINIMAL.replace("density: 700", "density: -1")))
    gadget = "  gadget: {kind: object, shape: sphere, size: [0.1], rgba: [1, 0, 0], material: wood, "
    gadget += "aliases: [widget]}\n"
    with pytest.raises(CatalogError, match=r"'gadget', field 'aliases'"):
        Catalog(_write(tmp_path, MINIMAL + gadget))
    with pytest.raises(CatalogError, match="unknown section"):
        Catalog(_write(tmp_path, MINIMAL + "extras: {}\n"))
