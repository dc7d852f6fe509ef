// POV-Ray's patterns: see pattern.h. Each formula is POV-Ray 3.7's as its documentation states it
// and its renders show it; the constants (the 1e-10 nudges, the 1.00001 wrap, the hexagon grid's
// 6 x 6 blocks) are the ones POV-Ray's images depend on.
#include "core/render/pattern.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/expr/expr.h"
#include "core/render/noise.h"

namespace zs {

namespace {

constexpr double kPovEpsilon = 1e-10;
constexpr double kTwoPi = 6.283185307179586;

// 0 at the origin, falling to 0 at distance 1 and beyond: POV-Ray's density clip for boxed,
// spherical, cylindrical and planar (1 below 0, 0 above 1, else 1 - v).
double ClipDensity(double v) { return v < 0 ? 1 : v > 1 ? 0 : 1 - v; }

double Frac(double v) { return v - std::floor(v); }

bool IsBlack(const Vec3 &v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// sin(2 pi v), antisymmetric in v (POV-Ray's cycloidal).
double Cycloidal(double v) {
    return v >= 0 ? std::sin(Frac(v) * kTwoPi) : -std::sin(Frac(-v) * kTwoPi);
}

// 0 → 1 → 0 over each unit interval.
double TriangleWave(double v) {
    const double offset = v >= 0 ? Frac(v) : v + 1 + std::floor(std::abs(v));
    return offset >= 0.5 ? 2 * (1 - offset) : 2 * offset;
}

int Checker(const Point3 &p) {
    // In doubles: the parity of the sum of the three cells (no integer overflow far out).
    const double sum = std::floor(p.x + kPovEpsilon) + std::floor(p.y + kPovEpsilon) +
                       std::floor(p.z + kPovEpsilon);
    return std::fmod(sum, 2.0) != 0 ? 1 : 0;
}

// Hexagons in the x-z plane, three colours, tiled by a 6 x 6 grid of half-triangle blocks.
int Hexagon(const Point3 &p) {
    constexpr double kX = 0.5, kZ = 0.866025404;  // half a side, a triangle's height
    const double x = std::abs(p.x);
    const double z = p.z < 0 ? 5.196152424 - std::abs(p.z) : p.z;  // no mirror across x
    double xs = x / kX, zs = z / kZ;
    xs -= std::floor(xs / 6) * 6;
    zs -= std::floor(zs / 6) * 6;
    const int xm = int(std::floor(xs)) % 6, zm = int(std::floor(zs)) % 6;
    // Blocks whose colour depends on (xm, zm) only; blocks 1 and 4 are split diagonally.
    static const int kEdge[6] = {0, 1, 1, 2, 2, 0};    // xm 0, 5
    static const int kMiddle[6] = {2, 2, 0, 0, 1, 1};  // xm 2, 3
    if (xm == 0 || xm == 5) return kEdge[zm];
    if (xm == 2 || xm == 3) return kMiddle[zm];
    double xl = xs - xm;
    const double zl = zs - zm;
    if ((xm + zm) % 2 == 1) xl = 1 - xl;  // a negative slope, flipped
    if (xl == 0) xl = 0.0001;
    static const int kBelow[6] = {0, 2, 1, 0, 2, 1};  // zl / xl < 1
    static const int kAbove[6] = {2, 1, 0, 2, 1, 0};
    return zl / xl < 1 ? kBelow[zm] : kAbove[zm];
}

// The fractional part in [0, 1) of v / size, with POV-Ray's truncation toward zero.
double BrickFrac(double v) {
    double f = v - std::trunc(v);
    return f < 0 ? f + 1 : f;
}

// 0 in the mortar, 1 in a brick: courses of height size.y, alternate courses offset by half a
// brick in x and z.
int Brick(const Point3 &p, const Vec3 &size, double mortar) {
    const double fudge = kPovEpsilon + mortar;
    const double x = p.x + fudge, y = p.y + fudge, z = p.z + fudge;
    if (BrickFrac(y / size.y) <= mortar / size.y) return 0;
    const double course = BrickFrac(y / size.y * 0.5);  // <= 0.5: an odd course
    const bool odd = course <= 0.5;
    if (BrickFrac(x / size.x + (odd ? 0 : 0.5)) <= mortar / size.x) return 0;
    if (BrickFrac(z / size.z + (odd ? 0.5 : 0)) <= mortar / size.z) return 0;
    return 1;
}

// The angle around the z axis in [0, 2 pi), zero along -y, as POV-Ray's spirals measure it.
double SpiralAngle(double x, double y, double rad) {
    if (rad == 0) return 0;
    return x < 0 ? 1.5 * M_PI - std::asin(y / rad) : 0.5 * M_PI + std::asin(y / rad);
}

TurbulenceParams Turb(const PatternDesc &pat) { return {pat.octaves, pat.omega, pat.lambda}; }

// Granite: six octaves of |1 - 2 noise| (clipped at 0.5) over 4 p.
double Granite(const Point3 &p, int gen) {
    double value = 0, freq = 1;
    for (int i = 0; i < 6; ++i, freq *= 2) {
        const double n = Noise(p * (4.0 * freq), gen);
        const double t = gen == 1 ? std::abs(0.5 - n) : std::min(std::abs(1 - 2 * n), 0.5);
        value += t / freq;
    }
    return value;
}

// Wrinkles: ten octaves of noise, halving in amplitude and doubling in frequency.
double Wrinkles(const Point3 &p, int gen) {
    auto octave = [&](const Point3 &q) {
        return gen > 1 ? std::clamp(Noise(q, gen) * 2 - 0.5, 0.0, 1.0) : Noise(q, gen);
    };
    double value = octave(p), lambda = 2, omega = 0.5;
    for (int i = 1; i < 10; ++i, lambda *= 2, omega *= 0.5) value += omega * octave(p * lambda);
    return value / 2;
}

// Cells: one random value per unit cube.
double Cells(const Point3 &p) {
    auto cell = [](double v) { return int(std::floor(v + kPovEpsilon)); };
    return std::min(PatternRandom(size_t(Hash3(cell(p.x), cell(p.y), cell(p.z)))), 1.0);
}

// Crackle's random points: one per unit cube, at a hash of the cube, and the 81 cubes a point
// of the centre cube can have its nearest three in (offsets up to 2, at most one of them 2).
struct CrackleCells {
    int x = 0, y = 0, z = 0;
    bool valid = false;
    Point3 points[81];
};

const std::array<std::array<int, 3>, 81> &CrackleOffsets() {
    static const std::array<std::array<int, 3>, 81> k = [] {
        std::array<std::array<int, 3>, 81> t{};
        size_t n = 0;
        for (int a = -2; a <= 2; ++a)
            for (int b = -2; b <= 2; ++b)
                for (int c = -2; c <= 2; ++c)
                    if ((std::abs(a) == 2) + (std::abs(b) == 2) + (std::abs(c) == 2) <= 1)
                        t[n++] = {a, b, c};
        return t;
    }();
    return k;
}

double Crackle(const PatternDesc &pat, const Point3 &p) {
    const int cx = int(std::floor(p.x - kPovEpsilon)), cy = int(std::floor(p.y - kPovEpsilon)),
              cz = int(std::floor(p.z - kPovEpsilon));
    // Neighbouring evaluations usually share the cube: its points are kept per thread.
    thread_local CrackleCells cache;
    if (!cache.valid || cache.x != cx || cache.y != cy || cache.z != cz) {
        const auto &offsets = CrackleOffsets();
        for (size_t i = 0; i < 81; ++i) {
            const int x = cx + offsets[i][0], y = cy + offsets[i][1], z = cz + offsets[i][2];
            const size_t seed = size_t(Hash3(x, y, z));
            cache.points[i] = {x + PatternRandom(seed), y + PatternRandom(seed + 1),
                               z + PatternRandom(seed + 2)};
        }
        cache.x = cx, cache.y = cy, cache.z = cz, cache.valid = true;
    }
    const double metric = pat.crackleMetric;
    auto distance = [&](const Point3 &q) {
        const Vec3 d = q - p;
        if (metric == 2) return d.x * d.x + d.y * d.y + d.z * d.z;
        if (metric == 1) return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
        return std::pow(std::abs(d.x), metric) + std::pow(std::abs(d.y), metric) +
               std::pow(std::abs(d.z), metric);
    };
    // The three smallest distances (in the metric's power), and the nearest point, in POV-Ray's
    // order of comparisons (ties keep the earlier point).
    double d1 = distance(cache.points[0]), d2 = distance(cache.points[1]),
           d3 = distance(cache.points[2]);
    size_t nearest = 0;
    if (d2 < d1) std::swap(d1, d2), nearest = 1;
    if (d3 < d1) std::swap(d1, d3), nearest = 2;
    if (d3 < d2) std::swap(d2, d3);
    for (size_t i = 3; i < 81; ++i) {
        const double d = distance(cache.points[i]);
        if (d < d1) {
            d3 = d2, d2 = d1, d1 = d, nearest = i;
        } else if (d < d2) {
            d3 = d2, d2 = d;
        } else if (d < d3) {
            d3 = d;
        }
    }
    if (pat.crackleOffset != 0) {
        const double o = metric == 2   ? pat.crackleOffset * pat.crackleOffset
                         : metric == 1 ? pat.crackleOffset
                                       : std::pow(pat.crackleOffset, metric);
        d1 += o, d2 += o, d3 += o;
    }
    double v;
    const Vec3 &form = pat.crackleForm;
    if (pat.crackleSolid)
        v = Noise(cache.points[nearest], pat.noiseGenerator);
    else if (metric == 2)
        v = form.x * std::sqrt(d1) + form.y * std::sqrt(d2) + form.z * std::sqrt(d3);
    else if (metric == 1)
        v = form.x * d1 + form.y * d2 + form.z * d3;
    else
        v = form.x * std::pow(d1, 1 / metric) + form.y * std::pow(d2, 1 / metric) +
            form.z * std::pow(d3, 1 / metric);
    return std::clamp(v, 0.0, 1.0);
}

// Ripples' and waves' sources: the unit DNoise at <i, 0, 0> for source i, and waves' relative
// frequencies drawn by POV-Ray's generator from its fixed seed.
struct WaveSource {
    Vec3 at;
    double frequency;
};
const std::vector<WaveSource> &WaveSources() {
    static const std::vector<WaveSource> k = [] {
        std::vector<WaveSource> t;
        uint32_t x = uint32_t(-560851967);
        for (int i = 0; i < kMaxPatternWaves; ++i) {
            x = x * 1812433253u + 12345u;
            t.push_back({Normalize(DNoise({double(i), 0, 0})),
                         double((x >> 16) & 0x7FFF) * 0.000030518509476 + 0.01});
        }
        return t;
    }();
    return k;
}

// Ripples (equal frequencies) and waves (each source's own, its amplitude 1 / frequency); the
// pattern's frequency and phase act here and again on the value, as in POV-Ray.
double Waves(const PatternDesc &pat, const Point3 &p, bool ripples) {
    const int n = std::clamp(pat.waves, 1, kMaxPatternWaves);
    const std::vector<WaveSource> &sources = WaveSources();
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const WaveSource &w = sources[size_t(i)];
        double length = Length(p - w.at);
        if (length == 0) length = 1;
        const double f = ripples ? 1 : w.frequency;
        sum += Cycloidal(length * pat.frequency * f + pat.phase) / f;
    }
    return ripples ? 0.5 * (1 + sum / n) : 0.2 * (2.5 + sum / n);
}

double Shaped(const PatternDesc &pat, double v);  // defined below

// A function pattern's calls: pattern functions give their pattern's value, pigment functions
// one of their colour's components (the order of FunctionPatternNames).
class FunctionCalls final : public ExprCalls {
  public:
    explicit FunctionCalls(const FunctionPatternDesc &f) : f_(f) {}
    double Call(int index, double x, double y, double z) const override {
        for (const FunctionPatternDesc::Called &c : f_.functions) {
            const int count = c.pigment ? kPigmentFunctionMemberCount : 1;
            if (index >= count) {
                index -= count;
                continue;
            }
            if (!c.source) return 0;
            const Point3 q = c.source->objectFromPattern.ApplyInversePoint({x, y, z});
            // POV-Ray's f_pattern: the warped point's shaped value (a discrete pattern's cell
            // index as it is: POV-Ray gives those patterns no frequency).
            if (!c.pigment) return PatternValue(c.source->pattern, q);
            const ColorFT col = PigmentColor(*c.source, q);
            switch (index) {
                case 0:
                    return col.rgb.r;
                case 1:
                    return col.rgb.g;
                case 2:
                    return col.rgb.b;
                case 3:
                    return col.filter;
                case 4:
                    return col.transmit;
                default:
                    return col.rgb.Grey();
            }
        }
        return 0;
    }

