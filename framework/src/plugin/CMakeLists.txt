# Sources of this area are added here with target_sources(narrowgap_framework PRIVATE ...).
