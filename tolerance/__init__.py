"""Tolerance analysis: the tolerance file, seeded samples of assembly errors, and the
statistics of the sampled results (quantiles with their sampling error, yields, contributions).

Pure numpy, above ``contact`` (whose :class:`~rollerworm.contact.errors.AssemblyErrors` a
sample is). ``docs/model.md`` section 12 has the method and its sources.
"""
