#include "core/shapes/superquadric.h"

#include <cmath>

#include "core/expr/expr.h"

namespace zs {

namespace {
std::string N(double v) { return ExprNumber(v); }
// g_p(u) as text.
std::string G(double p, const std::string &u) {
    return "(" + u + ")/(" + N(p) + " + " + N(1 - p) + "*(" + u + "))";
}
}  // namespace

std::string SuperellipsoidExpression(const SuperellipsoidDesc &d) {
    std::string x = "abs(x/" + N(d.radii.x) + ")", y = "abs(y/" + N(d.radii.y) + ")",
                z = "abs(z/" + N(d.radii.z) + ")";
    std::string pe = N(2 / d.e), pn = N(2 / d.n);
    return "pow(pow(pow(" + x + ", " + pe + ") + pow(" + y + ", " + pe + "), " + N(d.e / d.n) +
           ") + pow(" + z + ", " + pn + "), " + N(d.n / 2) + ") - 1";
}

std::vector<Vec3> SuperellipsoidKinkPlanes(const SuperellipsoidDesc &d) {
    double a = 1 / d.radii.x, b = 1 / d.radii.y, c = 1 / d.radii.z;
    // x = 0, y = 0, z = 0 (the abs kinks) and the diagonals x/a = ±y/b, ±z/c, y/b = ±z/c, where the
    // largest term changes (for small exponents F is close to a max of |x|, |y|, |z|).
    return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},  {a, -b, 0}, {a, b, 0},
            {a, 0, -c}, {a, 0, c}, {0, b, -c}, {0, b, c}};
}

Bounds3 SuperellipsoidBox(const SuperellipsoidDesc &d) {
    Vec3 h = d.radii * (1 + 1e-9);
    return Bounds3(-h, h);
}

IsosurfaceDesc SupertorusIsosurface(double major, double minor, double e, double n) {
    IsosurfaceDesc s;
    std::string rp = N(2 / e), cp = N(2 / n);
    s.expression = "pow(pow(abs(pow(pow(abs(x), " + rp + ") + pow(abs(z), " + rp + "), 1/" + rp +
                   ") - " + N(major) + "), " + cp + ") + pow(abs(y), " + cp + "), 1/" + cp +
                   ") - " + N(minor);
    double w = (major + minor) * (1 + 1e-9), h = minor * (1 + 1e-9);
    s.boxMin = {-w, -h, -w};
    s.boxMax = {w, h, w};
    s.form = "supertorus";
    s.params = {{"major", major}, {"minor", minor}, {"e", e}, {"n", n}};
    return s;
}

std::vector<Vec3> SupertorusKinkPlanes() {
    return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, -1}};
}

IsosurfaceDesc BatmanIsosurface(double halfDepth) {
    IsosurfaceDesc s;
    const double r10 = std::sqrt(10.0);
    const double c = (3 * std::sqrt(33.0) - 7) / 112;
    std::string a = "abs(x)";
    std::string ellipse = "3*sqrt(max(0, 1 - " + a + "*" + a + "/49))";
    std::string upper = "select(" + a + " - 0.5, 2.25, select(" + a + " - 0.75, 3*" + a +
                        " + 0.75, select(" + a + " - 1, 9 - 8*" + a + ", select(" + a +
                        " - 3, 1.5 - 0.5*" + a + " + " + N(6 * r10 / 7) + " - " +
                        N(3 * r10 / 7) + "*sqrt(max(0, 4 - (" + a + " - 1)^2)), " + ellipse +
                        "))))";
    std::string lower = "select(" + a + " - 4, " + a + "/2 - " + N(c) + "*" + a + "^2 - 3 + sqrt(max(0, 1 - (abs(" +
                        a + " - 2) - 1)^2)), -" + ellipse + ")";
    s.expression = "max(max(y - " + upper + ", " + lower + " - y), max(" + a + " - 7, abs(z) - " +
                   N(halfDepth) + "))";
    s.boxMin = {-7.01, -3.01, -halfDepth * 1.01};
    s.boxMax = {7.01, 3.01, halfDepth * 1.01};
    s.form = "batman";
    s.params = {{"depth", halfDepth}};
    return s;
}

double RatioP(double exponent) { return 1 / (std::exp2(exponent) - 1); }

std::string RatioquadricExpression(const RatioquadricDesc &d) {
    double pe = RatioP(d.e), pn = RatioP(d.n);
    if (d.kind == RatioquadricDesc::Kind::Ellipsoid) {
        auto u = [](const char *v, double a) {
            return std::string(v) + "*" + v + "/" + N(a * a);
        };
        std::string s = G(pe, u("x", d.radii.x)) + " + " + G(pe, u("y", d.radii.y));
        std::string f = G(pn / pe, s) + " + " + G(pn, u("z", d.radii.z)) + " - 1";
        // Beyond s = 1 the outer pseudo-power may pass its pole; the surface lies at s <= 1.
        return "max(" + f + ", " + s + " - 1)";
    }
    double R = d.major, r = d.minor, K = R + r;
    auto u = [&](const char *v) { return std::string(v) + "*" + v + "/" + N(K * K); };
    std::string rho = N(K) + "*sqrt(" + G(pe, u("x")) + " + " + G(pe, u("z")) + ")";
    std::string w = "(" + rho + " - " + N(R) + ")^2/" + N(r * r);
    std::string v = "y*y/" + N(r * r);
    return "max(" + G(pn, w) + " + " + G(pn, v) + " - 1, " + w + " - 1)";
}

Bounds3 RatioquadricBox(const RatioquadricDesc &d) {
    if (d.kind == RatioquadricDesc::Kind::Ellipsoid) {
        Vec3 h = d.radii * (1 + 1e-9);
        return Bounds3(-h, h);
    }
    double w = (d.major + d.minor) * (1 + 1e-9), h = d.minor * (1 + 1e-9);
    return Bounds3({-w, -h, -w}, {w, h, w});
}

}  // namespace zs