  private:
    const FunctionPatternDesc &f_;
};

// Quilted: the offset from the unit cell's centre, scaled by POV-Ray's cubic in its length
// (Bezier values 0, control0, control1, 1, times 1 / sqrt(3/4)); the pigment's value is the
// mean of its components' magnitudes, the normal is pushed along it.
Vec3 QuiltedOffset(const PatternDesc &pat, const Point3 &p) {
    const Vec3 v{p.x - std::floor(p.x) - 0.5, p.y - std::floor(p.y) - 0.5,
                 p.z - std::floor(p.z) - 0.5};
    const double t = Length(v), s = 1 - t;
    constexpr double kInvSqrt34 = 1.154700538;  // POV-Ray's rounded 1 / sqrt(3/4)
    const double cubic =
        (t * t * t + 3 * t * s * s * pat.control0 + 3 * t * t * s * pat.control1) * kInvSqrt34;
    return v * cubic;
}

double RawValue(const PatternDesc &pat, const Point3 &p) {
    using K = PatternDesc::Kind;
    const int gen = pat.noiseGenerator;
    switch (pat.kind) {
        case K::Bozo:
            return Noise(p, gen);
        case K::Granite:
            return Granite(p, gen);
        case K::Wrinkles:
            return Wrinkles(p, gen);
        case K::Dents: {
            const double n = Noise(p, gen);
            return n * n * n;
        }
        case K::Agate: {
            const double t = pat.agateTurbulence * Turbulence(p, Turb(pat), gen);
            const double n = 0.5 * (Cycloidal(1.3 * t + 1.1 * p.z) + 1);
            return n < 0 ? 0 : std::pow(std::min(1.0, n), 0.77);
        }
        case K::Gradient: {
            const double v = Dot(p, pat.gradient);
            return v > 1 ? std::fmod(v, 1.0) : v;
        }
        case K::Radial:
            if (std::abs(p.x) < 0.001 && std::abs(p.z) < 0.001) return 0.25;
            return 0.25 + (std::atan2(p.x, p.z) + M_PI) / kTwoPi;
        case K::Onion:
            return std::fmod(Length(p), 1.0);
        case K::Spiral1:
        case K::Spiral2: {
            const double rad = std::sqrt(p.x * p.x + p.y * p.y);
            const double turb =
                pat.turbulence.x != 0 ? pat.turbulence.x * Turbulence(p, Turb(pat), gen) : 0.0;
            const double arm = p.z + rad + pat.arms * SpiralAngle(p.x, p.y, rad) / kTwoPi + turb;
            return pat.kind == K::Spiral1 ? arm : TriangleWave(rad) + TriangleWave(arm);
        }
        case K::Boxed:
            return ClipDensity(std::max(std::abs(p.x), std::max(std::abs(p.y), std::abs(p.z))));
        case K::Spherical:
            return ClipDensity(Length(p));
        case K::Cylindrical:
            return ClipDensity(std::sqrt(p.x * p.x + p.z * p.z));
        case K::Planar:
            return ClipDensity(std::abs(p.y));
        case K::Wood: {
            double x = p.x, y = p.y;
            if (pat.turbulence.x != 0 || pat.turbulence.y != 0) {
                const Vec3 t = DTurbulence(p, Turb(pat));
                x += Cycloidal((p.x + t.x) * pat.turbulence.x);
                y += Cycloidal((p.y + t.y) * pat.turbulence.y);
            }
            return std::sqrt(x * x + y * y);
        }
        case K::Marble:
            return p.x +
                   (pat.turbulence.x != 0 ? pat.turbulence.x * Turbulence(p, Turb(pat), gen) : 0.0);
        case K::Leopard: {
            const double s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3;
            return s * s;
        }
        case K::Cells:
            return Cells(p);
        case K::Crackle:
            return Crackle(pat, p);
        case K::Ripples:
        case K::Waves:
            return Waves(pat, p, pat.kind == K::Ripples);
        case K::PigmentPattern:
            if (!pat.pigment) return 0;
            return PigmentColor(*pat.pigment, pat.pigment->objectFromPattern.ApplyInversePoint(p))
                .rgb.Grey();
        case K::ImageMap:
            return pat.image ? ImageMapColor(*pat.image, p).rgb.Grey() : 0;
        case K::Function: {
            if (!pat.function) return 0;
            const double v = FunctionPatternValue(*pat.function, p);
            return v > 1 ? std::fmod(v, 1.0) : v;
        }
        case K::Quilted: {
            const Vec3 v = QuiltedOffset(pat, p);
            return (std::abs(v.x) + std::abs(v.y) + std::abs(v.z)) / 3;
        }
        case K::Checker:
        case K::Hexagon:
        case K::Brick:
        case K::Average:  // a pigment of pigments (PigmentColor), no value of its own
            break;
    }
    return 0;
}

}  // namespace

namespace {
// Far points are held at 1e9 (POV-Ray holds them at 1e17): the patterns' cell arithmetic stays
// in range, and NaN becomes 0.
Point3 Held(const Point3 &p) {
    auto hold = [](double v) { return std::isnan(v) ? 0.0 : std::clamp(v, -1e9, 1e9); };
    return {hold(p.x), hold(p.y), hold(p.z)};
}
}  // namespace

namespace {
// One warp's step (POV-Ray's Warp_EPoint, case by case).
Point3 Warp(const WarpDesc &w, const Point3 &p) {
    using K = WarpDesc::Kind;
    switch (w.kind) {
        case K::Transform:
            return w.transform.ApplyInversePoint(p);
        case K::Turbulence: {
            const Vec3 t = DTurbulence(p, {w.octaves, w.omega, w.lambda});
            return p + Vec3{t.x * w.turbulence.x, t.y * w.turbulence.y, t.z * w.turbulence.z};
        }
        case K::Repeat: {
            Point3 r = p;
            // The block number in single precision, as POV-Ray keeps it.
            const float block = float(std::floor(p[w.axis] / w.width));
            r[w.axis] = p[w.axis] - double(block) * w.width;
            if (std::isfinite(block) && std::abs(block) < 1e18f && (int64_t(block) & 1)) {
                r = Point3{r.x * w.flip.x, r.y * w.flip.y, r.z * w.flip.z};
                if (w.flip[w.axis] < 0) r[w.axis] = w.width + r[w.axis];
            }
            return r + w.offset * double(block);
        }
        case K::BlackHole: {
            Point3 c = w.center;
            if (w.repeats) {
                int cell[3] = {0, 0, 0};
                for (int k = 0; k < 3; ++k)
                    if (w.repeat[k] >= kPovEpsilon)
                        cell[k] = int(std::clamp(std::floor(p[k] / w.repeat[k]), -1e9, 1e9));
                if (w.uncertain) {
                    const size_t seed = size_t(Hash3(cell[0], cell[1], cell[2]));
                    for (int k = 0; k < 3; ++k)
                        c[k] += PatternRandom(seed + size_t(k)) * w.uncertainty[k];
                }
                for (int k = 0; k < 3; ++k) c[k] += w.repeat[k] * cell[k];
            }
            Vec3 d = p - c;
            const double length = Length(d);
            if (length >= w.radius) return p;
            const double strength =
                std::min(1.0, std::pow((w.radius - length) / w.radius, w.falloff) * w.strength);
            return p + d * (w.inverse ? -strength : strength);
        }
    }
    return p;
}
}  // namespace

Point3 WarpedPoint(const PatternDesc &pat, const Point3 &pIn) {
    using K = PatternDesc::Kind;
    Point3 p = Held(pIn);
    for (const WarpDesc &w : pat.warps) p = Held(Warp(w, p));
    // Classic turbulence displaces the point, except where the pattern uses it itself.
    if (pat.kind == K::Marble || pat.kind == K::Wood || IsBlack(pat.turbulence)) return p;
    const Vec3 t = DTurbulence(p, Turb(pat));
    return p + Vec3{t.x * pat.turbulence.x, t.y * pat.turbulence.y, t.z * pat.turbulence.z};
}

double FunctionPatternValue(const FunctionPatternDesc &f, const Point3 &p) {
    if (!f.program) return 0;
    const FunctionCalls calls(f);
    return f.program->Eval(p.x, p.y, p.z, &calls);
}

double PatternValue(const PatternDesc &pat, const Point3 &p) {
    return PatternValueWarped(pat, WarpedPoint(pat, p));
}

double PatternValueWarped(const PatternDesc &pat, const Point3 &qIn) {
    using K = PatternDesc::Kind;
    const Point3 q = Held(qIn);
    if (pat.kind == K::Checker) return Checker(q);
    if (pat.kind == K::Hexagon) return Hexagon(q);
    if (pat.kind == K::Brick) return Brick(q, pat.brickSize, pat.mortar);
    return Shaped(pat, RawValue(pat, q));
}

namespace {
// A raw value shaped by frequency, phase and the wave (POV-Ray's Evaluate_TPat).
double Shaped(const PatternDesc &pat, double v) {
    // POV-Ray wraps at 1.00001, not 1, so that a value of exactly 1 keeps the map's last colour.
    if (pat.frequency != 0) v = std::fmod(v * pat.frequency + pat.phase, 1.00001);
    if (v < 0) v -= std::floor(v);
    using W = PatternDesc::Wave;
    switch (pat.wave) {
        case W::Ramp:
            return v;
        case W::Sine:
            return (1 + Cycloidal(v)) * 0.5;
        case W::Triangle:
            return TriangleWave(v);
        case W::Scallop:
            return std::abs(Cycloidal(v * 0.5));
        case W::Cubic:
            return v * v * (3 - 2 * v);
        case W::Poly:
            return std::pow(v, pat.exponent);
    }
    return v;
}
}  // namespace

ColorFT ColorMapAt(const std::vector<ColorMapEntry> &map, double v) {
    if (map.empty()) return {};
    if (v >= map.back().value) return map.back().color;
    size_t next = 0;
    while (v > map[next].value) ++next;
    if (next == 0 || v == map[next].value) return map[next].color;
    const ColorMapEntry &a = map[next - 1], &b = map[next];
    const double wa = (b.value - v) / (b.value - a.value);
    return a.color.Lerp(b.color, 1 - wa);
}

namespace {
// A discrete pattern's value as a cell index; past the cells (or NaN) for anything else.
size_t CellIndex(double v) { return v >= 0 && v < 16 ? size_t(v) : 16; }
}  // namespace

namespace {
// [0, n): fmod, moved up by n below 0 (and held below n where rounding lands on it).
double Wrap(double v, double n) {
    double w = std::fmod(v, n);
    if (w < 0) w += n;
    return w < n ? w : 0;
}

// The angle around the y axis from +x toward +z, as a fraction of a turn in [0, 1).
double TurnAroundY(double x, double z, double len) {
    double theta;
    if (z == 0)
        theta = x > 0 ? 0 : M_PI;
    else {
        theta = std::acos(std::clamp(x / len, -1.0, 1.0));
        if (z < 0) theta = kTwoPi - theta;
    }
    return theta / kTwoPi;
}

// The point's place in the image in pixels (u right, v down from the top), as POV-Ray's map
// types put it; false where a `once` image does not reach or the mapping is undefined.
bool ImagePlace(const ImageMapDesc &im, const ImagePixels &px, const Point3 &p, double &u,
                double &v) {
    const double width = float(px.width) * im.repeatU, height = float(px.height) * im.repeatV;
    u = v = 0;
    double x = p.x, y = p.y, z = p.z;
    switch (im.mapType) {
        case 1: {  // spherical
            const double len = std::sqrt(x * x + y * y + z * z);
            if (len == 0) return false;
            x /= len, y /= len, z /= len;
            const double phi = 0.5 + std::asin(std::clamp(y, -1.0, 1.0)) / M_PI;
            const double flat = std::sqrt(x * x + z * z);
            u = (flat == 0 ? 0 : TurnAroundY(x, z, flat)) * width;
            v = phi * height;
            break;
        }
        case 2: {  // cylindrical
            if (im.once && (y < 0 || y > 1)) return false;
            v = std::fmod(y * height, height);
            const double len = std::sqrt(x * x + y * y + z * z);
            if (len == 0) return false;
            x /= len, z /= len;
            const double flat = std::sqrt(x * x + z * z);
            if (flat == 0) return false;
            u = TurnAroundY(x, z, flat) * width;
            break;
        }
        case 5: {  // torus of major radius 1
            const double len = std::sqrt(x * x + z * z);
            if (len == 0) return false;
            const double theta = -TurnAroundY(x, z, len);
            const double r = len - 1, tube = std::sqrt(r * r + y * y);
            double phi = tube == 0 ? 0 : std::acos(std::clamp(-r / tube, -1.0, 1.0));
            if (y > 0) phi = kTwoPi - phi;
            u = -theta * width;
            v = phi / kTwoPi * height;
            break;
        }
        default:  // planar: x across, y up
            if (im.once && (x < 0 || x > 1)) return false;
            u = std::fmod(x * width, width);
            if (im.once && (y < 0 || y > 1)) return false;
            v = std::fmod(y * height, height);
            break;
    }
    u += im.offsetU * -px.width + kPovEpsilon;
    v += im.offsetV * -px.height + kPovEpsilon;
    if (!std::isfinite(u) || !std::isfinite(v)) return false;
    if (im.once && (u >= px.width || v >= px.height || u < 0 || v < 0)) return false;
    u = Wrap(u, px.width);
    v = Wrap(-v, px.height);  // image rows run down
    return true;
}

// The index of the pixel at (x, y), held at the edge of a `once` image, wrapped otherwise.
size_t PixelIndex(const ImageMapDesc &im, const ImagePixels &px, double x, double y) {
    int ix, iy;
    if (im.once) {
        ix = x < 0 ? 0 : x >= px.width ? px.width - 1 : int(x);
        iy = y < 0 ? 0 : y >= px.height ? px.height - 1 : int(y);
    } else {
        ix = std::min(int(Wrap(x, px.width)), px.width - 1);
        iy = std::min(int(Wrap(y, px.height)), px.height - 1);
    }
    return size_t(iy) * size_t(px.width) + size_t(ix);
}

// That pixel's colour, with the map's filter all and transmit all added (POV-Ray's
// no_interpolation).
void ImagePixel(const ImageMapDesc &im, const ImagePixels &px, double x, double y, double out[5]) {
    const float *c = &px.rgbft[PixelIndex(im, px, x, y) * 5];
    out[0] = c[0], out[1] = c[1], out[2] = c[2];
    out[3] = float(c[3] + im.filterAll);
    out[4] = float(c[4] + im.transmitAll);
}

ColorFT ToColorFT(const double c[5]) {
    return {{float(c[0]), float(c[1]), float(c[2])}, float(c[3]), float(c[4])};
}

// The image's colour at pixel coordinates (x, y) as ImagePlace gives them, interpolated as the
// map says (POV-Ray's image_colour_at).
ColorFT ImageColorAt(const ImageMapDesc &im, const ImagePixels &px, double x, double y) {
    double sum[5] = {0, 0, 0, 0, 0}, c[5];
    if (im.interpolate == 0) {
        ImagePixel(im, px, x, y, c);
        return ToColorFT(c);
    }
    x += 0.5, y += 0.5;
    const int ix = int(x), iy = int(y);
    const double fx = x - ix, fy = y - iy;
    if (im.interpolate == 3) {
        // Bicubic: 4 x 4 pixels, Catmull-Rom weights.
        auto weights = [](double t, double w[4]) {
            const double q = 1 - t;
            w[0] = -0.5 * t * q * q;
            w[1] = 0.5 * q * (q * (3 * t + 1) + 1);
            w[2] = 0.5 * t * (t * (3 * q + 1) + 1);
            w[3] = -0.5 * q * t * t;
        };
        double wx[4], wy[4];
        weights(fx, wx);
        weights(fy, wy);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                ImagePixel(im, px, double(ix + i - 2), double(iy + j - 2), c);
                for (int k = 0; k < 5; ++k) sum[k] += c[k] * (wx[i] * wy[j]);
            }
        return ToColorFT(sum);
    }
    // The four pixels around the point: bilinear (2) or by normalized distance (4).
    double w[4];
    if (im.interpolate == 4) {
        const double d[4] = {1 / ((1 - fx) * (1 - fx) + (1 - fy) * (1 - fy)),
                             1 / (fx * fx + (1 - fy) * (1 - fy)),
                             1 / ((1 - fx) * (1 - fx) + fy * fy), 1 / (fx * fx + fy * fy)};
        const double total = d[0] + d[1] + d[2] + d[3];
        for (int i = 0; i < 4; ++i) w[i] = d[i] / total;
    } else {
        w[0] = fx * fy, w[1] = (1 - fx) * fy, w[2] = fx * (1 - fy), w[3] = (1 - fx) * (1 - fy);
    }
    const int corner[4][2] = {{ix, iy}, {ix - 1, iy}, {ix, iy - 1}, {ix - 1, iy - 1}};
    for (int i = 0; i < 4; ++i) {
        ImagePixel(im, px, corner[i][0], corner[i][1], c);
        for (int k = 0; k < 5; ++k) sum[k] += c[k] * w[i];
    }
    return ToColorFT(sum);
}

// POV-Ray's bump_map: the heights (greyscale × amount) at the point's pixel and at the pixels
// one left and one right of the row below make a triangle, whose normal, taken in a frame
// around n (n up, the second axis across n and y), is the new normal. Unchanged outside a
// `once` image.
Vec3 BumpMapNormal(const ImageMapDesc &im, double amount, const Point3 &p, const Vec3 &n) {
    if (!im.pixels || im.pixels->width <= 0 || im.pixels->height <= 0) return n;
    const ImagePixels &px = *im.pixels;
    double x, y;
    if (!ImagePlace(im, px, Held(p), x, y)) return n;
    auto wrap = [](double &v, int size) {
        if (v < 0)
            v += size;
        else if (v >= size)
            v -= size;
    };
    const double h1 = amount * ImageColorAt(im, px, x, y).rgb.Grey();
    x -= 1, y += 1;
    wrap(x, px.width), wrap(y, px.height);
    const double h2 = amount * ImageColorAt(im, px, x, y).rgb.Grey();
    x += 2;
    wrap(x, px.width);
    const double h3 = amount * ImageColorAt(im, px, x, y).rgb.Grey();
    const Vec3 p1{0, h1, 0}, p2{-1, h2, 1}, p3{1, h3, 1};
    const Vec3 bump = Normalize(Cross(p3 - p2, p1 - p2));
    Vec3 up = n, across = Cross(up, Vec3{0, 1, 0});
    double length = Length(across);
    if (length < kPovEpsilon) {
        up = {0, std::abs(n.y - 1) < kPovEpsilon ? 1.0 : -1.0, 0};
        across = {1, 0, 0};
        length = 1;
    }
    across = across * (1 / length);
    const Vec3 third = Normalize(Cross(across, up));
    return across * bump.x + up * bump.y - third * bump.z;
}
}  // namespace

