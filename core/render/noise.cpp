// POV-Ray 3.7's noise: see noise.h.
#include "core/render/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace zs {

namespace {

// The 267 lattice values of POV-Ray's noise (its table; data, not code).
constexpr double kLatticeValues[267] = {
    -1.0,      0.604974,  -0.937102,  0.414115,  0.576226,   -0.0161593, 0.432334,    0.103685,
    0.590539,  0.0286412, 0.46981,    -0.84622,  -0.0734112, -0.304097,  -0.40206,    -0.210132,
    -0.919127, 0.652033,  -0.83151,   -0.183948, -0.671107,  0.852476,   0.043595,    -0.404532,
    0.75494,   -0.335653, 0.618433,   0.605707,  0.708583,   -0.477195,  0.899474,    0.490623,
    0.221729,  -0.400381, -0.853727,  -0.932586, 0.659113,   0.961303,   0.325948,    -0.750851,
    0.842466,  0.734401,  -0.649866,  0.394491,  -0.466056,  -0.434073,  0.109026,    0.0847028,
    -0.738857, 0.241505,  0.16228,    -0.71426,  -0.883665,  -0.150408,  -0.90396,    -0.686549,
    -0.785214, 0.488548,  0.0246433,  0.142473,  -0.602136,  0.375845,   -0.00779736, 0.498955,
    -0.268147, 0.856382,  -0.386007,  -0.596094, -0.867735,  -0.570977,  -0.914366,   0.28896,
    0.672206,  -0.233783, 0.94815,    0.895262,  0.343252,   -0.173388,  -0.767971,   -0.314748,
    0.824308,  -0.342092, 0.721431,   -0.24004,  -0.63653,   0.553277,   0.376272,    0.158984,
    -0.452659, 0.396323,  -0.420676,  -0.454154, 0.122179,   0.295857,   0.0664225,   -0.202075,
    -0.724788, 0.453513,  0.224567,   -0.908812, 0.176349,   -0.320516,  -0.697139,   0.742702,
    -0.900786, 0.471489,  -0.133532,  0.119127,  -0.889769,  -0.23183,   -0.669673,   -0.046891,
    -0.803433, -0.966735, 0.475578,   -0.652644, 0.0112459,  -0.730007,  0.128283,    0.145647,
    -0.619318, 0.272023,  0.392966,   0.646418,  -0.0207675, -0.315908,  0.480797,    0.535668,
    -0.250172, -0.83093,  -0.653773,  -0.443809, 0.119982,   -0.897642,  0.89453,     0.165789,
    0.633875,  -0.886839, 0.930877,   -0.537194, 0.587732,   0.722011,   -0.209461,   -0.0424659,
    -0.814267, -0.919432, 0.280262,   -0.66302,  -0.558099,  -0.537469,  -0.598779,   0.929656,
    -0.170794, -0.537163, 0.312581,   0.959442,  0.722652,   0.499931,   0.175616,    -0.534874,
    -0.685115, 0.444999,  0.17171,    0.108202,  -0.768704,  -0.463828,  0.254231,    0.546014,
    0.869474,  0.875212,  -0.944427,  0.130724,  -0.110185,  0.312184,   -0.33138,    -0.629206,
    0.0606546, 0.722866,  -0.0979477, 0.821561,  0.0931258,  -0.972808,  0.0318151,   -0.867033,
    -0.387228, 0.280995,  -0.218189,  -0.539178, -0.427359,  -0.602075,  0.311971,    0.277974,
    0.773159,  0.592493,  -0.0331884, -0.630854, -0.269947,  0.339132,   0.581079,    0.209461,
    -0.317433, -0.284993, 0.181323,   0.341634,  0.804959,   -0.229572,  -0.758907,   -0.336721,
    0.605463,  -0.991272, -0.0188754, -0.300191, 0.368307,   -0.176135,  -0.3832,     -0.749569,
    0.62356,   -0.573938, 0.278309,   -0.971313, 0.839994,   -0.830686,  0.439078,    0.66128,
    0.694514,  0.0565042, 0.54342,    -0.438804, -0.0228428, -0.687068,  0.857267,    0.301991,
    -0.494255, -0.941039, 0.775509,   0.410575,  -0.362081,  -0.671534,  -0.348379,   0.932433,
    0.886442,  0.868681,  -0.225666,  -0.062211, -0.0976425, -0.641444,  -0.848112,   0.724697,
    0.473503,  0.998749,  0.174701,   0.559625,  -0.029099,  -0.337392,  -0.958129,   -0.659785,
    0.236042,  -0.246937, 0.659449,   -0.027512, 0.821897,   -0.226215,  0.0181735,   0.500481,
    -0.420127, -0.427878, 0.566186,
};

// POV-Ray's 32-bit generator: x <- x * 1812433253 + 12345 (mod 2^32); 15 bits from the top.
struct Lcg {
    int32_t x;
    int Next15() {
        x = int32_t(uint32_t(x) * 1812433253u + 12345u);
        return int((uint32_t(x) >> 16) & 0x7FFF);
    }
};

struct Tables {
    std::array<uint16_t, 8192> hash;  // a permutation of 0..4095, twice
    // Lattice value i at 2i and half of it at 2i + 1 (the table's interleaved layout: a lattice
    // point reads entries 2h+1, 2h+2, 2h+4, 2h+6, and 8 and 16 further for DNoise).
    std::array<double, 534> r;
    static constexpr int kGradients = 2048;
    std::array<Vec3, 2 * (kGradients + 1)> gradient;
    std::array<int, 2 * (kGradients + 1)> perm;

