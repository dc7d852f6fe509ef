// POV-Ray function bodies to native expression text. The body is parsed with POV-Ray 3.7's
// precedences (source/backend/vm/fncode.cpp, parser/parser_functions.cpp: | below &, & below the
// comparisons, comparisons below + -, then * /, unary - +), which are the native grammar's too;
// the result is parenthesised where precedence needs it, so chains stay flat. Internal functions of
// functions.inc expand into the formulas of POV-Ray 3.7's source/backend/vm/fnintern.cpp, rewritten
// here (the references name the function; nothing is copied).
#include "importers/pov/sdl_function.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include "core/expr/expr.h"

namespace zs::pov {

namespace {

constexpr int kMaxInlineDepth = 32;
constexpr double kPi = 3.14159265358979323846;

// ---- expression text with constant folding --------------------------------------------------

// A piece of native expression text with its value when it is a constant, and the precedence of
// its outermost operator: -2 for |, -1 for &, 0 for the comparisons, 1 for + and -, 2 for * and /,
// 3 for unary minus, 4 for what can be embedded anywhere (an atom, a call or a parenthesised
// group). Operands are parenthesised only where precedence or the order of evaluation needs it,
// so that a long POV-Ray sum does not come out nested as deep as it is long, which the native
// parser's nesting bound would refuse.
struct Ex {
    std::string t;
    std::optional<double> c;
    int prec = 4;

