# target_sources(zeroset_tests PRIVATE ...) for this folder
