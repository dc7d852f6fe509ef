// The only user of CGAL: its headers take long to compile, so they stay in this one file.
#include "exporters/mesh/implicit_mesher.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_error_code.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "core/build/build.h"

namespace zs {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using BaseDomain = CGAL::Labeled_mesh_domain_3<K>;

// CGAL's implicit domain looks for its first surface points by shooting random segments from
// the centre of the bounding sphere, which misses components (many blobs) and never ends when
// the segments keep missing (a thin shell). This domain hands Mesh_3 seeds found on a grid
// instead; Mesh_3 asks for them through construct_initial_points_object() by name, so hiding
// the base class's member is enough.
class SeededDomain : public BaseDomain {
  public:
    using Seed = std::pair<Point_3, Index>;
    explicit SeededDomain(BaseDomain base) : BaseDomain(std::move(base)) {}

    struct Construct_initial_points {
        const SeededDomain *domain;
        template <class OutputIterator>
        OutputIterator operator()(OutputIterator out, int /*n*/ = 0) const {
            for (const Seed &s : domain->seeds) *out++ = s;
            return out;
        }
    };
    Construct_initial_points construct_initial_points_object() const { return {this}; }

    std::vector<Seed> seeds;
};

using Tr = CGAL::Mesh_triangulation_3<SeededDomain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// The sign oracle: inside the object and inside the domain box (which clips unbounded objects
// and keeps the bounding sphere's boundary outside).
struct Oracle {
    const Shape *shape;
    Bounds3 box;
    bool operator()(const Point3 &p) const { return box.Inside(p) && shape->Inside(p); }
};

// CGAL reports some failures (refinement that cannot start) as warnings on stderr; keep the
// last one for our own error message instead.
thread_local std::string lastCgalWarning;
void RecordCgalWarning(const char *, const char *expr, const char *, int, const char *msg) {
    lastCgalWarning = std::string(msg && *msg ? msg : expr ? expr : "");
}

Point3 ToZs(const K::Point_3 &p) { return {p.x(), p.y(), p.z()}; }
K::Point_3 ToCgal(const Point3 &p) { return {p.x, p.y, p.z}; }

std::string ObjectName(const ObjectDesc &obj, int index) {
    std::string s = "object " + std::to_string(index);
    if (!obj.name.empty()) s += " ('" + obj.name + "')";
    return s;
}

// Seeds: sample the oracle on a grid of `cellsLong` cells along the box's longest side and put a
// point on the surface in every block of cells it crosses. Spread over the whole surface, not
// only one part of it: refinement grows the mesh from facets that straddle the surface, and a
// part no Delaunay edge crosses is never found — with only a few points per connected component
// the Barth sextic's inner sheets would be missed next to its clipping sphere, and on a torus
// every circumcentre could lie outside the tube, so that refinement never starts.
std::vector<SeededDomain::Seed> FindSeeds(const SeededDomain &domain, const Oracle &inside,
                                          const Bounds3 &domainBox, int cellsLong, int blocksLong,
                                          size_t maxSeeds) {
    // Half a cell beyond the domain box, so that where --box cuts the object the cut faces are
    // seen too (a slab cut from a plane would otherwise only get seeds on the plane, all in one
    // plane, from which no 3D triangulation starts).
    const double h0 = MaxComponent(domainBox.Diagonal()) / cellsLong;
    const Vec3 half = Vec3{1, 1, 1} * (0.5 * h0);
    const Bounds3 box(domainBox.pMin - half, domainBox.pMax + half);
    Vec3 ext = box.Diagonal();
    double h = MaxComponent(ext) / cellsLong;
    std::array<int, 3> n;
    Vec3 step;
    for (int a = 0; a < 3; ++a) {
        n[a] = std::max(1, int(std::lround(ext[a] / h)));
        step[a] = ext[a] / n[a];
    }
    auto node = [&](int i, int j, int k) {
        return Point3{box.pMin.x + i * step.x, box.pMin.y + j * step.y, box.pMin.z + k * step.z};
    };
    auto nodeIndex = [&](int i, int j, int k) {
        return (size_t(k) * (n[1] + 1) + j) * (n[0] + 1) + i;
    };
    std::vector<char> sign(size_t(n[0] + 1) * (n[1] + 1) * (n[2] + 1));
    for (int k = 0; k <= n[2]; ++k)
        for (int j = 0; j <= n[1]; ++j)
            for (int i = 0; i <= n[0]; ++i) sign[nodeIndex(i, j, k)] = inside(node(i, j, k));

    auto corner = [&](int i, int j, int k, int c) {
        return sign[nodeIndex(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))];
    };
    // One seed per block of b³ cells that the surface crosses, at the first crossing edge of the
    // block's first crossing cell. `blocksLong` blocks along the longest side, a few facet sizes
    // apart: denser seeds would make the mesh finer than the resolution asks.
    const int b = std::max(1, cellsLong / blocksLong);
    std::array<int, 3> nb;
    for (int a = 0; a < 3; ++a) nb[a] = (n[a] + b - 1) / b;
    const size_t blockCount = size_t(nb[0]) * nb[1] * nb[2];
    std::vector<char> seeded(blockCount, 0);
    std::vector<SeededDomain::Seed> seeds;
    auto intersect = domain.construct_intersection_object();
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const size_t block = (size_t(k / b) * nb[1] + j / b) * nb[0] + i / b;
                if (seeded[block] || seeds.size() >= maxSeeds) continue;
                // The first of the cell's 12 edges whose ends disagree.
                for (int e = 0; e < 12; ++e) {
                    int axis = e / 4, c0 = 0;
                    int others[2] = {(axis + 1) % 3, (axis + 2) % 3};
                    if (e & 1) c0 |= 1 << others[0];
                    if (e & 2) c0 |= 1 << others[1];
                    int c1 = c0 | (1 << axis);
                    if (corner(i, j, k, c0) == corner(i, j, k, c1)) continue;
                    Point3 a = node(i + (c0 & 1), j + ((c0 >> 1) & 1), k + ((c0 >> 2) & 1));
                    Point3 q = node(i + (c1 & 1), j + ((c1 >> 1) & 1), k + ((c1 >> 2) & 1));
                    auto hit = intersect(K::Segment_3(ToCgal(a), ToCgal(q)));
                    seeds.emplace_back(std::get<0>(hit), std::get<1>(hit));
                    seeded[block] = 1;
                    break;
                }
            }
    return seeds;
}

