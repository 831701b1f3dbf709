"""``rollerworm build`` (placeholder until the CAD issue lands)."""


def add_arguments(parser):
    """Options of ``rollerworm build``."""


def run(args, params):
    """Not yet available."""
    raise NotImplementedError
