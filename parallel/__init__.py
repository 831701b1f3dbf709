"""Work on the second core (standard library and threadpoolctl, below every other layer): a
forked child process (:mod:`.fork`), a fresh interpreter for work a fork cannot take
(:mod:`.fresh`), how many processes a piece of work may use (:mod:`.processes`) and one BLAS
thread per process while two run (:mod:`.blas`)."""