    Ex() = default;
    Ex(double v) : c(v) {  // NOLINT: numbers are expressions
        t = v < 0 || std::signbit(v) ? "(" + ExprNumber(v) + ")" : ExprNumber(v);
    }
    static Ex Text(std::string s) {
        Ex e;
        e.t = std::move(s);
        return e;
    }
};

// Folds text whose operands are all constants by evaluating it natively (so folding means
// exactly what evaluation would); keeps the text when the value is not finite.
Ex Fold(std::string text, std::initializer_list<const Ex *> args) {
    for (const Ex *a : args)
        if (!a->c) return Ex::Text(std::move(text));
    auto p = ParseExpression(text);
    if (auto *prog = std::get_if<ExprProgram>(&p)) {
        double v = (*prog)({0, 0, 0});
        if (std::isfinite(v)) return Ex(v);
    }
    return Ex::Text(std::move(text));
}

// a's text as an operand that needs at least precedence `min`.
std::string Wrap(const Ex &a, int min) { return a.prec >= min ? a.t : "(" + a.t + ")"; }
// An arithmetic result: folded if constant, else text with its operator's precedence.
Ex Arith(std::string text, int prec, std::initializer_list<const Ex *> args) {
    Ex e = Fold(std::move(text), args);
    if (!e.c) e.prec = prec;
    return e;
}

Ex operator+(const Ex &a, const Ex &b) {
    if (a.c && *a.c == 0) return b;
    if (b.c && *b.c == 0) return a;
    return Arith(Wrap(a, 1) + " + " + Wrap(b, 2), 1, {&a, &b});
}
Ex operator-(const Ex &a, const Ex &b) {
    if (b.c && *b.c == 0) return a;
    return Arith(Wrap(a, 1) + " - " + Wrap(b, 2), 1, {&a, &b});
}
Ex operator*(const Ex &a, const Ex &b) {
    if (a.c && *a.c == 1) return b;
    if (b.c && *b.c == 1) return a;
    return Arith(Wrap(a, 2) + "*" + Wrap(b, 3), 2, {&a, &b});
}
Ex operator/(const Ex &a, const Ex &b) {
    if (b.c && *b.c == 1) return a;
    return Arith(Wrap(a, 2) + "/" + Wrap(b, 3), 2, {&a, &b});
}
Ex operator-(const Ex &a) {
    return Arith("-" + std::string(a.prec == 3 ? " " : "") + Wrap(a, 3), 3, {&a});
}
Ex Call1(const char *f, const Ex &a) { return Fold(std::string(f) + "(" + a.t + ")", {&a}); }
Ex Call2(const char *f, const Ex &a, const Ex &b) {
    return Fold(std::string(f) + "(" + a.t + ", " + b.t + ")", {&a, &b});
}
Ex Sqrt(const Ex &a) { return Call1("sqrt", a); }
Ex Abs(const Ex &a) { return Call1("abs", a); }
Ex Exp(const Ex &a) { return Call1("exp", a); }
Ex Cos(const Ex &a) { return Call1("cos", a); }
Ex Sin(const Ex &a) { return Call1("sin", a); }
Ex Min(const Ex &a, const Ex &b) { return Call2("min", a, b); }
Ex Max(const Ex &a, const Ex &b) { return Call2("max", a, b); }
Ex Pow(const Ex &a, const Ex &b) { return Call2("pow", a, b); }
Ex Atan2(const Ex &y, const Ex &x) { return Call2("atan2", y, x); }
Ex Mod(const Ex &a, const Ex &b) { return Call2("mod", a, b); }
// a² as a power, so the interval evaluator knows it is not negative.
Ex Sq(const Ex &a) { return Fold("(" + a.t + ")^2", {&a}); }
Ex Cube(const Ex &a) { return Fold("(" + a.t + ")^3", {&a}); }
Ex Less(const Ex &a, const Ex &b) {
    return Fold("(" + Wrap(a, 0) + " < " + Wrap(b, 1) + ")", {&a, &b});
}
Ex Equal(const Ex &a, const Ex &b) {
    return Fold("(" + Wrap(a, 0) + " = " + Wrap(b, 1) + ")", {&a, &b});
}
// c ? a : b with c true when nonzero; decided now when c is a constant.
Ex Cond(const Ex &c, const Ex &a, const Ex &b) {
    if (c.c) return *c.c != 0 ? a : b;
    return Ex::Text("(" + c.t + " ? " + a.t + " : " + b.t + ")");
}
// POV-Ray's select(a, b, c) = a < 0 ? b : c.
Ex Select(const Ex &a, const Ex &b, const Ex &c) {
    if (a.c) return *a.c < 0 ? b : c;
    return Ex::Text("select(" + a.t + ", " + b.t + ", " + c.t + ")");
}

// min(10, max(p·r, -10)): the clamp most of fnintern.cpp's algebraic surfaces end with.
Ex Clamp(const Ex &p, const Ex &r, const Ex &limit = 10.0) {
    return Min(limit, Max(p * r, -limit));
}

// ---- functions.inc internals (POV-Ray 3.7 source/backend/vm/fnintern.cpp) --------------------

struct InternalInfo {
    const char *name;
    int params;  // beyond x, y, z
    bool modelled;
};

// The trap table, in order: internal(N) is entry N.
const InternalInfo kInternals[] = {
    {"f_algbr_cyl1", 5, true},
    {"f_algbr_cyl2", 5, true},
    {"f_algbr_cyl3", 5, true},
    {"f_algbr_cyl4", 5, true},
    {"f_bicorn", 2, true},
    {"f_bifolia", 2, true},
    {"f_blob", 5, true},
    {"f_blob2", 4, true},
    {"f_boy_surface", 2, true},
    {"f_comma", 1, true},
    {"f_cross_ellipsoids", 4, true},
    {"f_crossed_trough", 1, true},
    {"f_cubic_saddle", 1, true},
    {"f_cushion", 1, true},
    {"f_devils_curve", 1, true},
    {"f_devils_curve_2d", 6, true},
    {"f_dupin_cyclid", 6, true},
    {"f_ellipsoid", 3, true},
    {"f_enneper", 1, true},
    {"f_flange_cover", 4, true},
    {"f_folium_surface", 3, true},
    {"f_folium_surface_2d", 6, true},
    {"f_glob", 1, true},
    {"f_heart", 1, true},
    {"f_helical_torus", 10, false},
    {"f_helix1", 7, true},
    {"f_helix2", 7, true},
    {"f_hex_x", 1, false},
    {"f_hex_y", 1, false},
    {"f_hetero_mf", 6, false},
    {"f_hunt_surface", 1, true},
    {"f_hyperbolic_torus", 3, true},
    {"f_isect_ellipsoids", 4, true},
    {"f_kampyle_of_eudoxus", 3, true},
    {"f_kampyle_of_eudoxus_2d", 6, true},
    {"f_klein_bottle", 1, true},
    {"f_kummer_surface_v1", 1, true},
    {"f_kummer_surface_v2", 4, true},
    {"f_lemniscate_of_gerono", 1, true},
    {"f_lemniscate_of_gerono_2d", 6, true},
    {"f_mesh1", 5, true},
    {"f_mitre", 1, true},
    {"f_nodal_cubic", 1, true},
    {"f_odd", 1, true},
    {"f_ovals_of_cassini", 4, true},
    {"f_paraboloid", 1, true},
    {"f_parabolic_torus", 3, true},
    {"f_ph", 0, true},
    {"f_pillow", 1, true},
    {"f_piriform", 1, true},
    {"f_piriform_2d", 7, true},
    {"f_poly4", 5, true},
    {"f_polytubes", 6, true},
    {"f_quantum", 1, true},
    {"f_quartic_paraboloid", 1, true},
    {"f_quartic_saddle", 1, true},
    {"f_quartic_cylinder", 3, true},
    {"f_r", 0, true},
    {"f_ridge", 6, false},
    {"f_ridged_mf", 6, false},
    {"f_rounded_box", 4, true},
    {"f_sphere", 1, true},
    {"f_spikes", 5, true},
    {"f_spikes_2d", 4, true},
    {"f_spiral", 6, true},
    {"f_steiners_roman", 1, true},
    {"f_strophoid", 4, true},
    {"f_strophoid_2d", 7, true},
    {"f_superellipsoid", 2, true},
    {"f_th", 0, true},
    {"f_torus", 2, true},
    {"f_torus2", 3, true},
    {"f_torus_gumdrop", 1, true},
    {"f_umbrella", 1, true},
    {"f_witch_of_agnesi", 2, true},
    {"f_witch_of_agnesi_2d", 6, true},
    {"f_noise3d", 0, false},
    {"f_pattern", 0, false},
    {"f_noise_generator", 1, false},
};
constexpr int kInternalCount = int(sizeof kInternals / sizeof kInternals[0]);

// fnintern.cpp's ROT2D(p, d, ang): for p > 0 the 2-D curve in the x-y plane is swept around y at
// distance d (x becomes the distance from the y axis minus d), then turned by ang degrees.
void Rot2D(Ex &X, Ex &Y, const Ex &Z, const Ex &p, const Ex &d, const Ex &ang) {
    Ex x2 = Sqrt(Sq(X) + Sq(Z)) - d;
    Ex th = ang * (kPi / 180);
    Ex turnedX = x2 * Cos(th) - Y * Sin(th);
    Ex turnedY = x2 * Sin(th) + Y * Cos(th);
    Ex sweepX = Cond(Equal(th, 0.0), x2, turnedX);
    Ex sweepY = Cond(Equal(th, 0.0), Y, turnedY);
    Ex on = Less(0.0, p);
    X = Cond(on, sweepX, X);
    Y = Cond(on, sweepY, Y);
}

// The superquadric cross-section of the helix and spiral functions: p = 1 circle, 0 square,
// otherwise (|a|^(2/p) + |b|^(2/p))^(p/2).
Ex Section(const Ex &a, const Ex &b, const Ex &p, bool spiralForm) {
    Ex t = Ex(2.0) / p;
    Ex general = Pow(Pow(Abs(a), t) + Pow(Abs(b), t), spiralForm ? Ex(1.0) / t : p * 0.5);
    return Cond(Equal(p, 1.0), Sqrt(Sq(a) + Sq(b)),
                Cond(Equal(p, 0.0), Max(Abs(a), Abs(b)), general));
}

// Internal N at (x, y, z, P0, P1, ...). Returns nothing for the ones not modelled.
std::optional<Ex> Internal(int n, Ex X, Ex Y, Ex Z, const std::vector<Ex> &P) {
    Ex x2 = Sq(X), y2 = Sq(Y), z2 = Sq(Z);
    switch (n) {
        case 0: {  // f_algbr_cyl1
            Rot2D(X, Y, Z, P[2], P[3], P[4]);
            x2 = Sq(X);
            y2 = Sq(Y);
            Ex r = -(x2 * Abs(X) - x2 + y2);
            return -Min(P[1], Max(P[0] * r, -P[1]));
        }
        case 1: {  // f_algbr_cyl2
            Rot2D(X, Y, Z, P[2], P[3], P[4]);
            x2 = Sq(X);
            y2 = Sq(Y);
            Ex r = -(Ex(2) * Sq(x2) - Ex(3) * x2 * Y + y2 - Ex(2) * y2 * Y + Sq(y2));
            return Min(P[1], Max(P[0] * r, -P[1]));
        }
        case 2: {  // f_algbr_cyl3
            Rot2D(X, Y, Z, P[2], P[3], P[4]);
            x2 = Sq(X);
            y2 = Sq(Y);
            Ex r = -(Sq(x2) + x2 * y2 - Ex(2) * x2 * Y - X * y2 + y2);
            return Min(P[1], Max(P[0] * r, -P[1]));
        }
        case 3: {  // f_algbr_cyl4
            Rot2D(X, Y, Z, P[2], P[3], P[4]);
            x2 = Sq(X);
            y2 = Sq(Y);
            Ex r = -(Sq(x2) + Sq(y2) + Ex(2) * x2 * y2 + Ex(3) * x2 * Y - y2 * Y);
            return Min(P[1], Max(P[0] * r, -P[1]));
        }
        case 4: {  // f_bicorn
            Ex a2 = Sq(P[1]);
            Ex r2 = x2 + z2 + Ex(2) * P[1] * Y - a2;
            return Clamp(P[0], y2 * (a2 - (x2 + z2)) - Sq(r2));
        }
        case 5: {  // f_bifolia
            Ex r = x2 + y2 + z2;
            return Clamp(P[0], -(Sq(r) - P[1] * (x2 + z2) * Y));
        }
        case 6: {  // f_blob
            Ex h = P[0] * 0.5;
            Ex r = Min((Sq(X + h) + y2 + z2) * P[2] * P[2], 1.0);
            Ex s = Min((Sq(X - h) + y2 + z2) * P[4] * P[4], 1.0);
            return -(P[1] * Sq(Ex(1) - r) + P[3] * Sq(Ex(1) - s));
        }
        case 7: {  // f_blob2
            Ex r = Exp(-(x2 + y2 + z2) * P[1]) + Exp(-(Sq(X - P[0]) + y2 + z2) * P[1]);
            return P[3] - r * P[2];
        }
        case 8: {  // f_boy_surface
            Ex r2 = Ex(1) - Z, ph = x2 + y2, s2 = std::sqrt(2.0);
            Ex r = P[1] * (Ex(64) * Cube(r2) * z2 * Z -
                           Ex(48) * Sq(r2) * z2 * (Ex(3) * x2 + Ex(3) * y2 + Ex(2) * z2) +
                           Ex(12) * r2 * Z *
                               (Ex(27) * Sq(ph) - Ex(24) * z2 * ph +
                                Ex(36) * s2 * Y * Z * (y2 - Ex(3) * x2) + Ex(4) * Sq(z2)) +
                           (Ex(9) * x2 + Ex(9) * y2 - Ex(2) * z2) *
                               (Ex(-81) * Sq(ph) - Ex(72) * z2 * ph +
                                Ex(108) * s2 * X * Z * (x2 - Ex(3) * y2) + Ex(4) * Sq(z2)));
            return Clamp(P[0], r);
        }
        case 9: {  // f_comma
            Ex th = Atan2(Z, X);
            Ex r = Sqrt(Sq(X + P[0] * 0.25) + z2);
            Ex t = Cos(th * 0.5) * P[0] * 0.5 - Sqrt(Sq(r - P[0] * 0.75) + y2);
            t = Min(Z, t);
            Ex s = P[0] * 0.5 - Sqrt(Sq(X - P[0] * 0.5) + z2 + y2);
            return -Max(t, s);
        }
        case 10:    // f_cross_ellipsoids
        case 19:    // f_flange_cover
        case 32: {  // f_isect_ellipsoids
            Ex a = Exp(-(x2 * P[0] + y2 * P[0] + z2) * P[1]);
            Ex b = Exp(-(x2 * P[0] + y2 + z2 * P[0]) * P[1]);
            Ex c = Exp(-(x2 + y2 * P[0] + z2 * P[0]) * P[1]);
            Ex r = n == 10 ? Max(Max(a, b), c) : n == 32 ? Min(Min(a, b), c) : a + b + c;
            return P[3] - r * P[2];
        }
        case 11:  // f_crossed_trough
            return Clamp(P[0], x2 * z2 - Y);
        case 12:  // f_cubic_saddle
            return Clamp(P[0], -(Cube(X) - Cube(Y) - Z));
        case 13:    // f_cushion
        case 43: {  // f_odd (the same formula)
            Ex r = z2 * x2 - Sq(z2) - Ex(2) * Z * x2 + Ex(2) * z2 * Z + x2 - z2 - Sq(x2 - Z) -
                   Sq(y2) - Ex(2) * x2 * y2 - y2 * z2 + Ex(2) * y2 * Z + y2;
            return Clamp(P[0], r);
        }
        case 14:  // f_devils_curve
            return Clamp(P[0], -(Sq(x2) + Ex(2) * x2 * z2 - Ex(0.36) * x2 - Sq(y2) + Ex(0.25) * y2 +
                                 Sq(z2)));
        case 15: {  // f_devils_curve_2d
            Rot2D(X, Y, Z, P[3], P[4], P[5]);
            x2 = Sq(X);
            y2 = Sq(Y);
            return Clamp(P[0], -(x2 * (x2 - Sq(P[1])) - y2 * (y2 - Sq(P[2]))));
        }
        case 16: {  // f_dupin_cyclid
            Ex r2 = Sq(P[5]), ph = Sq(P[2]), th = Sq(P[4]);
            Ex p1 = ph - th - Sq(P[3] + P[1]);
            Ex p2 = ph - th - Sq(P[3] - P[1]);
            Ex p3 = Sq(P[3]), p4 = Sq(P[1]);
            Ex r = -(p1 * p2 * (Sq(x2) + Sq(y2) + Sq(z2)) +
                     Ex(2) * (p1 * p2 * (x2 * y2 + x2 * z2 + y2 * z2)) +
                     Ex(2) * r2 *
                         ((-th - p3 + ph + p4) * (Ex(2) * X * P[3] + Ex(2) * Y * P[4] - r2) -
                          Ex(4) * P[4] * ph * Y) *
                         (x2 + y2 + z2) +
                     Ex(4) * r2 * r2 * (P[3] * X + P[4] * Y) * (-r2 + P[4] * Y + P[3] * X) +
                     Ex(4) * r2 * r2 * p4 * y2 + r2 * r2 * r2 * r2);
            return Clamp(P[0], r);
        }
        case 17:  // f_ellipsoid
            return Sqrt(x2 * Sq(P[0]) + y2 * Sq(P[1]) + z2 * Sq(P[2]));
        case 18: {  // f_enneper: C integer divisions make 2/3, 1/4, 8/9 and 2/9 zero
            Ex z = Cond(Less(Abs(Z), 0.2), 0.2, Z);
            Ex r = (y2 - x2) / (Ex(2) * z) + Ex(2) * z2 / Ex(9);
            Ex r2 = (y2 - x2) / (Ex(4) * z);
            return Clamp(P[0], -(Cube(r) - Ex(6) * Sq(r2)));
        }
        case 20:  // f_folium_surface
            return Clamp(P[0],
                         (y2 + z2) * (Ex(1) + (P[2] - Ex(4) * P[1]) * X) + x2 * (Ex(1) + P[2]));
        case 21: {  // f_folium_surface_2d
            Rot2D(X, Y, Z, P[3], P[4], P[5]);
            x2 = Sq(X);
            y2 = Sq(Y);
            return Clamp(P[0], -(y2 * (Ex(1) + (P[2] - Ex(4) * P[1]) * X) + x2 * (Ex(1) + P[2])));
        }
        case 22:  // f_glob
            return Clamp(P[0], Ex(0.5) * Sq(x2) * X + Ex(0.5) * Sq(x2) - (y2 + z2));
        case 23: {  // f_heart
            Ex a = Ex(2) * x2 + y2 + z2 - Ex(1);
            return Clamp(P[0], -(Cube(a) - Ex(0.1) * x2 * z2 * Z - y2 * z2 * Z));
        }
        case 25: {  // f_helix1
            Ex r = Sqrt(x2 + z2);
            Ex t = Mod(Atan2(Z, X) * P[0] + Y * P[1] * P[0], 2 * kPi);
            Ex th = t + Less(t, 0.0) * (2 * kPi);
            Ex z = (th - kPi) / P[4] / (P[1] * P[0]);
            Ex x = r - P[3];
            Ex a = P[6] * (kPi / 180);
            Ex rx = Cond(Equal(P[6], 0.0), x, x * Cos(a) - z * Sin(a));
            Ex rz = Cond(Equal(P[6], 0.0), z, x * Sin(a) + z * Cos(a));
            Ex r2 = Cond(Equal(P[5], 1.0), Sqrt(Sq(x) + Sq(z)), Section(rx, rz, P[5], false));
            return -P[2] + Min(P[3] + r, r2);
        }
        case 26: {  // f_helix2
            Ex th = Y * P[1];
            Ex c = Cos(th), s = Sin(th);
            Ex a = X - P[3] * c, b = Z - P[3] * s;
            Ex x = a * c + b * s, z = -a * s + b * c;
            return Section(x, z, P[5], false) - P[2];
        }
        case 30:  // f_hunt_surface
            return Clamp(P[0], -(Ex(4) * Cube(x2 + y2 + z2 - Ex(13)) +
                                 Ex(27) * Sq(Ex(3) * x2 + y2 - Ex(4) * z2 - Ex(12))));
        case 31: {  // f_hyperbolic_torus
            Ex ph = Sq(P[1]), th = Sq(P[2]);
            return Clamp(P[0],
                         -(Sq(x2) + Ex(2) * x2 * y2 - Ex(2) * x2 * z2 - Ex(2) * (ph + th) * x2 +
                           Sq(y2) - Ex(2) * y2 * z2 + Ex(2) * (ph - th) * y2 + Sq(z2) +
                           Ex(2) * (ph + th) * z2 + Sq(ph - th)));
        }
        case 33:  // f_kampyle_of_eudoxus
            return Clamp(P[0], -((y2 + z2) - Sq(P[2]) * Sq(x2) + Sq(P[2]) * Sq(P[1]) * x2));
        case 34: {  // f_kampyle_of_eudoxus_2d (P2·P2·P1·P2 as in POV-Ray)
            Rot2D(X, Y, Z, P[3], P[4], P[5]);
            x2 = Sq(X);
            y2 = Sq(Y);
            return Clamp(P[0], -(y2 - Sq(P[2]) * Sq(x2) + Sq(P[2]) * P[1] * P[2] * x2));
        }
        case 35: {  // f_klein_bottle
            Ex s = x2 + y2 + z2;
            Ex m = s - Ex(2) * Y - Ex(1);
            return Clamp(P[0],
                         -((s + Ex(2) * Y - Ex(1)) * (Sq(m) - Ex(8) * z2) + Ex(16) * X * Z * m));
        }
        case 36:  // f_kummer_surface_v1
            return Clamp(P[0], -(Sq(x2) + Sq(y2) + Sq(z2) - x2 - y2 - z2 - x2 * y2 - x2 * z2 -
                                 y2 * z2 + Ex(1)));
        case 37:  // f_kummer_surface_v2
            return Clamp(P[0], -(Sq(x2) + Sq(y2) + Sq(z2) + P[1] * (x2 + y2 + z2) +
                                 P[2] * (x2 * y2 + x2 * z2 + y2 * z2) + P[3] * X * Y * Z - Ex(1)));
        case 38:  // f_lemniscate_of_gerono
            return Clamp(P[0], -(Sq(x2) - x2 + y2 + z2));
        case 39: {  // f_lemniscate_of_gerono_2d
            Rot2D(X, Y, Z, P[3], P[4], P[5]);
            x2 = Sq(X);
            y2 = Sq(Y);
            return Clamp(P[0], -(y2 - Sq(P[2]) * Sq(P[1]) * x2 + Sq(P[2]) * Sq(x2)));
        }
        case 40: {  // f_mesh1: fmod made non-negative, as POV-Ray does
            auto wrap = [](const Ex &a, const Ex &m) {
                Ex r = Mod(a, m);
                return r + Less(r, 0.0) * m;
            };
            Ex th = Ex(kPi) / P[0], ph = Ex(kPi) / P[1];
            auto strand = [&](const Ex &u, const Ex &half, const Ex &yOff) {
                Ex r = Abs(wrap(u, half * 2.0) - half) * P[2];
                Ex r2 = (Y + yOff) * P[4];
                return -Sqrt(Sq(r2) + Sq(r));
            };
            Ex t = strand(X, P[0], -(Cos(Z * ph) * P[3]));
            t = Max(strand(X - P[0], P[0], Cos(Z * ph) * P[3]), t);
            t = Max(strand(Z, P[1], Cos(X * th) * P[3]), t);
            return -Max(strand(Z - P[1], P[1], -(Cos(X * th) * P[3])), t);
        }
        case 41:  // f_mitre
            return Clamp(P[0], -(Ex(4) * x2 * (x2 + y2 + z2) - y2 * (Ex(1) - y2 - z2)));
        case 42:  // f_nodal_cubic
            return Clamp(P[0], -(Cube(Y) + Cube(Z) - Ex(6) * Y * Z));
        case 44: {  // f_ovals_of_cassini
            Ex r2 = x2 + y2 + z2 + Sq(P[1]);
            return Clamp(P[0], -(Sq(r2) - P[3] * Sq(P[1]) * (x2 + z2) - Sq(P[2])));
        }
        case 45:  // f_paraboloid
            return Clamp(P[0], -(x2 - Y + z2));
        case 46: {  // f_parabolic_torus
            Ex ph = Sq(P[1]), th = Sq(P[2]);
            return Clamp(P[0],
                         -(Sq(x2) + Ex(2) * x2 * y2 - Ex(2) * x2 * Z - (ph + th) * x2 + Sq(y2) -
                           Ex(2) * y2 * Z + (ph - th) * y2 + z2 + (ph + th) * Z + Sq(ph - th)));
        }
        case 47:  // f_ph
            return Atan2(Sqrt(x2 + z2), Y);
        case 48:  // f_pillow
            return Clamp(P[0], Sq(x2) + Sq(y2) + Sq(z2) - (x2 + y2 + z2));
        case 49:  // f_piriform
            return -Clamp(P[0], -((Sq(x2) - x2 * X) + y2 + z2));
        case 50: {  // f_piriform_2d
            Rot2D(X, Y, Z, P[4], P[5], P[6]);
            x2 = Sq(X);
            return Clamp(P[0], -(Sq(Y) - P[1] * Sq(P[3]) * x2 * X - P[2] * Sq(P[3]) * Sq(x2)));
        }
        case 51: {  // f_poly4
            Ex t = P[0] + P[1] * Y + P[2] * y2 + P[3] * y2 * Y + P[4] * Sq(y2);
            return -Max(t, -5.0) + Sqrt(x2 + z2);
        }
        case 52: {  // f_polytubes: the number of tubes must be known now
            if (!P[0].c) return std::nullopt;
            int count = int(*P[0].c);
            Ex r2 = P[1] + P[2] * Y + P[3] * y2 + P[4] * y2 * Y + P[5] * Sq(y2);
            Ex r = -10000.0;
            for (int i = 0; i < count; ++i) {
                double a = 2 * kPi / *P[0].c * i;
                Ex dx = X - r2 * std::sin(a), dz = Z - r2 * std::cos(a);
                r = Max(r, -Sqrt(Sq(dx) + Sq(dz)));
            }
            return -r;
        }
        case 53: {  // f_quantum
            Ex r = Sqrt(x2 + z2);
            Ex th = Cos(Atan2(r, Y));
            Ex rr = Sqrt(Sq(r) + y2) * 2.0;
            Ex t = Sq(rr) * Exp(-rr * 0.33333333) * (Ex(3) * Sq(th) - Ex(1));
            return (Sq(t) - Ex(12)) * -0.1;
        }
        case 54:  // f_quartic_paraboloid
            return Clamp(P[0], -(Sq(x2) + Sq(z2) - Y));
        case 55:  // f_quartic_saddle
            return Clamp(P[0], -(Sq(x2) - Sq(z2) - Y));
        case 56:  // f_quartic_cylinder
            return Clamp(P[0], -((x2 + z2) * y2 + Sq(P[2]) * (x2 + z2) - Sq(P[2]) * Sq(P[1])));
        case 57:  // f_r
            return Sqrt(x2 + y2 + z2);
        case 60: {  // f_rounded_box
            Ex ax = Max(Max(X - (P[1] - P[0]), 0.0), Max((P[0] - P[1]) - X, 0.0));
            Ex ay = Max(Max(Y - (P[2] - P[0]), 0.0), Max((P[0] - P[2]) - Y, 0.0));
            Ex az = Max(Max(Z - (P[3] - P[0]), 0.0), Max((P[0] - P[3]) - Z, 0.0));
            return -P[0] + Sqrt(Sq(ax) + Sq(ay) + Sq(az)) - 1e-6;
        }
        case 61:  // f_sphere
            return -P[0] + Sqrt(x2 + y2 + z2);
        case 62: {  // f_spikes
            Ex r = Exp(-(x2 + y2 + z2) * P[3]) * P[4] - Exp(-(x2 * P[0] + y2 * P[0] + z2) * P[1]) -
                   Exp(-(x2 * P[0] + y2 + z2 * P[0]) * P[1]) -
                   Exp(-(x2 + y2 * P[0] + z2 * P[0]) * P[1]);
            return -r * P[2];
        }
        case 63:  // f_spikes_2d
            return -(P[0] * Cos(P[1] * X) * Cos(P[2] * Z) * Exp(-P[3] * (x2 + z2)) - Y);
        case 64: {  // f_spiral
            Ex r = Sqrt(x2 + z2) + P[0] * Atan2(Z, X) / (2 * kPi);
            Ex r2 = Mod(r, P[0]) - P[0] * 0.5;
            r2 = Section(r2, Y, P[5], true);
            Ex rr = Sqrt(x2 + y2 + z2);
            return -Min(P[2] - rr, P[1] - Min(r2, rr));
        }
        case 65:  // f_steiners_roman
            return Clamp(P[0], -(x2 * y2 + x2 * z2 + y2 * z2 + X * Y * Z));
        case 66: {  // f_strophoid
            Ex r2 = Sq(P[3]);
            return Clamp(P[0], -((P[2] - X) * (y2 + z2) - r2 * P[1] * x2 - r2 * x2 * X));
        }
        case 67: {  // f_strophoid_2d
            Rot2D(X, Y, Z, P[4], P[5], P[6]);
            x2 = Sq(X);
            y2 = Sq(Y);
            Ex r2 = Sq(P[3]);
            return Clamp(P[0], -((P[2] - X) * y2 - r2 * P[1] * x2 - r2 * x2 * X));
        }
        case 68: {  // f_superellipsoid
            Ex p = Ex(2) / P[0], m = Ex(1) / P[1];
            return Ex(1) -
                   Pow(Pow(Pow(Abs(X), p) + Pow(Abs(Y), p), P[0] * m) + Pow(Abs(Z), Ex(2) * m),
                       P[1] * 0.5);
        }
        case 69:  // f_th
            return Atan2(X, Z);
        case 70: {  // f_torus
            Ex d = Sqrt(x2 + z2) - P[0];
            return -P[1] + Sqrt(Sq(d) + y2);
        }
        case 71: {  // f_torus2
            Ex ph = Sq(P[1]), th = Sq(P[2]);
            return Clamp(P[0], -(Sq(x2) + Sq(y2) + Sq(z2) + Ex(2) * x2 * y2 + Ex(2) * x2 * z2 +
                                 Ex(2) * y2 * z2 - Ex(2) * (ph + th) * x2 + Ex(2) * (ph - th) * y2 -
                                 Ex(2) * (ph + th) * z2 + Sq(ph - th)));
        }
        case 72:  // f_torus_gumdrop
            return Clamp(P[0], -(Ex(4) * (Sq(x2) + Sq(y2 + z2)) + Ex(17) * x2 * (y2 + z2) -
                                 Ex(20) * (x2 + y2 + z2) + Ex(17)));
        case 73:  // f_umbrella
            return Clamp(P[0], -(x2 - Y * z2));
        case 74:  // f_witch_of_agnesi
            return Clamp(P[0], -(P[1] * (Y - Ex(1)) + (x2 + z2) * Y));
        case 75: {  // f_witch_of_agnesi_2d
            Rot2D(X, Y, Z, P[3], P[4], P[5]);
            x2 = Sq(X);
            return Clamp(P[0], -(Sq(P[1]) * Y + x2 * Y - P[2]));
        }
        default:
            return std::nullopt;
    }
}

// ---- the parser -----------------------------------------------------------------------------

struct Failure {
    FunctionError e;
};

struct BuiltinInfo {
    const char *name;
    int minArgs, maxArgs;
};

const BuiltinInfo kBuiltins[] = {
    {"abs", 1, 1},  {"acos", 1, 1},    {"acosh", 1, 1},   {"asin", 1, 1},   {"asinh", 1, 1},
    {"atan", 1, 1}, {"atan2", 2, 2},   {"atanh", 1, 1},   {"ceil", 1, 1},   {"cos", 1, 1},
    {"cosh", 1, 1}, {"degrees", 1, 1}, {"div", 2, 2},     {"exp", 1, 1},    {"floor", 1, 1},
    {"int", 1, 1},  {"ln", 1, 1},      {"log", 1, 1},     {"max", 1, 1000}, {"min", 1, 1000},
    {"mod", 2, 2},  {"pow", 2, 2},     {"radians", 1, 1}, {"select", 3, 4}, {"sin", 1, 1},
    {"sinh", 1, 1}, {"sqr", 1, 1},     {"sqrt", 1, 1},    {"tan", 1, 1},    {"tanh", 1, 1},
};

class Translator {
  public:
    Translator(const FunctionLookup &lookup, size_t maxText, const PatternFunctionCalls &calls)
        : lookup_(lookup), maxText_(maxText), calls_(calls) {}