    Tables() {
        for (int i = 0; i < 267; ++i) {
            r[size_t(2 * i)] = kLatticeValues[i];
            r[size_t(2 * i + 1)] = kLatticeValues[i] * 0.5;
        }
        for (int i = 0; i < 4096; ++i) hash[size_t(i)] = uint16_t(i);
        Lcg rng{0};
        for (int i = 4095; i >= 0; --i) {
            const int j = rng.Next15() % 4096;
            std::swap(hash[size_t(i)], hash[size_t(j)]);
        }
        for (int i = 0; i < 4096; ++i) hash[size_t(4096 + i)] = hash[size_t(i)];
        // Perlin's gradients: uniform on the unit sphere by rejection, then a permutation.
        Lcg g{1};
        for (int i = 0; i < kGradients; ++i) {
            Vec3 v;
            double s;
            do {
                for (int k = 0; k < 3; ++k)
                    v[k] = double(g.Next15() % (kGradients << 1) - kGradients) / kGradients;
                s = LengthSquared(v);
            } while (s > 1.0 || s < 1.0e-5);
            gradient[size_t(i)] = v / std::sqrt(s);
        }
        for (int i = 0; i < kGradients; ++i) perm[size_t(i)] = i;
        for (int i = kGradients; i > 0; i -= 2) {
            const int k = perm[size_t(i)];
            const int j = g.Next15() % kGradients;
            perm[size_t(i)] = perm[size_t(j)];
            perm[size_t(j)] = k;
        }
        for (int i = 0; i < kGradients + 2; ++i) {
            perm[size_t(kGradients + i)] = perm[size_t(i)];
            gradient[size_t(kGradients + i)] = gradient[size_t(i)];
        }
    }
};

const Tables &T() {
    static const Tables t;
    return t;
}

double SCurve(double t) { return t * t * (3.0 - 2.0 * t); }

// The lattice cell of one coordinate: its index (wrapped to 12 bits) and the offset inside it.
// POV-Ray rounds negative coordinates down with a 1e-10 slack.
void Cell(double v, int &index, double &offset) {
    // The lattice repeats every 4096 cells; keep the conversion to int in range (NaN too).
    v = std::isnan(v) ? 0 : std::clamp(v, -1e9, 1e9);
    const int whole = v >= 0 ? int(v) : int(v - (1 - 1e-10));
    index = (whole + 10000) & 0xFFF;
    offset = v - whole;
}

struct Lattice {
    int ix, iy, iz;
    double x, y, z;  // offsets from the lower corner
    double sx, sy, sz;
    explicit Lattice(const Point3 &p) {
        Cell(p.x, ix, x);
        Cell(p.y, iy, y);
        Cell(p.z, iz, z);
        sx = SCurve(x), sy = SCurve(y), sz = SCurve(z);
    }
};

int Hash2(int a, int b) {
    const auto &h = T().hash;
    return h[size_t(h[size_t(a)] ^ b)];
}
// Where in the lattice table the corner (hash of x and y, z) reads.
const double *Corner(int hxy, int z) {
    return &T().r[size_t((T().hash[size_t(hxy ^ z)] & 0xFF) * 2)];
}

double CornerSum(const double *m, double w, double x, double y, double z) {
    return w * (m[1] + m[2] * x + m[4] * y + m[6] * z);
}

double PerlinNoise(const Point3 &p) {
    const Tables &t = T();
    int b0[3], b1[3];
    double r0[3], r1[3];
    for (int i = 0; i < 3; ++i) {
        const double v = (std::isnan(p[i]) ? 0 : std::clamp(p[i], -1e9, 1e9)) + 10000000.023157213;
        const int whole = int(std::floor(v));
        b0[i] = whole & (Tables::kGradients - 1);
        b1[i] = (b0[i] + 1) & (Tables::kGradients - 1);
        r0[i] = v - whole;
        r1[i] = r0[i] - 1.0;
    }
    const int i = t.perm[size_t(b0[0])], j = t.perm[size_t(b1[0])];
    const int b00 = t.perm[size_t(i + b0[1])], b10 = t.perm[size_t(j + b0[1])];
    const int b01 = t.perm[size_t(i + b1[1])], b11 = t.perm[size_t(j + b1[1])];
    const double sx = SCurve(r0[0]), sy = SCurve(r0[1]), sz = SCurve(r0[2]);
    auto at = [&](int b, double x, double y, double z) {
        const Vec3 &g = t.gradient[size_t(b)];
        return x * g.x + y * g.y + z * g.z;
    };
    auto lerp = [](double s, double a, double b) { return a + s * (b - a); };
    const double a0 =
        lerp(sx, at(b00 + b0[2], r0[0], r0[1], r0[2]), at(b10 + b0[2], r1[0], r0[1], r0[2]));
    const double c0 =
        lerp(sx, at(b01 + b0[2], r0[0], r1[1], r0[2]), at(b11 + b0[2], r1[0], r1[1], r0[2]));
    const double a1 =
        lerp(sx, at(b00 + b1[2], r0[0], r0[1], r1[2]), at(b10 + b1[2], r1[0], r0[1], r1[2]));
    const double c1 =
        lerp(sx, at(b01 + b1[2], r0[0], r1[1], r1[2]), at(b11 + b1[2], r1[0], r1[1], r1[2]));
    return lerp(sz, lerp(sy, a0, c0), lerp(sy, a1, c1));
}

}  // namespace

