"""Sweeps and reports: ``cando eval`` runs planners over scenes into a results store, ``cando report`` reads it.

The modules, in the order data flows through them:

  * :mod:`.selector`: which scenes a ``--scenes`` selector names;
  * :mod:`.jobs`: one (scene, planner, seed) evaluated, in a worker, into a :class:`~.store.RunRow`;
  * :mod:`.sweep`: the backends that run jobs (a local process pool, or Ray tasks) and
    stream rows back to the parent, the store's one writer;
  * :mod:`.store`: the SQLite results store;
  * :mod:`.report`: the tables (validity per category and aspect, agreement, failures,
    plan length) as Markdown, CSV and JSON;
  * :mod:`.charts`: the PNG charts (matplotlib, Agg);
  * :mod:`.html_page`: the static HTML page.

Nothing here is imported by ``cando --help``: the command line imports these modules when
the command runs.
"""
