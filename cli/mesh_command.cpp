// zeroset mesh SCENE -o OUT.ply [--resolution R --object N --box x0,y0,z0,x1,y1,z1
//                                --max-vertices V -q]
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/commands.h"
#include "core/model/animate.h"
#include "exporters/mesh/implicit_mesher.h"
#include "exporters/mesh/mesh_writer.h"
#include "importers/scene_file.h"

namespace zs::cli {

namespace {

struct MeshArgs {
    SceneInput in;
    std::string output, box;
    MesherOptions options;
    bool quiet = false;
};

// "x0,y0,z0,x1,y1,z1" -> the box; false when it is not six numbers.
bool ParseBox(const std::string &text, Bounds3 *box) {
    std::istringstream s(text);
    double v[6];
    for (int i = 0; i < 6; ++i) {
        if (!(s >> v[i])) return false;
        if (i < 5 && s.get() != ',') return false;
    }
    if (s >> std::ws; !s.eof()) return false;
    box->pMin = {v[0], v[1], v[2]};
    box->pMax = {v[3], v[4], v[5]};
    return true;
}

int RunMesh(const MeshArgs &a) {
    namespace fs = std::filesystem;
    MesherOptions o = a.options;
    if (!a.box.empty()) {
        Bounds3 box;
        if (!ParseBox(a.box, &box)) {
            std::fprintf(stderr,
                         "zeroset: error: --box expects xmin,ymin,zmin,xmax,ymax,zmax, "
                         "got '%s'\n",
                         a.box.c_str());
            return 1;
        }
        o.box = box;
    }
    std::error_code ec;
    if (!a.in.path.empty() && fs::equivalent(a.output, a.in.path, ec)) {
        std::fprintf(stderr, "zeroset: error: refusing to overwrite the input scene '%s'\n",
                     a.output.c_str());
        return 1;
    }
    if (fs::is_directory(a.output, ec)) {
        std::fprintf(stderr, "zeroset: error: '%s' is a folder, not a file\n", a.output.c_str());
        return 1;
    }
    // Native scenes at time 0, as `render` shows them; a .pov is parsed at its default size.
    SceneDesc scene = LoadSceneOrShowcase(a.in, 320, 240, a.in.clock, a.quiet);
    if (!IsPovScene(a.in.path)) scene = SceneAtTime(scene, 0);
    MeshResult r = MeshObjects(scene, o);
    for (const std::string &w : r.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    WriteMeshFile(r.mesh, a.output);
    if (!a.quiet)
        std::fprintf(stderr,
                     "zeroset: wrote %s: %zu vertices, %zu triangles from %d object%s in %.2f s; "
                     "vertices within %.2g of the surface, facet centroids within %.2g\n",
                     a.output.c_str(), r.stats.vertices, r.stats.triangles, r.stats.objects,
                     r.stats.objects == 1 ? "" : "s", r.stats.seconds, r.stats.vertexTolerance,
                     r.stats.maxCentroidDistance);
    return 0;
}

}  // namespace

void AddMeshCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<MeshArgs>();
    CLI::App *cmd = app.add_subcommand(
        "mesh",
        "Polygonise the scene's objects into a closed triangle mesh (CGAL Delaunay "
        "refinement; vertices on the surface)");
    AddSceneInputOptions(cmd, args->in);
    cmd->add_option("-o,--output", args->output,
                    "Mesh file: .ply (binary little-endian), .obj or .stl (binary)")
        ->required();
    cmd->add_option("--resolution", args->options.resolution,
                    "Facet size = diagonal of the object's bounding box / R (" +
                        std::to_string(kMinMeshResolution) + ".." +
                        std::to_string(kMaxMeshResolution) + ")")
        ->capture_default_str();
    cmd->add_option("--object", args->options.object,
                    "Mesh only top-level object N (0-based, in the order of the scene's objects); "
                    "default: all, in one mesh");
    cmd->add_option("--box", args->box,
                    "xmin,ymin,zmin,xmax,ymax,zmax: clip every object to this box (needed for "
                    "unbounded objects: planes, unclipped quadrics)");
    cmd->add_option("--max-vertices", args->options.maxVertices,
                    "Stop with an error past this many vertices (bounds time and memory)")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "No statistics, no .pov warnings");
    cmd->callback([&run, args] { run = [args] { return RunMesh(*args); }; });
}

}  // namespace zs::cli
