"""rollerworm: design, analysis and CAD solids of the end-face roller enveloping worm drive.

The geometry layer (pure numpy) is imported eagerly; CAD and checks load on first use so
``import rollerworm`` stays light::

    import rollerworm
    params = rollerworm.load_params("samples/paper-a75-z20.toml", ["roller_radius=7.5"])
    design = rollerworm.resolve(params)
    rollerworm.describe(design)["rollers_in_mesh"]
"""

# The repository root is the package itself; a test runner collecting the checkout may import
# this file by path under another name. Only the real package loads the API.
if __name__ == "rollerworm":
    from .api import *  # noqa: F401,F403
    from .api import __all__, __getattr__, __version__  # noqa: F401