    // fn's body with its parameters bound to args.
    Ex Body(const FunctionDef &fn, const std::vector<Ex> &args, const Token &site, int depth) {
        if (depth > kMaxInlineDepth)
            Fail(site, "function calls nested deeper than " + std::to_string(kMaxInlineDepth) +
                           " levels while inlining '" + fn.name + "' (a recursive function?)");
        Scope s{&fn, {}, 0, depth};
        for (size_t i = 0; i < fn.params.size() && i < args.size(); ++i)
            s.bound[fn.params[i]] = args[i];
        Scope *saved = scope_;
        scope_ = &s;
        if (At().kind == TokKind::End) Fail(At(), "the function body is empty");
        Ex r = Expr();
        if (At().kind != TokKind::End)
            Fail(At(), "expected an operator or the end of the function, got " + Describe(At()));
        // Inlining can double the text at every level (f2 calls f1 twice, f1 calls f0 twice):
        // each call's translation is bounded, so the work stops within twice the bound.
        if (r.t.size() > maxText_)
            Fail(site, "inlining '" + (fn.name.empty() ? site.text : fn.name) + "' gives " +
                           std::to_string(r.t.size()) + " characters of expression, more than " +
                           std::to_string(maxText_) +
                           " (functions that call others several times grow exponentially; "
                           "the bound is 64 characters per node of the limit expr_nodes)");
        scope_ = saved;
        return r;
    }

