"""The page of ``rollerworm report``: ``report.html`` from sections and the 3D view (`page`),
with its viewer (three.js bundled from ``report/web``) and style as package data (``assets/``)."""
