// The scene model: plain, validated data with source locations. Importers produce it, the renderer
// builds shapes from it (core/build/build.h), exporters write it. One struct per object kind, held
// in ObjectDesc::shape, a std::variant: an exporter that forgets a kind fails to compile.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/math/transform.h"
#include "core/math/vecmath.h"
#include "core/model/blob_desc.h"
#include "core/model/limits.h"
#include "core/model/material.h"
#include "core/model/mesh_desc.h"
#include "core/model/primitive_desc.h"
#include "core/model/superquadric_desc.h"

namespace zs {

// A place in an input file; line and column are 1-based (0 = unknown).
struct FileLoc {
    std::string file;
    int line = 0, column = 0;
    std::string ToString() const;  // "file:line:col"
};

// Any error in a scene: prints "file:line:col: error: message".
class SceneError : public std::runtime_error {
  public:
    SceneError(FileLoc loc, const std::string &message);
    const FileLoc &Loc() const { return loc_; }
    const std::string &Message() const { return message_; }

  private:
    FileLoc loc_;
    std::string message_;
};

// ---- camera, lights, settings -------------------------------------------------------------------

// POV-Ray's camera. Applied in this order, as POV-Ray applies a camera written in this order:
// direction/right/up, then angle (rescales direction), then look_at (turns the frame, keeping sky
// up).
struct CameraDesc {
    enum class Type { Perspective, Orthographic };
    Type type = Type::Perspective;
    Point3 location{0, 0, 0};
    Vec3 direction{0, 0, 1};
    std::optional<Vec3> right;  // default <width/height, 0, 0>: square pixels (POV-Ray: 1.33)
    Vec3 up{0, 1, 0};
    Vec3 sky{0, 1, 0};
    std::optional<double> angle;  // horizontal field of view, degrees
    std::optional<Point3> lookAt;
    FileLoc loc;
};

// POV-Ray's light_source. A point light by default; a spotlight or cylinder lights a cone or a
// cylinder around the axis from position to pointAt; an area light softens its shadows only
// (its light comes from the position, its shadow rays go to a grid of points across axis1 x
// axis2).
struct LightDesc {
    enum class Type { Point, Spot, Cylinder };
    Type type = Type::Point;
    Point3 position{0, 0, 0};
    RGB color{1, 1, 1};
    Point3 pointAt{0, 0, 1};
    // Spotlight: degrees from the axis (full light within radius, none beyond falloff);
    // cylinder: distances from the axis. tightness: the cosine's exponent.
    double radius = 30, falloff = 45, tightness = 0;
    bool parallel = false;    // rays parallel to position → pointAt
    bool shadowless = false;  // no shadows, no highlights (POV-Ray's fill light)
    // fade_power > 0 with fade_distance > 0: 2 / (1 + (d / fade_distance)^fade_power).
    double fadeDistance = 0, fadePower = 0;
    // area_light axis1, axis2, size1, size2 (size1 = 0: none).
    Vec3 axis1{0, 0, 0}, axis2{0, 0, 0};
    int size1 = 0, size2 = 0;
    int adaptive = 100;  // POV-Ray's default: every grid point sampled
    bool jitter = false, circular = false, orient = false;
    FileLoc loc;
    static LightDesc PointLight(const Point3 &position, const RGB &color) {
        LightDesc l;
        l.position = position;
        l.color = color;
        return l;
    }
    bool IsArea() const { return size1 > 0 && size2 > 0 && (size1 > 1 || size2 > 1); }
    // The light moved by t (its points as points, its area axes as vectors).
    LightDesc Transformed(const Transform &t) const {
        LightDesc l = *this;
        l.position = t.ApplyPoint(position);
        l.pointAt = t.ApplyPoint(pointAt);
        l.axis1 = t.ApplyVector(axis1);
        l.axis2 = t.ApplyVector(axis2);
        return l;
    }
};

// POV-Ray 3.7's adaptive antialiasing, as its options +A<threshold> +AM<method> +R<depth>
// +J<jitter> and Antialias_Gamma set it (core/render/antialias.h has the methods).
struct AdaptiveAntialias {
    int method = 0;          // 0: off; 1: POV-Ray's +AM1 (non-adaptive); 2: +AM2 (adaptive)
    double threshold = 0.3;  // +A: neighbours this far apart (summed |difference|) supersample
    int depth = 3;           // +R: method 1's grid side, method 2's subdivision levels (1..9)
    double jitter = 0;       // +J: jitter amount in [0, 1] (0: -J)
    double gamma = 2.5;      // Antialias_Gamma: colours are compared as value^(1/gamma)
    bool On() const { return method != 0; }
};

struct RenderSettings {
    int width = 320, height = 240;
    int antialias = 1;           // samples per pixel side (1 = one ray through each pixel centre)
    AdaptiveAntialias adaptive;  // when on, used instead of the antialias grid
    int maxDepth = 5;            // rays on a path (POV-Ray's max_trace_level)
    // A reflected or transmitted ray whose share of the pixel is below this is not traced
    // (POV-Ray's adc_bailout; its default is 1/255, the native default 0 traces every ray).
    double adcBailout = 0;
    // POV-Ray before 3.7: a transparent surface's own light is scaled by 1 - filter × max(rgb) -
    // transmit, not 1 - filter - transmit (set by the importer for scenes without #version 3.7).
    bool legacyOpacity = false;
    // POV-Ray 3.7's gamma (its assumed_gamma): the renderer computes in this working gamma, and
    // the linear image is its decoding, value^workingGamma (1: linear, the native default).
    double workingGamma = 1;
    // POV-Ray 3.7 switches gamma handling off for a scene before 3.7 without assumed_gamma: the
    // file gets the computed values as they are, unencoded (the linear image is then their sRGB
    // decoding, so that the sRGB writer puts them back).
    bool gammaOff = false;
    // global_settings { irid_wavelength }: the wavelengths (in POV-Ray's units) irid's film
    // interference is computed for, red, green and blue.
    RGB iridWavelength{0.70, 0.52, 0.48};
    std::string solver = "auto";
    // Target error of every hit distance, in scene units (like POV-Ray's isosurface `accuracy`,
    // but for every method: solvers stop once the root is that close); 0: full double precision.
    double accuracy = 0;
};

// ---- background ---------------------------------------------------------------------------------

// A pigment on its own (a sky sphere's layer): a colour, or a pattern whose objectFromPattern
// maps pattern space to ray directions.
struct SkyPigment {
    ColorFT color;
    std::shared_ptr<const PigmentDesc> pattern;
    bool operator==(const SkyPigment &o) const {
        return color == o.color &&
               (pattern == o.pattern || (pattern && o.pattern && *pattern == *o.pattern));
    }
};

// POV-Ray's sky_sphere: what a ray that hits nothing sees in its direction, the layers in the
// order written (the last on top), over the background colour.
struct SkySphereDesc {
    std::vector<SkyPigment> layers;
    RGB emission{1, 1, 1};
    bool operator==(const SkySphereDesc &o) const = default;
};

// POV-Ray's fog: constant (type 1) or ground fog (type 2, densest below offset along up, thinning
// over alt), with optional turbulence of its density.
struct FogDesc {
    int type = 1;
    double distance = 0;  // the distance at which 1/e of the light gets through
    ColorFT color;
    Vec3 turbulence{0, 0, 0};  // 0: none
    double turbDepth = 0.5;
    int octaves = 6;
    float omega = 0.5f, lambda = 2.0f;
    double offset = 0, alt = 1;
    Vec3 up{0, 1, 0};
    FileLoc loc;
};

// rainbow { }: a colour map over the angle between a ray and the antisolar `direction`, laid over
// what the ray sees and faded by its depth (POV-Ray's ComputeRainbow; several rainbows average).
// Angles in degrees as the SDL writes them: the map spans [angle - width/2, angle + width/2];
// arc_angle bounds the arc around `up` and it fades out from falloff_angle; where the scene
// gives neither, both are POV-Ray's default half-angle of 180 radians (which bounds nothing, and
// from which a falloff_angle given alone fades), kept as kRainbowNoArc degrees.
inline constexpr double kRainbowNoArc = 180 * 360 / 3.14159265358979323846;
struct RainbowDesc {
    double angle = 0, width = 0;
    double distance = 1e7;  // POV-Ray's MAX_DISTANCE: depth over which the scene shows through
    double jitter = 0;      // zeroset's deterministic offsets
    Vec3 direction{0, 0, 1}, up{0, 1, 0};
    double arcAngle = kRainbowNoArc, falloffAngle = kRainbowNoArc;
    std::vector<ColorMapEntry> colorMap;
    FileLoc loc;
};

// ---- transforms ---------------------------------------------------------------------------------

struct TransformOp {
    enum class Kind { Translate, Rotate, Scale, Matrix };
    Kind kind = Kind::Translate;
    Vec3 v{0, 0, 0};             // translate / rotate (degrees) / scale
    std::array<double, 12> m{};  // Matrix: POV-Ray's `matrix <...>` order
    FileLoc loc;
};

// A list of transforms applied in the order written (POV-Ray's rule).
struct TransformDesc {
    std::vector<TransformOp> ops;
    Transform Compose() const;  // renderFromObject
    bool Empty() const { return ops.empty(); }
};

// ---- object kinds -------------------------------------------------------------------------------

struct ObjectDesc;

struct CsgDesc {
    enum class Op { Union, Intersection, Difference, Merge };
    Op op = Op::Union;
    std::vector<ObjectDesc> children;  // difference: the first minus all the others
};

using ShapeDesc = std::variant<SphereDesc, PlaneDesc, BoxDesc, QuadricDesc, TorusDesc, PolyDesc,
                               CsgDesc, SuperellipsoidDesc, RatioquadricDesc, IsosurfaceDesc,
                               BlobDesc, BlobTreeDesc, MeshDesc>;

struct ObjectDesc {
    ShapeDesc shape;
    std::string name;                  // optional, for messages and comments
    std::string materialName;          // empty: inline, inherited or default
    std::optional<Material> material;  // resolved: the object's own (named or inline), if any
    TransformDesc transform;
    // Both restrict the object to the inside of another object. bounded_by also gives the solver
    // its interval; natively the two mean the same (POV-Ray's bounded_by alone may let parts of an
    // infinite surface show through; the exporter writes both to be exact).
    std::shared_ptr<const ObjectDesc> boundedBy, clippedBy;
    // How bounded_by acts. Clip (native): as above. Ray: POV-Ray's own rule (objects.cpp,
    // Ray_In_Bound): the bound only decides which rays test the object (those that hit it or
    // start inside it), and the object is not clipped, so an infinite surface shows beyond the
    // bound along those rays. The SDL importer keeps POV-Ray's rule; the exporter writes it back
    // as bounded_by alone.
    enum class BoundMode { Clip, Ray };
    BoundMode boundMode = BoundMode::Clip;
    bool inverse = false;  // POV-Ray's `inverse`: swap inside and outside
    // POV-Ray's object flags (a CSG's reach its children): not seen by camera rays (and the
    // rays they refract into), by rays with a reflection on their path, or by shadow rays.
    bool noImage = false, noReflection = false, noShadow = false;
    // POV-Ray's double_illuminate (on a CSG, its whole tree): lit on both sides, light from
    // behind the surface as from in front.
    bool doubleIlluminate = false;
    std::string solver;    // empty: the run's solver
    double accuracy = -1;  // scene units; < 0: the CSG parent's, else the run's
    // POV-Ray's `sturm` as a .pov set it on a poly, torus or blob (false: POV-Ray's closed-form
    // solver). zeroset's solvers are exact either way; a POV-Ray export writes it back, so that
    // POV-Ray renders the re-export as it renders the original (compare's witness). Unset (a
    // native scene): the export picks Sturm for cubics, quartics and blobs.
    std::optional<bool> povSturm;
    FileLoc loc;
};

// ---- the scene ----------------------------------------------------------------------------------

struct SceneDesc {
    int version = 1;
    std::string path;  // the file it came from ("<builtin>" for the showcase)
    CameraDesc camera;
    std::vector<LightDesc> lights;
    RGB background{0, 0, 0};
    std::optional<SkySphereDesc> skySphere;
    std::vector<FogDesc> fogs;
    std::vector<RainbowDesc> rainbows;
    int noiseGenerator = 2;     // for the fog's turbulence (global_settings { noise_generator })
    RGB ambientLight{1, 1, 1};  // POV-Ray's global_settings { ambient_light }
    std::map<std::string, Material> materials;
    std::vector<ObjectDesc> objects;
    RenderSettings settings;
    // The bounds it was imported under (not part of the file): Validate() checks them, the
    // renderer obeys the isosurface ones.
    Limits limits;
};

// Checks what the types cannot: positive radii, degrees within kMaxPolyDegree, invertible
// transforms, a camera that can look, known solver names, and scene.limits (object
// count, CSG depth, mesh, blob and expression sizes). Throws SceneError at the offending place.
// Safe on any depth: the depth is measured without recursion before anything recurses.
void Validate(const SceneDesc &scene);

// Where a field of a shape was written ("radius", "corner1", "sheets", ...; "" for the shape as
// a whole): how an importer lets the model's checks report at the field's own place.
using FieldPlace = std::function<FileLoc(std::string_view field)>;

// The checks of one object kind, the only ones (Validate calls them on every object): importers
// call them where they finish reading a kind, so that a message carries the place of the field
// it is about. A CSG's children are not visited here.
void ValidateShape(const ShapeDesc &shape, const FieldPlace &at, const Limits &limits);
// The same, every message at `loc`.
void ValidateShape(const ShapeDesc &shape, const FileLoc &loc, const Limits &limits);

// How many objects deep o is (1: no children, bounded_by or clipped_by), without recursion.
int64_t ObjectDepth(const ObjectDesc &o);
// The message for an object nested deeper than Limits::csgDepth.
std::string CsgDepthMessage(const Limits &limits);

// The same scene with every object (CSG children, bounds and clips included) solved by `solver`,
// whatever the file says: the reference re-traces of compare and bench use it.
SceneDesc WithSolver(const SceneDesc &scene, const std::string &solver);

inline constexpr int kMaxPolyDegree = 16;
inline constexpr size_t kMaxMeshTriangles = 50'000'000;  // the default of Limits::meshTriangles
// Limits of RenderSettings; beyond them a value is more likely a typo than a wish (the image
// size is Limits::imageSide / imagePixels; this is its default).
inline constexpr int kMaxImageSide = 16384;
inline constexpr int kMaxAntialias = 16;
inline constexpr int kMaxTraceDepth = 256;  // POV-Ray's max_trace_level limit

}  // namespace zs
