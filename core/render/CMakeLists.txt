target_sources(zeroset_render PRIVATE
    aggregate.cpp
    aov.cpp
    camera.cpp
    interrupt.cpp
    noise.cpp
    pattern.cpp
    render.cpp
)
target_sources(zeroset_image PRIVATE blender_exr.cpp image_io.cpp image_png.cpp image_exr.cpp
    image_compare.cpp image_map_read.cpp render_job.cpp stitch.cpp)
target_sources(zeroset_oiio PRIVATE image_oiio.cpp)