int ImageMaterialNumber(const ImageMapDesc &im, const Point3 &p) {
    if (!im.pixels || im.pixels->width <= 0 || im.pixels->height <= 0) return 0;
    const ImagePixels &px = *im.pixels;
    double x, y;
    if (!ImagePlace(im, px, Held(p), x, y)) return 0;
    if (px.indices.size() == size_t(px.width) * size_t(px.height))
        return px.indices[PixelIndex(im, px, x, y)];
    return int(ImageColorAt(im, px, x, y).rgb.r * 255.0);
}

ColorFT ImageMapColor(const ImageMapDesc &im, const Point3 &p) {
    if (!im.pixels || im.pixels->width <= 0 || im.pixels->height <= 0) return {{1, 1, 1}, 0, 1};
    const ImagePixels &px = *im.pixels;
    double x, y;
    if (!ImagePlace(im, px, Held(p), x, y)) return {{1, 1, 1}, 0, 1};
    return ImageColorAt(im, px, x, y);
}

ColorFT PigmentColor(const PigmentDesc &pig, const Point3 &p) {
    // A cell or map entry is a colour, or a pigment of its own evaluated in this pattern's space
    // at the point its turbulence moved (POV-Ray's Compute_Pigment on a pigment map).
    const Point3 q = WarpedPoint(pig.pattern, p);
    if (pig.pattern.kind == PatternDesc::Kind::ImageMap)
        return pig.pattern.image ? ImageMapColor(*pig.pattern.image, q) : ColorFT{};
    auto inner = [&](const PigmentDesc &sub) {
        return PigmentColor(sub, sub.objectFromPattern.ApplyInversePoint(q));
    };
    if (pig.pattern.kind == PatternDesc::Kind::Average) {  // POV-Ray's Do_Average_Pigments
        ColorFT sum{{0, 0, 0}, 0, 0};
        double total = 0;
        for (const ColorMapEntry &e : pig.colorMap) {
            const ColorFT c = e.pigment ? inner(*e.pigment) : e.color;
            sum.rgb += c.rgb * e.value;
            sum.filter += c.filter * e.value;
            sum.transmit += c.transmit * e.value;
            total += e.value;
        }
        if (total == 0) return sum;
        return {sum.rgb * (1 / total), sum.filter / total, sum.transmit / total};
    }
    const double v = PatternValueWarped(pig.pattern, q);
    if (pig.pattern.Discrete()) {
        const size_t i = CellIndex(v);
        if (i < pig.cellPigments.size() && pig.cellPigments[i]) return inner(*pig.cellPigments[i]);
        return i < pig.colors.size() ? pig.colors[i] : ColorFT{};
    }
    const std::vector<ColorMapEntry> &map = pig.colorMap;
    if (map.empty()) return {};
    auto at = [&](const ColorMapEntry &e) { return e.pigment ? inner(*e.pigment) : e.color; };
    if (v >= map.back().value) return at(map.back());
    size_t next = 0;
    while (v > map[next].value) ++next;
    if (next == 0 || v == map[next].value) return at(map[next]);
    const ColorMapEntry &a = map[next - 1], &b = map[next];
    const double wa = (b.value - v) / (b.value - a.value);
    return at(a).Lerp(at(b), 1 - wa);
}

