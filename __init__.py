"""rollerworm: end-face roller enveloping worm drives."""
