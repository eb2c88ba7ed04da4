"""Planners for cando-sim. This package imports ``cando_sim``; ``cando_sim`` never imports it."""
