target_sources(zeroset_exporters PRIVATE pov_exporter.cpp pov_runner.cpp blob_export.cpp)
