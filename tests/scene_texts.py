"""A small, valid scene file's text, for tests that write scene files (``{name}`` is its name)."""

BALL_SCENE = """format: cando-scene/1
name: {name}
category: physical
aspect: size
instruction: Hand me the smaller ball.
initial:
  table: [small red ball, large blue ball]
  user: []
goal:
  table: [large blue ball]
  user: [small red ball]
plan: go(table), pick(small red ball), go(user), put(small red ball), done()
"""
