# The collision conformance suite: library narrowgap_conformance_collision (alias narrowgap::conformance_collision).
