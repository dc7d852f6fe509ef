# target_sources(...) for this folder