    [[noreturn]] static void Fail(const Token &t, std::string m) {
        throw Failure{{t, std::move(m)}};
    }

  private:
    struct Scope {
        const FunctionDef *fn;
        std::map<std::string, Ex, std::less<>> bound;
        size_t pos;
        int depth;
    };

    const Token &At() const {
        static const Token kEnd;
        const std::vector<Token> &b = scope_->fn->body;
        if (scope_->pos < b.size()) return b[scope_->pos];
        if (!b.empty()) {  // an End token where the body stops, for messages
            static thread_local Token end;
            end = b.back();
            end.kind = TokKind::End;
            end.text.clear();
            return end;
        }
        return kEnd;
    }
    const Token &Next() {
        const Token &t = At();
        ++scope_->pos;
        return t;
    }
    bool EatPunct(std::string_view p) {
        if (At().IsPunct(p)) {
            ++scope_->pos;
            return true;
        }
        return false;
    }
    static std::string Describe(const Token &t) {
        if (t.kind == TokKind::End) return "the end of the function";
        if (t.kind == TokKind::Number) return "the number " + ExprNumber(t.number);
        return "'" + t.text + "'";
    }
    void Expect(std::string_view p, const std::string &what) {
        if (!EatPunct(p))
            Fail(At(), "expected '" + std::string(p) + "' " + what + ", got " + Describe(At()));
    }

