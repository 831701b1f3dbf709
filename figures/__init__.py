"""Every picture rollerworm draws: the matplotlib figures of the commands (Agg canvas, no pyplot
state) and the numpy z-buffer renderer of ``preview.png``. A figure becomes PNG bytes by
:func:`rollerworm.figures.canvas.png_bytes`; :mod:`rollerworm.export.png` writes them."""
