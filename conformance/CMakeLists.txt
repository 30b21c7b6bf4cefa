# Conformance suites, one per interface, shipped so that third-party plugin
# authors run them against their own backends. Added by the suites' authors.
