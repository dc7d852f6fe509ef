#include "core/model/superquadric_expr.h"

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
    return {{1, 0, 0},  {0, 1, 0}, {0, 0, 1},  {a, -b, 0}, {a, b, 0},
            {a, 0, -c}, {a, 0, c}, {0, b, -c}, {0, b, c}};
}

Bounds3 SuperellipsoidBox(const SuperellipsoidDesc &d) {
    Vec3 h = d.radii * (1 + 1e-9);
    return Bounds3(-h, h);
}

IsosurfaceDesc SupertorusIsosurface(double major, double minor, double e, double n) {
    IsosurfaceDesc s;
    std::string rp = N(2 / e), cp = N(2 / n);
    // The clamps change F only far from the surface (within (R − r)/2 of the axis, within r/2 of
    // the core circle), where it keeps its sign; they keep the chain rule's 0·∞ (the p-norms'
    // kinks) out of the interval gradient bound.
    std::string ringFloor = N(std::pow((major - minor) / 2, 2 / e));
    std::string tubeFloor = N(std::pow(minor / 2, 2 / n));
    s.expression = "pow(max(pow(abs(pow(max(pow(abs(x), " + rp + ") + pow(abs(z), " + rp + "), " +
                   ringFloor + "), 1/" + rp + ") - " + N(major) + "), " + cp + ") + pow(abs(y), " +
                   cp + "), " + tubeFloor + "), 1/" + cp + ") - " + N(minor);
    double w = (major + minor) * (1 + 1e-9), h = minor * (1 + 1e-9);
    s.boxMin = {-w, -h, -w};
    s.boxMax = {w, h, w};
    s.form = "supertorus";
    // F is a composition of 2D p-norms: a p-norm is Lipschitz with constant max(1, 2^(1/p − 1/2))
    // for p >= 1 (Hölder), so F's constant is the product (exponents <= 2); unbounded beyond.
    auto lp = [](double p) { return std::max(1.0, std::pow(2.0, 1 / p - 0.5)); };
    s.params = {{"major", major}, {"minor", minor}, {"e", e}, {"n", n}};
    if (e <= 2 && n <= 2) s.params["lipschitz"] = lp(2 / e) * lp(2 / n);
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
                        " - 3, 1.5 - 0.5*" + a + " + " + N(6 * r10 / 7) + " - " + N(3 * r10 / 7) +
                        "*sqrt(max(0, 4 - (" + a + " - 1)^2)), " + ellipse + "))))";
    std::string lower = "select(" + a + " - 4, " + a + "/2 - " + N(c) + "*" + a +
                        "^2 - 3 + sqrt(max(0, 1 - (abs(" + a + " - 2) - 1)^2)), -" + ellipse + ")";
    s.expression = "max(max(y - " + upper + ", " + lower + " - y), max(" + a + " - 7, abs(z) - " +
                   N(halfDepth) + "))";
    s.boxMin = {-7.01, -3.01, -halfDepth * 1.01};
    s.boxMax = {7.01, 3.01, halfDepth * 1.01};
    s.form = "batman";
    s.params = {{"depth", halfDepth}};
    return s;
}

std::string BatmanBoundedGradientExpression(double halfDepth) {
    // Each piece y − (c − k√h(a)) = k√h − Y (Y = c − y) is replaced by k²h − Y|Y|, which has its
    // sign and no square root, so |∇F| is bounded. The pieces are joined without select (whose
    // jumps between differently scaled pieces POV-Ray would see as a huge gradient): the region is
    // the union over pieces of {a in the piece's interval, piece < 0}, i.e. the min over pieces of
    // max(piece, distance outside the interval). The intervals overlap by kOverlap so that the
    // joins have no crack; the overlap adds slivers at most kOverlap wide.
    const double kOverlap = 1e-6;
    const double r10 = std::sqrt(10.0);
    const double c = (3 * std::sqrt(33.0) - 7) / 112;
    const std::string a = "abs(x)";
    auto in = [&](double lo, double hi, const std::string &piece) {
        std::string out = "(" + a + " - " + N(hi + kOverlap) + ")";
        if (lo > 0) out = "max(" + N(lo - kOverlap) + " - " + a + ", " + out + ")";
        return "max(" + piece + ", " + out + ")";
    };
    std::string h7 = "(1 - " + a + "*" + a + "/49)";
    std::string wingY = "(" + N(1.5 + 6 * r10 / 7) + " - 0.5*" + a + " - y)";
    std::string wing =
        N(Sqr(3 * r10 / 7)) + "*(4 - (" + a + " - 1)^2) - " + wingY + "*abs(" + wingY + ")";
    std::string upper = "min(min(" + in(0, 0.5, "y - 2.25") + ", " +
                        in(0.5, 0.75, "y - 3*" + a + " - 0.75") + "), min(min(" +
                        in(0.75, 1, "y - 9 + 8*" + a) + ", " + in(1, 3, wing) + "), " +
                        in(3, 7, "y*abs(y) - 9*" + h7) + "))";
    std::string bumpY = "(y - " + a + "/2 + " + N(c) + "*" + a + "^2 + 3)";
    std::string bump = "1 - (abs(" + a + " - 2) - 1)^2 - " + bumpY + "*abs(" + bumpY + ")";
    std::string lower = "min(" + in(0, 4, bump) + ", " + in(4, 7, "-y*abs(y) - 9*" + h7) + ")";
    return "max(max(" + upper + ", " + lower + "), abs(z) - " + N(halfDepth) + ")";
}

double RatioP(double exponent) { return 1 / (std::exp2(exponent) - 1); }

std::string RatioquadricExpression(const RatioquadricDesc &d) {
    double pe = RatioP(d.e), pn = RatioP(d.n);
    if (d.kind == RatioquadricDesc::Kind::Ellipsoid) {
        auto u = [](const char *v, double a) { return std::string(v) + "*" + v + "/" + N(a * a); };
        std::string s = G(pe, u("x", d.radii.x)) + " + " + G(pe, u("y", d.radii.y));
        // Past s = 1 only the guard counts; clamping halfway to g_q's pole (q > 1) keeps the pole,
        // and its unbounded gradient, out of the box.
        double q = pn / pe;
        std::string sc = q > 1 ? "min(" + s + ", " + N(0.5 * (1 + q / (q - 1))) + ")" : s;
        std::string f = G(q, sc) + " + " + G(pn, u("z", d.radii.z)) + " - 1";
        // Beyond s = 1 the outer pseudo-power may pass its pole; the surface lies at s <= 1.
        return "max(" + f + ", " + s + " - 1)";
    }
    double R = d.major, r = d.minor, K = R + r;
    auto u = [&](const char *v) { return std::string(v) + "*" + v + "/" + N(K * K); };
    // Clamped within (R − r)/2 of the axis, where F stays positive: the sqrt's unbounded
    // derivative there would spoil the gradient bound, and the zero set is the same.
    std::string rho = N(K) + "*sqrt(max(" + G(pe, u("x")) + " + " + G(pe, u("z")) + ", " +
                      N(Sqr((R - r) / (2 * K))) + "))";
    std::string w = "(" + rho + " - " + N(R) + ")^2/" + N(r * r);
    std::string v = "y*y/" + N(r * r);
    std::string wc = pn > 1 ? "min(" + w + ", " + N(0.5 * (1 + pn / (pn - 1))) + ")" : w;
    return "max(" + G(pn, wc) + " + " + G(pn, v) + " - 1, " + w + " - 1)";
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
