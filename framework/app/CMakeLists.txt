# The `narrowgap` command line is added here.
