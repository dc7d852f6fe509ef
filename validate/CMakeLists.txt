# The engines above the core (DESIGN.md §2): arbitration by reference re-trace, the Blender
# comparison, plots. They read images, so they link the image library.
target_sources(zeroset_validate PRIVATE blender_compare.cpp retrace.cpp svg_plot.cpp)
