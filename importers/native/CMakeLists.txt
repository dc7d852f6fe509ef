target_sources(zeroset_importers PRIVATE native_importer.cpp superquadric_import.cpp blob_import.cpp
    yaml_reader.cpp)