int Hash3(int a, int b, int c) {
    const auto &h = T().hash;
    return h[size_t(h[size_t(h[size_t(a & 0xFFF)] ^ (b & 0xFFF))] ^ (c & 0xFFF))];
}

double PatternRandom(size_t index) {
    static const std::vector<double> table = [] {
        std::mt19937 twister;  // the default seed, 5489
        std::vector<double> t(32768);
        for (double &v : t) v = double(twister()) / 4294967296.0;
        return t;
    }();
    return table[index % table.size()];
}

double Noise(const Point3 &p, int generator) {
    if (generator == 3) return std::clamp(0.5 * (1.59 * PerlinNoise(p) + 0.985), 0.0, 1.0);
    const Lattice l(p);
    const double tx = 1 - l.sx, ty = 1 - l.sy, tz = 1 - l.sz;
    const double x1 = l.x - 1, y1 = l.y - 1, z1 = l.z - 1;
    const int h00 = Hash2(l.ix, l.iy), h10 = Hash2(l.ix + 1, l.iy);
    const int h01 = Hash2(l.ix, l.iy + 1), h11 = Hash2(l.ix + 1, l.iy + 1);
    double sum = CornerSum(Corner(h00, l.iz), tx * ty * tz, l.x, l.y, l.z);
    sum += CornerSum(Corner(h10, l.iz), l.sx * ty * tz, x1, l.y, l.z);
    sum += CornerSum(Corner(h01, l.iz), tx * l.sy * tz, l.x, y1, l.z);
    sum += CornerSum(Corner(h11, l.iz), l.sx * l.sy * tz, x1, y1, l.z);
    sum += CornerSum(Corner(h00, l.iz + 1), tx * ty * l.sz, l.x, l.y, z1);
    sum += CornerSum(Corner(h10, l.iz + 1), l.sx * ty * l.sz, x1, l.y, z1);
    sum += CornerSum(Corner(h01, l.iz + 1), tx * l.sy * l.sz, l.x, y1, z1);
    sum += CornerSum(Corner(h11, l.iz + 1), l.sx * l.sy * l.sz, x1, y1, z1);
    // Generator 2 maps the measured range [-1.05242, 0.988997] onto [0, 1].
    sum = generator == 2 ? (sum + 1.05242) * 0.48985582 : sum + 0.5;
    return std::clamp(sum, 0.0, 1.0);
}

