target_sources(narrowgap_app PRIVATE did_you_mean.cpp)
