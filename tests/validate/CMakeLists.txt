target_sources(zeroset_tests PRIVATE blender_compare_test.cpp campaign_test.cpp compare_verdict_test.cpp
               inside_check_test.cpp pov_original_test.cpp)
