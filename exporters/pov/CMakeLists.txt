target_sources(zeroset_exporters PRIVATE pov_exporter.cpp pov_runner.cpp superquadric_export.cpp
               blob_export.cpp)