// Distance from c along ±n (unit) to the nearest change of the oracle, searched up to `reach`
// and bisected to `tol`; `reach` when none is found.
double DistanceToSurface(const Oracle &inside, const Point3 &c, const Vec3 &n, double reach,
                         double tol) {
    const bool s0 = inside(c);
    constexpr int kSteps = 16;
    for (int step = 1; step <= kSteps; ++step) {
        for (double dir : {1.0, -1.0}) {
            double lo = reach * (step - 1) / kSteps, hi = reach * step / kSteps;
            if (inside(c + n * (dir * hi)) == s0) continue;
            while (hi - lo > tol) {
                double mid = 0.5 * (lo + hi);
                (inside(c + n * (dir * mid)) == s0 ? lo : hi) = mid;
            }
            return 0.5 * (lo + hi);
        }
    }
    return reach;
}

struct ObjectMesh {
    std::vector<Point3> vertices;
    std::vector<std::array<int, 3>> triangles;
    double vertexTolerance = 0, maxCentroidDistance = 0;
    size_t cgalVertices = 0;
};

ObjectMesh MeshOne(const Shape &shape, const ObjectDesc &obj, int index,
                   const MesherOptions &options, size_t vertexBudget, bool required,
                   std::vector<std::string> &warnings) {
    const std::string what = ObjectName(obj, index);
    Bounds3 bounds = shape.Bounds();
    if (options.box) bounds = Intersect(bounds, *options.box);
    if (bounds.IsEmpty())
        throw SceneError(obj.loc, what + (options.box ? " lies outside --box" : " is empty"));
    if (!bounds.IsFinite())
        throw SceneError(obj.loc, what +
                                      " is unbounded: give --box xmin,ymin,zmin,xmax,ymax,zmax "
                                      "to mesh the part of it inside that box");
    // A margin keeps the domain box off a surface that touches its bounds (a sphere touches its
    // box), so the box never cuts what it should only enclose; --box still clips exactly.
    const double diag0 = Length(bounds.Diagonal());
    if (!(diag0 > 0)) throw SceneError(obj.loc, what + " has bounds of zero size");
    Vec3 margin = Vec3{1, 1, 1} * (0.02 * diag0);
    Bounds3 box(bounds.pMin - margin, bounds.pMax + margin);
    if (options.box) box = Intersect(box, *options.box);
    const Oracle inside{&shape, box};

    const double diag = Length(box.Diagonal());
    const double facetSize = diag / options.resolution;
    const Point3 center = box.Centroid();
    const double radius = 0.5 * diag * 1.01;
    // Bisection stops when the bracketing segment is shorter than `segmentTol`: CGAL's bound is
    // e·(diagonal of the bounding sphere's box = 2√3 r)/2. Keep it well above the coordinates'
    // own precision, or the midpoints stop moving and the bisection never ends.
    const double maxAbs = std::max(MaxComponent(Abs(box.pMin)), MaxComponent(Abs(box.pMax)));
    const double segmentTol = std::max(2e-10 * diag, 1e-13 * maxAbs);
    const double relativeError = segmentTol / (std::sqrt(3.0) * radius);

    auto fn = [inside](const K::Point_3 &p) -> K::FT { return inside(ToZs(p)) ? -1.0 : 1.0; };
    CGAL::Random rng(0);  // fixed: the same scene gives the same mesh
    namespace params = CGAL::parameters;
    SeededDomain domain(BaseDomain::create_implicit_mesh_domain(
        fn, K::Sphere_3(ToCgal(center), radius * radius),
        params::relative_error_bound = relativeError, params::p_rng = &rng));

    const int seedCells = std::clamp(options.resolution, 8, 64);
    const int seedBlocks = std::clamp(options.resolution / 4, 4, 16);
    domain.seeds = FindSeeds(domain, inside, box, seedCells, seedBlocks,
                             std::max<size_t>(vertexBudget / 2, 4));
    if (domain.seeds.size() < 4) {
        // Fewer than four points cannot start a 3D Delaunay triangulation.
        std::string msg = what + ": no surface found (Inside never changes on a grid of " +
                          std::to_string(seedCells) + " cells across its bounds)";
        if (required) throw SceneError(obj.loc, msg);
        warnings.push_back(obj.loc.ToString() + ": warning: " + msg + "; left out");
        return {};
    }

    Criteria criteria(params::facet_angle = 30, params::facet_size = facetSize,
                      params::facet_distance = facetSize / 10);
    CGAL::Mesh_error_code code = CGAL::CGAL_MESH_3_NO_ERROR;
    C3t3 c3t3;
    lastCgalWarning.clear();
    CGAL::Failure_function previous = CGAL::set_warning_handler(RecordCgalWarning);
    try {
        c3t3 = CGAL::make_mesh_3<C3t3>(
            domain, criteria, params::no_perturb(), params::no_exude(), params::manifold(),
            params::mesh_3_options(params::maximal_number_of_vertices = vertexBudget,
                                   params::pointer_to_error_code = &code));
    } catch (const std::exception &e) {
        CGAL::set_warning_handler(previous);
        throw SceneError(obj.loc, what + ": CGAL failed: " + e.what());
    }
    CGAL::set_warning_handler(previous);
    if (code == CGAL::CGAL_MESH_3_MAXIMAL_NUMBER_OF_VERTICES_REACHED)
        throw SceneError(obj.loc, what + ": meshing stopped at " + std::to_string(vertexBudget) +
                                      " vertices (the --max-vertices budget left); lower "
                                      "--resolution or raise --max-vertices");

    // Boundary facets of the complex, oriented from the cell inside the object outwards.
    ObjectMesh out;
    out.cgalVertices = c3t3.triangulation().number_of_vertices();
    out.vertexTolerance = 0.5 * segmentTol;
    std::unordered_map<const void *, int> vertexIndex;
    auto indexOf = [&](Tr::Vertex_handle v) {
        auto [it, added] = vertexIndex.try_emplace(&*v, int(out.vertices.size()));
        if (added) out.vertices.push_back(ToZs(v->point().point()));
        return it->second;
    };
    for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
        Tr::Cell_handle cell = f->first;
        int opposite = f->second;
        if (!c3t3.is_in_complex(cell)) {
            Tr::Facet mirror = c3t3.triangulation().mirror_facet(*f);
            cell = mirror.first;
            opposite = mirror.second;
        }
        std::array<int, 3> t;
        for (int k = 0, m = 0; k < 4; ++k)
            if (k != opposite) t[m++] = indexOf(cell->vertex(k));
        // The inside cell's fourth vertex is behind the facet: the normal must point away.
        const Point3 inner = ToZs(cell->vertex(opposite)->point().point());
        const Point3 &a = out.vertices[t[0]], &b = out.vertices[t[1]], &c = out.vertices[t[2]];
        if (Dot(Cross(b - a, c - a), a - inner) < 0) std::swap(t[1], t[2]);
        out.triangles.push_back(t);
    }
    if (out.triangles.empty()) {
        std::string msg = what + ": CGAL found no surface facets";
        if (!lastCgalWarning.empty())
            msg += " (" + lastCgalWarning.substr(0, lastCgalWarning.find('\n')) + ")";
        if (required) throw SceneError(obj.loc, msg);
        warnings.push_back(obj.loc.ToString() + ": warning: " + msg + "; left out");
        return {};
    }

    // Chordal error on a sample of facets.
    const size_t stride = std::max<size_t>(1, out.triangles.size() / 20000);
    for (size_t i = 0; i < out.triangles.size(); i += stride) {
        const auto &t = out.triangles[i];
        const Point3 &a = out.vertices[t[0]], &b = out.vertices[t[1]], &c = out.vertices[t[2]];
        Vec3 n = Cross(b - a, c - a);
        if (!(Length(n) > 0)) continue;
        out.maxCentroidDistance = std::max(out.maxCentroidDistance,
                                           DistanceToSurface(inside, (a + b + c) / 3, Normalize(n),
                                                             facetSize, out.vertexTolerance));
    }
    return out;
}

}  // namespace

