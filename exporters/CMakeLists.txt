add_subdirectory(pov)
