"""cando-sim: a physics-grounded benchmark for embodied planning, built on Can-Do."""

__version__ = "0.1.0"