    Ex Expr() {
        Ex l = AndExpr();
        while (EatPunct("|")) {
            Ex r = AndExpr();
            l = Arith(Wrap(l, -2) + " | " + Wrap(r, -1), -2, {&l, &r});
        }
        return l;
    }
    Ex AndExpr() {
        Ex l = CmpExpr();
        while (EatPunct("&")) {
            Ex r = CmpExpr();
            l = Arith(Wrap(l, -1) + " & " + Wrap(r, 0), -1, {&l, &r});
        }
        return l;
    }
    Ex CmpExpr() {
        Ex l = Sum();
        for (;;) {
            const Token &t = At();
            const char *op = nullptr;
            for (const char *o : {"<", "<=", "=", "!=", ">=", ">"})
                if (t.IsPunct(o)) op = o;
            if (!op) return l;
            Next();
            Ex r = Sum();
            l = Arith(Wrap(l, 0) + " " + op + " " + Wrap(r, 1), 0, {&l, &r});
        }
    }
    Ex Sum() {
        Ex l = Term();
        for (;;) {
            if (EatPunct("+"))
                l = l + Term();
            else if (EatPunct("-"))
                l = l - Term();
            else
                return l;
        }
    }
    Ex Term() {
        Ex l = Unary();
        for (;;) {
            if (EatPunct("*"))
                l = l * Unary();
            else if (EatPunct("/"))
                l = l / Unary();
            else
                return l;
        }
    }
    Ex Unary() {
        if (EatPunct("-")) return -Unary();
        if (EatPunct("+")) return Unary();
        if (EatPunct("!")) {
            Ex a = Unary();
            return Fold("(!" + Wrap(a, 4) + ")", {&a});
        }
        return Primary();
    }
    Ex Primary() {
        const Token &t = At();
        if (t.kind == TokKind::Number) {
            Next();
            return Ex(t.number);
        }
        if (t.IsPunct("(")) {
            Next();
            Ex r = Expr();
            Expect(")", "to close '('");
            return r;
        }
        if (t.kind != TokKind::Identifier)
            Fail(t, "expected a number, a name or '(', got " + Describe(t));
        Token name = Next();
        if (auto it = scope_->bound.find(name.text); it != scope_->bound.end()) {
            if (At().IsPunct("(")) Fail(name, "'" + name.text + "' is a parameter, not a function");
            return it->second;
        }
        // u and v are POV-Ray's other names of x and y.
        if ((name.text == "u" || name.text == "v") && !At().IsPunct("(")) {
            auto it = scope_->bound.find(name.text == "u" ? "x" : "y");
            if (it != scope_->bound.end()) return it->second;
        }
        if (name.text == "pi" && !At().IsPunct("(")) return Ex(kPi);
        for (const char *w : {"pattern", "pigment", "transform", "spline", "noise3d"})
            if (name.text == w)
                Fail(name, "'" + name.text + "' functions are not modelled (noise/pattern)");
        if (name.text == "sum" || name.text == "prod")
            Fail(name, "'" + name.text + "' is not supported in isosurface functions");
        const BuiltinInfo *builtin = nullptr;
        for (const BuiltinInfo &b : kBuiltins)
            if (name.text == b.name) builtin = &b;
        const FunctionDef *user = nullptr;
        if (!builtin) {
            auto cap = scope_->fn->captured.find(name.text);
            user = cap != scope_->fn->captured.end() ? cap->second.get()
                   : lookup_                         ? lookup_(name.text)
                                                     : nullptr;
        }
        if (!builtin && !user)
            Fail(name, "unknown name '" + name.text +
                           "' (not a parameter, pi, a built-in or a "
                           "declared function)");
        if (!At().IsPunct("(")) Fail(name, "function '" + name.text + "' needs arguments in ()");
        Next();
        std::vector<Ex> args;
        if (!EatPunct(")")) {
            for (;;) {
                args.push_back(Expr());
                if (EatPunct(",")) continue;
                if (EatPunct(")")) break;
                Fail(At(), "expected ',' or ')' in the arguments of '" + name.text + "', got " +
                               Describe(At()));
            }
        }
        if (user && (user->pigment || user->pigmentFunction)) return PatternCall(*user, name, args);
        if (At().IsPunct(".")) Fail(At(), "vector function members ('.x') are not supported");
        if (builtin) return Builtin(*builtin, name, args);
        return UserCall(*user, name, args);
    }