MeshResult MeshObjects(const SceneDesc &scene, const MesherOptions &options) {
    if (options.resolution < kMinMeshResolution || options.resolution > kMaxMeshResolution)
        throw std::invalid_argument(
            "--resolution must be in " + std::to_string(kMinMeshResolution) + ".." +
            std::to_string(kMaxMeshResolution) + ", got " + std::to_string(options.resolution));
    const int count = int(scene.objects.size());
    if (options.object < -1 || options.object >= count)
        throw std::invalid_argument("--object " + std::to_string(options.object) +
                                    ": the scene has " + std::to_string(count) + " object" +
                                    (count == 1 ? "" : "s") +
                                    (count > 0 ? " (0.." + std::to_string(count - 1) + ")" : ""));
    if (options.box && (options.box->IsEmpty() || !options.box->IsFinite()))
        throw std::invalid_argument("--box must be finite with min <= max on every axis");

    const auto start = std::chrono::steady_clock::now();
    MeshResult result;
    BuiltObjects built = BuildObjects(scene, "");
    size_t used = 0;
    for (int i = 0; i < count; ++i) {
        if (options.object >= 0 && i != options.object) continue;
        if (used + 4 > options.maxVertices)
            throw SceneError(scene.objects[i].loc, ObjectName(scene.objects[i], i) +
                                                       ": no vertices left of --max-vertices " +
                                                       std::to_string(options.maxVertices));
        ObjectMesh m = MeshOne(*built.shapes[i], scene.objects[i], i, options,
                               options.maxVertices - used, options.object >= 0, result.warnings);
        if (m.triangles.empty()) continue;
        used += m.cgalVertices;
        const int base = int(result.mesh.vertices.size());
        result.mesh.vertices.insert(result.mesh.vertices.end(), m.vertices.begin(),
                                    m.vertices.end());
        for (const auto &t : m.triangles)
            result.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
        result.stats.objects++;
        result.stats.vertexTolerance = std::max(result.stats.vertexTolerance, m.vertexTolerance);
        result.stats.maxCentroidDistance =
            std::max(result.stats.maxCentroidDistance, m.maxCentroidDistance);
    }
    if (result.mesh.triangles.empty())
        throw SceneError(FileLoc{scene.path}, "no object of the scene gave a surface to mesh");
    result.stats.vertices = result.mesh.vertices.size();
    result.stats.triangles = result.mesh.triangles.size();
    result.stats.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace zs
