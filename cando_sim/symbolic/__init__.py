"""The symbolic side: the native executor, the unified-planning problem, and the A* engine."""

from cando_sim.symbolic.executor import NativeExecutor, Verdict, validate

__all__ = ["NativeExecutor", "Verdict", "validate"]
