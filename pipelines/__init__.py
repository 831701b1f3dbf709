"""Each command's work, from the design file's parameters to the files it writes.

One module a command (``build``, ``check``, ``tca``, ``load``, ``analysis`` for ``analyze`` and
``sweep``, ``machine``, ``explore``, ``info``); each ``run_*`` function returns a frozen record of
what it computed and wrote, and a result's JSON document is built here once, for the file and
for ``--json``. Above the exploration and the figures, below the command line.
"""
