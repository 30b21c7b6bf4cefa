# The ik conformance suite: library narrowgap_conformance_ik (alias narrowgap::conformance_ik).