    void CheckCount(const Token &name, size_t n, size_t lo, size_t hi) {
        if (n >= lo && n <= hi) return;
        std::string want = lo == hi   ? std::to_string(lo)
                           : hi > 100 ? "at least " + std::to_string(lo)
                                      : std::to_string(lo) + " or " + std::to_string(hi);
        Fail(name, "'" + name.text + "' takes " + want + " argument" + (hi == 1 ? "" : "s") +
                       ", got " + std::to_string(n));
    }

    Ex Builtin(const BuiltinInfo &b, const Token &name, const std::vector<Ex> &a) {
        CheckCount(name, a.size(), size_t(b.minArgs), size_t(b.maxArgs));
        const std::string &f = name.text;
        if (f == "min" || f == "max") {
            Ex r = a[0];
            for (size_t i = 1; i < a.size(); ++i) r = f == "min" ? Min(r, a[i]) : Max(r, a[i]);
            return r;
        }
        if (f == "sqr") return Sq(a[0]);
        if (f == "pow") return Pow(a[0], a[1]);
        if (f == "ln") return Call1("log", a[0]);  // native log is natural
        if (f == "log") return Call1("log10", a[0]);
        if (f == "degrees") return a[0] * (180 / kPi);
        if (f == "radians") return a[0] * (kPi / 180);
        if (f == "div") return Call1("int", a[0] / a[1]);
        if (f == "select") {
            if (a.size() == 3) return Select(a[0], a[1], a[2]);
            // select(a, b, c, d) = a < 0 ? b : (a = 0 ? c : d): d where a is NaN, as in POV-Ray.
            return Select(a[0], a[1], Cond(Equal(a[0], 0.0), a[2], a[3]));
        }
        if (a.size() == 1) return Call1(b.name, a[0]);
        return Call2(b.name, a[0], a[1]);
    }

