"""The file writers, one module a format (STEP, STL, 3MF, GLB, CSV, JSON, PNG, text): each
writes the data it is given atomically (:mod:`.atomic`) and knows nothing of how it was made."""