Vec3 DNoise(const Point3 &p) {
    const Lattice l(p);
    const double tx = 1 - l.sx, ty = 1 - l.sy, tz = 1 - l.sz;
    const double x1 = l.x - 1, y1 = l.y - 1, z1 = l.z - 1;
    const int h00 = Hash2(l.ix, l.iy), h10 = Hash2(l.ix + 1, l.iy);
    const int h01 = Hash2(l.ix, l.iy + 1), h11 = Hash2(l.ix + 1, l.iy + 1);
    Vec3 r;
    // Each component reads its own three table rows, 8 entries apart; the corners in POV-Ray's
    // order (the sums' rounding depends on it).
    auto add = [&](int hxy, int z, double w, double x, double y, double zz) {
        const double *m = Corner(hxy, z);
        r.x += CornerSum(m, w, x, y, zz);
        r.y += CornerSum(m + 8, w, x, y, zz);
        r.z += CornerSum(m + 16, w, x, y, zz);
    };
    add(h00, l.iz, tx * ty * tz, l.x, l.y, l.z);
    add(h10, l.iz, l.sx * ty * tz, x1, l.y, l.z);
    add(h11, l.iz, l.sx * l.sy * tz, x1, y1, l.z);
    add(h01, l.iz, tx * l.sy * tz, l.x, y1, l.z);
    add(h01, l.iz + 1, tx * l.sy * l.sz, l.x, y1, z1);
    add(h11, l.iz + 1, l.sx * l.sy * l.sz, x1, y1, z1);
    add(h10, l.iz + 1, l.sx * ty * l.sz, x1, l.y, z1);
    add(h00, l.iz + 1, tx * ty * l.sz, l.x, l.y, z1);
    return r;
}

double Turbulence(const Point3 &p, const TurbulenceParams &t, int generator) {
    // Generators 2 and 3 stretch each octave: 2 n - 0.5 (the first one clipped to [0, 1]).
    auto octave = [&](const Point3 &q) {
        return generator > 1 ? 2.0 * Noise(q, generator) - 0.5 : Noise(q, generator);
    };
    double value = generator > 1 ? std::clamp(octave(p), 0.0, 1.0) : octave(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        value += o * octave(p * l);
        if (i < t.octaves) {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    return value;
}

Vec3 DTurbulence(const Point3 &p, const TurbulenceParams &t) {
    Vec3 r = DNoise(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        r += DNoise(p * l) * o;
        if (i < t.octaves) {
            l *= t.lambda;
            o *= t.omega;
        }
    }
    return r;
}

}  // namespace zs