namespace {
// POV-Ray's four sample directions for a pattern's slope (a regular tetrahedron).
constexpr Vec3 kPyramid[4] = {{0.942809041, -0.333333333, 0.0},
                              {-0.471404521, -0.333333333, 0.816496581},
                              {-0.471404521, -0.333333333, -0.816496581},
                              {0.0, 1.0, 0.0}};

double SlopeMapAt(const std::vector<SlopeMapEntry> &map, double v) {
    if (map.empty()) return v;
    if (v >= map.back().value) return map.back().height;
    size_t next = 0;
    while (v > map[next].value) ++next;
    if (next == 0 || v == map[next].value) return map[next].height;
    const SlopeMapEntry &a = map[next - 1], &b = map[next];
    // Hermite between the two entries' heights and slopes.
    const double t = (v - a.value) / (b.value - a.value), t2 = t * t, t3 = t2 * t;
    return t3 * (a.slope + b.slope + 2 * (a.height - b.height)) -
           t2 * (2 * a.slope + b.slope + 3 * (a.height - b.height)) + t * a.slope + a.height;
}
}  // namespace

namespace {
Vec3 Perturbed(const NormalDesc &nd, const Point3 &p, const Vec3 &n);

// A map entry's normal: the entry's normal in its own space (relative to the enclosing
// pattern's), perturbed there at the enclosing warped point q, and back.
Vec3 EntryNormal(const NormalMapEntry &e, const Point3 &q, const Vec3 &n) {
    if (!e.normal) return n;
    const Transform &t = e.normal->objectFromPattern;
    const Vec3 inner =
        Perturbed(*e.normal, t.ApplyInversePoint(q), Normalize(t.Inverse().ApplyNormal(n)));
    return Normalize(t.ApplyNormal(inner));
}

// nd's perturbation of the unit normal n at p, both in nd's pattern space (before its warps);
// the result a unit normal in the same space (POV-Ray's Perturb_Normal).
Vec3 Perturbed(const NormalDesc &nd, const Point3 &p, const Vec3 &n) {
    // Through the transforms among the warps (POV-Ray's Warp_Normal), perturbed, and back.
    Transform toWarped;
    for (const WarpDesc &w : nd.pattern.warps)
        if (w.kind == WarpDesc::Kind::Transform) toWarped = w.transform.Inverse() * toWarped;
    Vec3 np = Normalize(toWarped.ApplyNormal(n));
    const Point3 q = WarpedPoint(nd.pattern, p);
    using F = NormalDesc::Form;
    using K = PatternDesc::Kind;
    if (nd.pattern.kind == K::Average) {  // POV-Ray's Do_Average_Normals
        Vec3 sum{0, 0, 0};
        double total = 0;
        for (const NormalMapEntry &e : nd.normalMap) {
            sum += EntryNormal(e, q, np) * e.value;
            total += e.value;
        }
        if (total != 0) np = sum * (1 / total);
    } else if (nd.pattern.kind == K::ImageMap) {
        if (nd.pattern.image) np = BumpMapNormal(*nd.pattern.image, nd.amount, q, np);
    } else if (!nd.normalMap.empty()) {
        // The entries either side of the pattern's value, blended linearly by it.
        const std::vector<NormalMapEntry> &map = nd.normalMap;
        const double v = PatternValueWarped(nd.pattern, q);
        if (v >= map.back().value) {
            np = EntryNormal(map.back(), q, np);
        } else {
            size_t next = 0;
            while (v > map[next].value) ++next;
            if (next == 0 || v == map[next].value) {
                np = EntryNormal(map[next], q, np);
            } else {
                const NormalMapEntry &a = map[next - 1], &b = map[next];
                const double wb = (v - a.value) / (b.value - a.value);
                np = EntryNormal(a, q, np) * (1 - wb) + EntryNormal(b, q, np) * wb;
            }
        }
    } else {
        switch (nd.form) {
            case F::Bumps:
                np += DNoise(q) * nd.amount;
                break;
            case F::Dents: {
                const double v = Noise(q, nd.pattern.noiseGenerator);
                np += DNoise(q) * (v * v * v * nd.amount);
                break;
            }
            case F::Wrinkles: {
                Vec3 sum;
                double scale = 1;
                for (int i = 0; i < 10; ++i, scale *= 2) {
                    const Vec3 d = DNoise(q * scale);
                    sum +=
                        Vec3{std::abs(d.x / scale), std::abs(d.y / scale), std::abs(d.z / scale)};
                }
                np += sum * nd.amount;
                break;
            }
            case F::Slope: {
                if (nd.pattern.kind == K::Quilted) {  // POV-Ray's own quilted normal
                    np += QuiltedOffset(nd.pattern, q) * nd.amount;
                    break;
                }
                if (nd.pattern.kind == K::Ripples || nd.pattern.kind == K::Waves) {
                    // Each source pushes the normal along the direction from it, by its wave.
                    const PatternDesc &pat = nd.pattern;
                    const bool ripples = pat.kind == K::Ripples;
                    const int n = std::clamp(pat.waves, 1, kMaxPatternWaves);
                    const std::vector<WaveSource> &sources = WaveSources();
                    for (int i = 0; i < n; ++i) {
                        const WaveSource &w = sources[size_t(i)];
                        const Vec3 d = q - w.at;
                        double length = Length(d);
                        if (length == 0) length = 1;
                        const double f = ripples ? 1 : w.frequency;
                        const double s =
                            Cycloidal(length * pat.frequency * f + pat.phase) * nd.amount / f;
                        np += d * (s / (length * n));
                    }
                    break;
                }
                // The pattern's slope from four samples around the point (POV-Ray's fudge
                // factor -5 and its 0.02 reference accuracy); a discrete pattern's cell index
                // steps at the cells' edges.
                const double amount = nd.amount * -5.0 * (0.02 / nd.accuracy);
                for (const Vec3 &v : kPyramid)
                    np += v * (SlopeMapAt(nd.slopeMap,
                                          PatternValueWarped(nd.pattern, q + v * nd.accuracy)) *
                               amount);
                break;
            }
        }
    }
    return Normalize(toWarped.Inverse().ApplyNormal(Normalize(np)));
}
}  // namespace

Vec3 PerturbedNormal(const NormalDesc &nd, const Transform &patternFromRender, const Point3 &p,
                     const Vec3 &n) {
    // Into pattern space (normals transform by the inverse transpose), perturbed, and back.
    const Vec3 inPattern = Normalize(patternFromRender.ApplyNormal(n));
    const Vec3 r = Perturbed(nd, patternFromRender.ApplyPoint(p), inPattern);
    return Normalize(patternFromRender.Inverse().ApplyNormal(r));
}

}  // namespace zs
