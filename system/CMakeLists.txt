target_sources(zeroset_system PRIVATE atomic_file.cpp povray_runner.cpp slurm.cpp)
