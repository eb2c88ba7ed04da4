"""The plan verbs as scripted contact primitives, one module per verb (or per family of verbs).

Each verb is a function of the :class:`~cando_sim.physics.primitives.Controller` that
first checks its physical preconditions (raising ``PrimitiveError("precondition", ...)``
before anything moves), then builds its motions from the workspace's geometry and runs
them through the servo.
"""
