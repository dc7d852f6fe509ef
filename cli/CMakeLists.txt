# The built-in showcase is scenes/showcase.yaml itself, embedded at build time, so the two never drift.
file(READ ${PROJECT_SOURCE_DIR}/scenes/showcase.yaml ZEROSET_SHOWCASE_YAML)
configure_file(showcase.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/showcase.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/showcase.yaml)

# The commands live in a library so the tests can call them without a process; they parse flags
# and call the engines (validate/, core/render).
target_include_directories(zeroset_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_sources(zeroset_cli PRIVATE
    bench_command.cpp
    campaign_command.cpp
    compare_blender_command.cpp
    export_compare_commands.cpp
    import_command.cpp
    mesh_command.cpp
    render_command.cpp
    slurm_options.cpp
)
target_sources(zeroset PRIVATE main.cpp)
target_compile_definitions(zeroset_cli PRIVATE ZEROSET_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
