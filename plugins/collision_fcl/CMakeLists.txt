# narrowgap_add_plugin(...) for this backend goes here.
