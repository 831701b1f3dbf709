"""The worm that came off the machine: probe plans, measured flank deviations, and the drive
predicted from the measured worm (``rollerworm probe-plan``, ``rollerworm inspect``).

numpy with scipy's k-d trees, above ``tolerance``; trimesh only to read a scanned PLY/STL.
``docs/model.md`` section 18 has the method.
"""