    static std::optional<int> InternalNumber(const FunctionDef &fn) {
        const std::vector<Token> &b = fn.body;
        if (b.size() >= 4 && b[0].IsWord("internal") && b[1].IsPunct("(") &&
            b[2].kind == TokKind::Number && b[3].IsPunct(")"))
            return int(b[2].number);
        return std::nullopt;
    }

    // A pattern function's value or a pigment function's component (`.x`, `.red`, `.gray`, ...
    // as POV-Ray's compile_member names them): a call the native expression leaves to the
    // pattern evaluator.
    Ex PatternCall(const FunctionDef &fn, const Token &name, const std::vector<Ex> &args) {
        if (!calls_)
            Fail(name, "'" + name.text + "' is a " + (fn.pigmentFunction ? "pigment" : "pattern") +
                           " function: zeroset models those in pigments, not in isosurfaces "
                           "(noise/pattern functions are not modelled)");
        CheckCount(name, args.size(), 3, 3);
        std::string member;
        if (fn.pigmentFunction) {
            if (!EatPunct("."))
                Fail(name, "'" + name.text +
                               "' is a pigment function: it needs a member (.red, .green, .blue, "
                               ".filter, .transmit, .gray or .x, .y, .z, .t)");
            const Token &m = Next();
            static const std::map<std::string, std::string, std::less<>> kMembers = {
                {"x", "red"},
                {"u", "red"},
                {"red", "red"},
                {"y", "green"},
                {"v", "green"},
                {"green", "green"},
                {"z", "blue"},
                {"blue", "blue"},
                {"t", "filter"},
                {"filter", "filter"},
                {"transmit", "transmit"},
                {"gray", "gray"},
                {"grey", "gray"}};
            auto it = kMembers.find(m.text);
            if (m.kind != TokKind::Identifier || it == kMembers.end())
                Fail(m, "unknown member ." + m.text + " of pigment function '" + name.text +
                            "' (expected .red, .green, .blue, .filter, .transmit, .gray or "
                            ".x, .y, .z, .t)");
            member = "." + it->second;
        } else if (At().IsPunct(".")) {
            Fail(At(), "'" + name.text + "' is a pattern function: its value has no members");
        }
        const std::string called = calls_(fn, name.text) + member;
        return Ex::Text(called + "(" + args[0].t + ", " + args[1].t + ", " + args[2].t + ")");
    }

