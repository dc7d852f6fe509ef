target_sources(zeroset_importers PRIVATE native_importer.cpp blob_import.cpp)
