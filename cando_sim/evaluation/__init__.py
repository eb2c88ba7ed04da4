"""Sweeps and reports: ``cando eval`` runs planners over scenes into a results store, ``cando report`` reads it.

The modules, in the order data flows through them:

  * :mod:`.cli`: the ``cando eval`` and ``cando report`` commands; :mod:`.api`:
    :func:`cando_sim.evaluate`, the sweep both run; :mod:`.plan_file`: ``--plans FILE.jsonl``;
  * :mod:`.selector`: which scenes a ``--scenes`` selector names;
  * :mod:`.config`: a run's configuration (model, planner, guidance, images, goals, robot)
    and the versions that judge it;
  * :mod:`.preflight`: the check of every model planner before a sweep's first run;
  * :mod:`.goals`: the goal source (our annotated goals, or the release's own);
  * :mod:`.jobs`: one (scene, configuration, seed) evaluated, in a worker, into a :class:`~.store.RunRow`;
  * :mod:`.diagnostics`: a run's error taxonomy, partial credit, state prediction and cost;
  * :mod:`.sweep`: the backends that run jobs (a local process pool, or Ray tasks) and
    stream rows back to the parent, the store's one writer;
  * :mod:`.store`: the SQLite results store;
  * :mod:`.report`: the tables, keyed by configuration, from one or more stores;
    :mod:`.uncertainty` gives their intervals and paired tests;
  * :mod:`.tables`: the tables as Markdown, CSV and JSON;
  * :mod:`.charts`: the PNG charts (matplotlib, Agg);
  * :mod:`.html_page`: the static HTML page;
  * :mod:`.reproduce`: ``cando reproduce paper``, the paper's grid and its tables beside ours.

``cando --help`` imports only :mod:`.cli` and :mod:`.reproduce` (for their parsers), which
import nothing heavy; the command line imports the other modules when the command runs.
"""
