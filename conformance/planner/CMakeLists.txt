# The planner conformance suite: library narrowgap_conformance_planner (alias narrowgap::conformance_planner).
