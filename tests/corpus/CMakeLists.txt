target_sources(zeroset_tests PRIVATE pov_corpus_test.cpp)
