# The engines above the core: compare with POV-Ray (compare.cpp) and Blender, arbitration by
# reference re-trace, the solver and render benches, plots. They read images, so they link the image
# library.
target_sources(zeroset_validate PRIVATE
    bench_render.cpp
    bench_solvers.cpp
    blender_compare.cpp
    campaign.cpp
    campaign_report.cpp
    compare.cpp
    pov_original.cpp
    retrace.cpp
    svg_plot.cpp
)
