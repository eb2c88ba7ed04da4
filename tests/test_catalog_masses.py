"""Real masses (issue 13, item 4): every movable thing in the catalogue has a cited, typical mass."""

from __future__ import annotations

import importlib.resources
import re

import pytest

from cando_sim.physics.catalog import Catalog, default_catalog

# No household thing a person carries weighs more than a washing machine (65-75 kg) or a
# grown person; anything above this is a typo (grams written as kilograms).
MAX_MASS_KG = 100.0
# The lightest named thing is a paper clip (about 0.5 g).
MIN_MASS_KG = 0.0003

MOVABLE_KINDS = ("object", "prop", "appliance")


@pytest.fixture(scope="module")
def catalog() -> Catalog:
    return default_catalog()


@pytest.fixture(scope="module")
def catalog_text() -> str:
    return (importlib.resources.files("cando_sim.physics") / "catalog.yaml").read_text(encoding="utf-8")


def _movable(catalog: Catalog):
    return {name: spec for name, spec in catalog.entries.items() if spec.kind in MOVABLE_KINDS}


def test_every_object_prop_and_appliance_gives_its_mass(catalog):
    movable = _movable(catalog)
    assert len(movable) > 250  # the whole catalogue, not a handful
    missing = sorted(name for name, spec in movable.items() if spec.mass is None)
    assert missing == [], f"entries left to density x volume: {missing}"


def test_every_mass_is_positive_and_sane(catalog):
    for name, spec in _movable(catalog).items():
        assert MIN_MASS_KG <= spec.mass_kg() <= MAX_MASS_KG, (name, spec.mass_kg())


def test_numbered_variants_keep_a_sane_mass(catalog):
    for name in ("block 1", "block 3", "block 5", "toy 3", "toy 7", "basket 1", "cup 2", "cup 3"):
        mass = catalog.lookup(name).mass_kg()
        assert MIN_MASS_KG <= mass <= MAX_MASS_KG, (name, mass)
    # A bigger wooden cube weighs more: the variants scale with volume.
    assert catalog.lookup("block 3").mass_kg() > 5 * catalog.lookup("block 1").mass_kg()


@pytest.mark.parametrize(
    "name, low, high",
    [
        ("apple", 0.15, 0.25),  # USDA: 1 medium apple 182 g
        ("banana", 0.10, 0.14),  # USDA: 1 medium banana 118 g
        ("orange", 0.13, 0.20),  # USDA: 1 large orange 184 g
        ("egg", 0.050, 0.065),  # USDA AMS: large egg 56.7 g in shell
        ("cola can", 0.36, 0.38),  # a full 355 ml aluminium can
        ("can of beer", 0.36, 0.38),
        ("bottle of wine", 1.2, 1.4),  # 750 ml in a standard 0.5 kg bottle
        ("pad", 0.45, 0.50),  # Apple iPad (10th gen.) 477 g
        ("basketball", 0.567, 0.650),  # FIBA size 7
        ("soccer ball", 0.410, 0.450),  # FIFA Laws of the Game, Law 2
        ("tennis ball", 0.056, 0.0594),  # ITF Rules of Tennis, Appendix I
        ("ping pong ball", 0.0026, 0.0028),  # ITTF, 2.7 g
        ("defibrillator", 3.0, 3.2),  # ZOLL AED Plus 3.1 kg
        ("jackfruit", 3.5, 12.0),  # whole market fruit
        ("watermelon", 3.0, 10.0),
        ("cloth", 0.01, 0.05),  # a 25 cm cloth at 250-350 g/m^2, not density x volume
        ("lobster", 0.45, 0.7),  # a 1-1.5 lb market lobster
        ("washing machine", 60.0, 80.0),
        ("heavy cast-iron skillet", 2.3, 2.6),  # Lodge 10.25 in: about 2.4 kg
    ],
)
def test_spot_checks_against_the_cited_values(catalog, name, low, high):
    assert low <= catalog.lookup(name).mass_kg() <= high


def test_heavy_things_are_not_capped(catalog):
    assert catalog.lookup("fire hose reel").mass_kg() == pytest.approx(15.0)
    assert catalog.lookup("fire extinguisher").mass_kg() > 6.0
    assert catalog.lookup("jackfruit").mass_kg() == pytest.approx(8.0)
    assert catalog.lookup("child").mass_kg() > 15.0


def test_hollow_and_porous_things_are_lighter_than_density_says(catalog):
    """The reason for explicit masses: density x bounding volume is wrong for these."""
    for name in ("cloth", "lobster", "bottle opener", "baguette", "crumpled newspaper"):
        spec = catalog.lookup(name)
        assert spec.mass_kg() < 0.6 * spec.material.density * spec.volume(), name


def _entries_block(text: str) -> str:
    return text[text.index("\nentries:") :]


def _sections(text: str) -> list[tuple[str, str]]:
    """(section title, its text) for each `# ---- title` section of the entries."""
    parts = re.split(r"^  # -{10,} (.+)$", _entries_block(text), flags=re.MULTILINE)
    return [(parts[i].strip(), parts[i + 1]) for i in range(1, len(parts), 2)]


def test_every_section_with_movable_things_cites_its_masses(catalog, catalog_text):
    sections = _sections(catalog_text)
    assert len(sections) >= 10
    movable = _movable(catalog)
    covered = set()
    for title, body in sections:
        names = {m.group(1) for m in re.finditer(r"^  ([^#\s][^:\n]*?):", body, flags=re.MULTILINE)}
        here = names & set(movable)
        if not here:
            continue
        covered |= here
        head = [line.strip() for line in body.splitlines() if line.strip()]
        assert head and head[0].startswith("# masses:"), f"section {title!r} opens without a '# masses:' source line"
        block = []
        for line in head:
            if not line.startswith("#"):
                break
            block.append(line)
        cited = " ".join(block)
        assert len(cited) > 80, f"section {title!r}: masses block too thin to name its sources"
    assert covered == set(movable), sorted(set(movable) - covered)


def test_section_sources_name_real_references(catalog_text):
    text = _entries_block(catalog_text)
    for source in ("USDA FoodData Central", "FIBA", "FIFA", "ITF", "ITTF", "ZOLL AED Plus", "Apple iPad", "US Mint"):
        assert source in text, source
    assert "estimate" in text  # class estimates say they are estimates