    Ex UserCall(const FunctionDef &fn, const Token &name, const std::vector<Ex> &args) {
        if (std::optional<int> n = InternalNumber(fn)) {
            if (*n < 0 || *n >= kInternalCount)
                Fail(name, "'" + name.text + "': no internal function " + std::to_string(*n));
            const InternalInfo &info = kInternals[*n];
            if (!info.modelled)
                Fail(name,
                     std::string(info.name) + (*n >= 76 || *n == 29 || *n == 58 || *n == 59
                                                   ? ": noise/pattern functions are not modelled"
                                                   : ": this internal function is not modelled"));
            CheckCount(name, args.size(), size_t(info.params) + 3, size_t(info.params) + 3);
            std::vector<Ex> p(args.begin() + 3, args.end());
            std::optional<Ex> r = Internal(*n, args[0], args[1], args[2], p);
            if (!r)
                Fail(name, std::string(info.name) +
                               ": needs a constant tube count (its first parameter)");
            return *r;
        }
        CheckCount(name, args.size(), fn.params.size(), fn.params.size());
        Translator inner(lookup_, maxText_, calls_);
        return inner.Body(fn, args, name, scope_->depth + 1);
    }

    const FunctionLookup &lookup_;
    size_t maxText_;
    const PatternFunctionCalls &calls_;
    Scope *scope_ = nullptr;
};

}  // namespace

std::variant<std::string, FunctionError> TranslateFunction(
    const FunctionDef &fn, const FunctionLookup &lookup, size_t maxText,
    const PatternFunctionCalls &patternCalls) {
    try {
        Translator t(lookup, maxText, patternCalls);
        Token site = fn.body.empty() ? Token{} : fn.body.front();
        if (fn.params.size() > 3)
            Translator::Fail(site, "an isosurface function has 3 parameters (x, y, z); '" +
                                       fn.name + "' declares " + std::to_string(fn.params.size()));
        std::vector<Ex> xyz = {Ex::Text("x"), Ex::Text("y"), Ex::Text("z")};
        if (fn.pigment)
            Translator::Fail(site, std::string("a ") +
                                       (fn.pigmentFunction ? "pigment" : "pattern") +
                                       " function: zeroset models those in pigments, not in "
                                       "isosurfaces (noise/pattern functions are not modelled)");
        if (fn.body.size() >= 1 && fn.body[0].IsWord("internal")) {
            Translator::Fail(
                site, "'" + fn.name + "' is an internal function: call it with its parameters");
        }
        std::vector<Ex> args(xyz.begin(), xyz.begin() + long(fn.params.size()));
        Ex r = t.Body(fn, args, site, 0);
        return r.t;
    } catch (const Failure &f) {
        return f.e;
    }
}

std::variant<std::shared_ptr<FunctionPatternDesc>, FunctionError> TranslateFunctionPattern(
    const FunctionDef &fn, const FunctionLookup &lookup, size_t maxText,
    std::vector<std::string> *approximations) {
    auto desc = std::make_shared<FunctionPatternDesc>();
    auto calls = [&](const FunctionDef &f, const std::string &name) -> std::string {
        for (const FunctionPatternDesc::Called &c : desc->functions)
            if (c.source == f.pigment && c.pigment == f.pigmentFunction) return c.name;
        auto taken = [&](const std::string &n) {
            return std::any_of(desc->functions.begin(), desc->functions.end(),
                               [&](const FunctionPatternDesc::Called &c) { return c.name == n; });
        };
        std::string unique = name;
        for (int i = 2; taken(unique); ++i) unique = name + "_" + std::to_string(i);
        desc->functions.push_back({unique, f.pigmentFunction, f.pigment});
        if (approximations)
            approximations->insert(approximations->end(), f.approximations.begin(),
                                   f.approximations.end());
        return unique;
    };
    auto text = TranslateFunction(fn, lookup, maxText, calls);
    if (auto *err = std::get_if<FunctionError>(&text)) return *err;
    desc->expression = std::get<std::string>(text);
    if (std::optional<std::string> err = CompileFunctionPattern(*desc))
        return FunctionError{fn.body.empty() ? Token{} : fn.body.front(),
                             "function pattern: " + *err};
    return desc;
}

}  // namespace zs::pov
