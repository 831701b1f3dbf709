"""Work on the second core (standard library only, below every other layer): a forked child
process (:mod:`.fork`) and how many processes a piece of work may use (:mod:`.processes`)."""
