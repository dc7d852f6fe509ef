// importers/pov/sdl_function: POV-Ray function bodies translated into native expressions. The
// internal functions are checked against POV-Ray itself where it is installed (one run prints
// every internal at random points with #debug).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "core/expr/expr.h"
#include "importers/pov/sdl_function.h"
#include "system/povray_runner.h"

namespace zs::pov {
namespace {

// A stand-in for the SDL lexer: numbers, words and the punctuation of function bodies.
std::vector<Token> Lex(const std::string &s, int line = 1) {
    std::vector<Token> out;
    size_t i = 0;
    int col = 1;
    auto push = [&](TokKind k, std::string text, double v, size_t len) {
        Token t;
        t.kind = k;
        t.text = std::move(text);
        t.number = v;
        t.file = 0;
        t.line = line;
        t.column = col;
        out.push_back(t);
        i += len;
        col += int(len);
    };
    while (i < s.size()) {
        char c = s[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
            ++col;
        } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            char *end = nullptr;
            double v = std::strtod(s.c_str() + i, &end);
            size_t len = size_t(end - (s.c_str() + i));
            push(TokKind::Number, s.substr(i, len), v, len);
        } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            size_t e = i;
            while (e < s.size() && (std::isalnum(static_cast<unsigned char>(s[e])) || s[e] == '_'))
                ++e;
            push(TokKind::Identifier, s.substr(i, e - i), 0, e - i);
        } else {
            std::string two = s.substr(i, 2);
            if (two == "<=" || two == ">=" || two == "!=")
                push(TokKind::Punct, two, 0, 2);
            else
                push(TokKind::Punct, std::string(1, c), 0, 1);
        }
    }
    Token end;
    end.line = line;
    end.column = col;
    out.push_back(end);
    return out;
}

FunctionDef Def(const std::string &name, const std::string &body,
                std::vector<std::string> params = {"x", "y", "z"}, int line = 1) {
    return {name, std::move(params), Lex(body, line)};
}

// functions.inc's internals as POV-Ray declares them.
const std::map<std::string, int> kInternalNumbers = {
    {"f_algbr_cyl1", 0},
    {"f_algbr_cyl2", 1},
    {"f_algbr_cyl3", 2},
    {"f_algbr_cyl4", 3},
    {"f_bicorn", 4},
    {"f_bifolia", 5},
    {"f_blob", 6},
    {"f_blob2", 7},
    {"f_boy_surface", 8},
    {"f_comma", 9},
    {"f_cross_ellipsoids", 10},
    {"f_crossed_trough", 11},
    {"f_cubic_saddle", 12},
    {"f_cushion", 13},
    {"f_devils_curve", 14},
    {"f_devils_curve_2d", 15},
    {"f_dupin_cyclid", 16},
    {"f_ellipsoid", 17},
    {"f_enneper", 18},
    {"f_flange_cover", 19},
    {"f_folium_surface", 20},
    {"f_folium_surface_2d", 21},
    {"f_glob", 22},
    {"f_heart", 23},
    {"f_helical_torus", 24},
    {"f_helix1", 25},
    {"f_helix2", 26},
    {"f_hex_x", 27},
    {"f_hunt_surface", 30},
    {"f_hyperbolic_torus", 31},
    {"f_isect_ellipsoids", 32},
    {"f_kampyle_of_eudoxus", 33},
    {"f_kampyle_of_eudoxus_2d", 34},
    {"f_klein_bottle", 35},
    {"f_kummer_surface_v1", 36},
    {"f_kummer_surface_v2", 37},
    {"f_lemniscate_of_gerono", 38},
    {"f_lemniscate_of_gerono_2d", 39},
    {"f_mesh1", 40},
    {"f_mitre", 41},
    {"f_nodal_cubic", 42},
    {"f_odd", 43},
    {"f_ovals_of_cassini", 44},
    {"f_paraboloid", 45},
    {"f_parabolic_torus", 46},
    {"f_ph", 47},
    {"f_pillow", 48},
    {"f_piriform", 49},
    {"f_piriform_2d", 50},
    {"f_poly4", 51},
    {"f_polytubes", 52},
    {"f_quantum", 53},
    {"f_quartic_paraboloid", 54},
    {"f_quartic_saddle", 55},
    {"f_quartic_cylinder", 56},
    {"f_r", 57},
    {"f_ridged_mf", 59},
    {"f_rounded_box", 60},
    {"f_sphere", 61},
    {"f_spikes", 62},
    {"f_spikes_2d", 63},
    {"f_spiral", 64},
    {"f_steiners_roman", 65},
    {"f_strophoid", 66},
    {"f_strophoid_2d", 67},
    {"f_superellipsoid", 68},
    {"f_th", 69},
    {"f_torus", 70},
    {"f_torus2", 71},
    {"f_torus_gumdrop", 72},
    {"f_umbrella", 73},
    {"f_witch_of_agnesi", 74},
    {"f_witch_of_agnesi_2d", 75},
    {"f_noise3d", 76},
};

struct Library {
    std::map<std::string, FunctionDef, std::less<>> defs;
    Library() {
        for (const auto &[name, n] : kInternalNumbers)
            defs[name] = Def(name, "internal(" + std::to_string(n) + ")");
    }
    void Add(FunctionDef d) { defs[d.name] = std::move(d); }
    FunctionLookup Lookup() const {
        return [this](std::string_view n) -> const FunctionDef * {
            auto it = defs.find(n);
            return it == defs.end() ? nullptr : &it->second;
        };
    }
};

std::string Translate(const Library &lib, const std::string &body,
                      std::vector<std::string> params = {"x", "y", "z"}) {
    auto r = TranslateFunction(Def("", body, std::move(params)), lib.Lookup());
    if (auto *e = std::get_if<FunctionError>(&r)) {
        ADD_FAILURE() << body << ": " << e->message;
        return "0";
    }
    return std::get<std::string>(r);
}

FunctionError TranslateError(const Library &lib, const std::string &body) {
    auto r = TranslateFunction(Def("", body), lib.Lookup());
    EXPECT_TRUE(std::holds_alternative<FunctionError>(r)) << body;
    if (auto *e = std::get_if<FunctionError>(&r)) return *e;
    return {};
}

ExprProgram Prog(const std::string &text) {
    auto r = ParseExpression(text);
    if (auto *e = std::get_if<ExprError>(&r)) {
        ADD_FAILURE() << text << ": " << e->message << " at " << e->offset;
        return std::get<ExprProgram>(ParseExpression("0"));
    }
    return std::get<ExprProgram>(std::move(r));
}

double Eval(const Library &lib, const std::string &body, Point3 p = {0, 0, 0}) {
    return Prog(Translate(lib, body))(p);
}

TEST(PovFunctionTest, OperatorsAndPrecedence) {
    Library lib;
    EXPECT_EQ(Eval(lib, "1 + 2 * 3 - 8 / 4"), 5);
    EXPECT_EQ(Eval(lib, "-2 * -3"), 6);
    EXPECT_EQ(Eval(lib, "1 + 2 < 4"), 1);  // comparisons below +
    EXPECT_EQ(Eval(lib, "0 & 1 | 1"), 1);  // | below &
    EXPECT_EQ(Eval(lib, "1 | 0 & 0"), 1);
    EXPECT_EQ(Eval(lib, "2 = 2 & 3 != 4"), 1);  // & below the comparisons
    EXPECT_EQ(Eval(lib, "(1 < 2) + (2 <= 2) + (3 > 4) + (4 >= 5)"), 2);
    EXPECT_EQ(Eval(lib, "x*x + y - z", {2, 3, 4}), 3);
    EXPECT_EQ(Eval(lib, "u + 10*v", {1, 2, 3}), 21);  // u, v are x, y
}

TEST(PovFunctionTest, ChainsOfComparisonsAndLogicStayFlat) {
    // With a parenthesis per comparison, a chain of a hundred was nested too deeply for the native
    // parser (fuzz_expression, through zeroset export's text). The levels keep their precedence.
    Library lib;
    std::string body = "x";
    for (int i = 0; i < 150; ++i)
        body += std::string(i % 2 ? " = " : " < ") + std::to_string(i % 3);
    const std::string t = Translate(lib, body + " & y | z");
    EXPECT_EQ(t.find('('), std::string::npos) << t.substr(0, 120);
    EXPECT_EQ(Prog(t)({0, 1, 0}), Prog(body + " & y | z")({0, 1, 0}));
    EXPECT_EQ(Eval(lib, "x < y = z", {1, 2, 1}), 1);    // (x < y) = z
    EXPECT_EQ(Eval(lib, "x < (y = z)", {1, 2, 1}), 0);  // 1 < 0
    EXPECT_EQ(Eval(lib, "(x | y) & z", {1, 0, 0}), 0);
    EXPECT_EQ(Eval(lib, "x | y & z", {1, 0, 0}), 1);
    EXPECT_EQ(Eval(lib, "-(x < y) + 2*(x = y)", {1, 2, 0}), -1);
}

TEST(PovFunctionTest, Builtins) {
    Library lib;
    EXPECT_DOUBLE_EQ(Eval(lib, "log(1000)"), 3);  // POV-Ray's log is base 10
    EXPECT_DOUBLE_EQ(Eval(lib, "ln(exp(2))"), 2);
    EXPECT_DOUBLE_EQ(Eval(lib, "degrees(pi)"), 180);
    EXPECT_DOUBLE_EQ(Eval(lib, "radians(90)"), M_PI / 2);
    EXPECT_EQ(Eval(lib, "div(7, 2) + 10*div(-7, 2)"), 3 - 30);
    EXPECT_EQ(Eval(lib, "sqr(x)", {-3, 0, 0}), 9);
    EXPECT_EQ(Eval(lib, "mod(-7, 3) + 10*int(-2.5) + 100*floor(-2.5) + 1000*ceil(0.5)"),
              -1 - 20 - 300 + 1000);
    EXPECT_EQ(Eval(lib, "min(3, x, 5, 2)", {1, 0, 0}), 1);
    EXPECT_EQ(Eval(lib, "max(3, x, 5, 2)", {1, 0, 0}), 5);
    EXPECT_EQ(Eval(lib, "min(x)", {1, 0, 0}), 1);
    EXPECT_DOUBLE_EQ(Eval(lib, "atan2(1, -1)"), 3 * M_PI / 4);
    EXPECT_DOUBLE_EQ(Eval(lib, "pow(2, 10) + abs(-1) + sqrt(16)"), 1029);
    for (double a : {-1.0, 0.0, 2.0}) {
        EXPECT_EQ(Eval(lib, "select(x, 1, 2)", {a, 0, 0}), a < 0 ? 1 : 2);
        EXPECT_EQ(Eval(lib, "select(x, 1, 2, 3)", {a, 0, 0}), a < 0 ? 1 : a == 0 ? 2 : 3);
    }
    for (const char *f : {"tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "atanh",
                          "sin", "cos", "exp"}) {
        std::string body = std::string(f) + "(0.3)";
        double want = Prog(body)({0, 0, 0});
        EXPECT_DOUBLE_EQ(Eval(lib, body), want) << f;
    }
    EXPECT_DOUBLE_EQ(Eval(lib, "acosh(2)"), std::acosh(2.0));
}

TEST(PovFunctionTest, InlinesUserFunctionsWithRenamedParameters) {
    Library lib;
    lib.Add(Def("F", "a*b + a", {"a", "b"}));
    lib.Add(Def("G", "F(y, x) - F(x, 1)"));  // x, y inside G are G's own parameters
    lib.Add(Def("H", "G(z, x, y) * 2", {"x", "y", "z"}));
    // F(x + 1, y) = (x + 1) y + x + 1
    Point3 p(0.5, 2, -1);
    EXPECT_DOUBLE_EQ(Eval(lib, "F(x + 1, y)", p), 1.5 * 2 + 1.5);
    // G(a, b, c) = F(b, a) - F(a, 1) = b a + b - (a + a)
    auto G = [](double a, double b) { return b * a + b - 2 * a; };
    EXPECT_DOUBLE_EQ(Eval(lib, "G(x, y, z)", p), G(0.5, 2));
    EXPECT_DOUBLE_EQ(Eval(lib, "H(x, y, z)", p), 2 * G(-1, 0.5));
    // Arguments are parenthesised: F(1 - x, 2) is (1 - x)·2 + (1 - x), not 1 - x·2 + 1 - x.
    EXPECT_DOUBLE_EQ(Eval(lib, "F(1 - x, 2)", p), 0.5 * 2 + 0.5);
    // A declared function with its own parameter names used as the isosurface function.
    auto r = TranslateFunction(Def("K", "p*p + q - r", {"p", "q", "r"}), lib.Lookup());
    ASSERT_TRUE(std::holds_alternative<std::string>(r));
    EXPECT_DOUBLE_EQ(Prog(std::get<std::string>(r))({2, 3, 4}), 3);
}

TEST(PovFunctionTest, Errors) {
    Library lib;
    lib.Add(Def("Rec", "Rec(x, y, z) + 1"));
    lib.Add(Def("A", "B(x, y, z)"));
    lib.Add(Def("B", "A(x, y, z)"));
    lib.Add(Def("Two", "a + b", {"a", "b"}));
    FunctionError e = TranslateError(lib, "Rec(x, y, z)");
    EXPECT_NE(e.message.find("recursive"), std::string::npos) << e.message;
    e = TranslateError(lib, "A(x, y, z)");
    EXPECT_NE(e.message.find("recursive"), std::string::npos) << e.message;

    auto r = TranslateFunction(Def("", "x +\n foo(y)", {"x", "y", "z"}, 7), lib.Lookup());
    ASSERT_TRUE(std::holds_alternative<FunctionError>(r));
    e = std::get<FunctionError>(r);
    EXPECT_EQ(e.where.text, "foo");
    EXPECT_EQ(e.where.line, 7);
    EXPECT_EQ(e.where.column, 6);
    EXPECT_NE(e.message.find("unknown name 'foo'"), std::string::npos) << e.message;

    e = TranslateError(lib, "Two(x)");
    EXPECT_NE(e.message.find("takes 2 arguments, got 1"), std::string::npos) << e.message;
    EXPECT_EQ(e.where.text, "Two");
    e = TranslateError(lib, "f_torus(x, y, z, 1)");
    EXPECT_NE(e.message.find("takes 5 arguments, got 4"), std::string::npos) << e.message;
    e = TranslateError(lib, "atan2(x)");
    EXPECT_NE(e.message.find("takes 2 arguments"), std::string::npos) << e.message;
    e = TranslateError(lib, "f_noise3d(x, y, z)");
    EXPECT_EQ(e.message, "f_noise3d: noise/pattern functions are not modelled");
    e = TranslateError(lib, "f_ridged_mf(x, y, z, 1, 2, 3, 4, 5, 6)");
    EXPECT_NE(e.message.find("noise/pattern functions are not modelled"), std::string::npos);
    e = TranslateError(lib, "f_hex_x(x, y, z, 1)");
    EXPECT_NE(e.message.find("f_hex_x: this internal function is not modelled"), std::string::npos)
        << e.message;
    e = TranslateError(lib, "pattern { bozo }");
    EXPECT_NE(e.message.find("not modelled"), std::string::npos) << e.message;
    e = TranslateError(lib, "x + ");
    EXPECT_NE(e.message.find("the end of the function"), std::string::npos) << e.message;
    e = TranslateError(lib, "(x + y");
    EXPECT_NE(e.message.find("expected ')'"), std::string::npos) << e.message;
    e = TranslateError(lib, "x y");
    EXPECT_EQ(e.where.text, "y");
    e = TranslateError(lib, "sin");
    EXPECT_NE(e.message.find("needs arguments"), std::string::npos) << e.message;
    e = TranslateError(lib, "true");
    EXPECT_NE(e.message.find("unknown name 'true'"), std::string::npos) << e.message;
}

TEST(PovFunctionTest, InternalsByHand) {
    Library lib;
    Point3 p(1, 2, 3);
    double d = std::sqrt(1 + 9) - 0.5;
    EXPECT_NEAR(Eval(lib, "f_torus(x, y, z, 0.5, 0.1)", p), std::sqrt(d * d + 4) - 0.1, 1e-15);
    EXPECT_NEAR(Eval(lib, "f_sphere(x, y, z, 2)", p), std::sqrt(14.0) - 2, 1e-15);
    EXPECT_NEAR(Eval(lib, "f_r(x, y, z)", p), std::sqrt(14.0), 1e-15);
    // A rounded box of half-size <1, 1.5, 2>, radius 0.25 (minus POV-Ray's 1e-6).
    EXPECT_NEAR(Eval(lib, "f_rounded_box(x, y, z, 0.25, 1, 1.5, 2)", {2, 0, 0}), 1 - 1e-6, 1e-15);
    EXPECT_NEAR(Eval(lib, "f_rounded_box(x, y, z, 0.25, 1, 1.5, 2)", {0, 0, 0}), -0.25 - 1e-6,
                1e-15);
    // Value printed by POV-Ray 3.7 for #debug str(f_torus(1,2,3,0.5,0.1),0,9).
    EXPECT_NEAR(Eval(lib, "f_torus(1, 2, 3, 0.5, 0.1)"), 3.229823169, 1e-9);
    // Constant arguments fold: a constant call is a number.
    EXPECT_EQ(Translate(lib, "f_sphere(3, 4, 0, 1)"), "4");
}

TEST(PovFunctionTest, PrefersSquaresTheIntervalTracerBoundsTightly) {
    Library lib;
    std::string t = Translate(lib, "f_sphere(x, y, z, 1)");
    ExprProgram f = Prog(t);
    Interval v = f.Eval<Interval>(Interval(-1, 1), Interval(-1, 1), Interval(-1, 1));
    EXPECT_GE(v.lo, -1 - 1e-12) << t;  // sqrt of a non-negative sum: never below -radius
}

// ---- every modelled internal against POV-Ray 3.7 ---------------------------------------------

bool HavePovray() {
    const char *path = std::getenv("PATH");
    if (!path) return false;
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':'))
        if (access((std::filesystem::path(dir) / "povray").c_str(), X_OK) == 0) return true;
    return false;
}

struct InternalCase {
    std::string name;
    std::vector<double> params;
};

std::vector<InternalCase> InternalCases() {
    std::vector<InternalCase> c = {
        {"f_algbr_cyl1", {1, 10, 0, 0, 0}},
        {"f_algbr_cyl1", {0.8, 5, 1, 0.5, 30}},
        {"f_algbr_cyl2", {1, 10, 0, 0, 0}},
        {"f_algbr_cyl2", {1, 10, 1, 0.4, 0}},
        {"f_algbr_cyl3", {1, 10, 1, 0.3, -20}},
        {"f_algbr_cyl4", {1, 10, 1, 0.3, 45}},
        {"f_bicorn", {1, 0.7}},
        {"f_bifolia", {1, 3}},
        {"f_blob", {0.7, 1, 0.9, 0.8, 1.1}},
        {"f_blob2", {1, 2, 1.5, 0.5}},
        {"f_boy_surface", {1, 0.5}},
        {"f_comma", {1}},
        {"f_cross_ellipsoids", {0.5, 2, 1, 0.3}},
        {"f_crossed_trough", {1}},
        {"f_cubic_saddle", {1}},
        {"f_cushion", {1}},
        {"f_devils_curve", {1}},
        {"f_devils_curve_2d", {1, 1.2, 0.8, 0, 0, 0}},
        {"f_devils_curve_2d", {1, 1.2, 0.8, 1, 0.5, 15}},
        {"f_dupin_cyclid", {1, 4, 2, 2, 0.5, 3}},
        {"f_ellipsoid", {1, 2, 0.5}},
        {"f_enneper", {1}},
        {"f_flange_cover", {0.5, 2, 1, 0.3}},
        {"f_folium_surface", {1, 1, 1}},
        {"f_folium_surface_2d", {1, 1, 1, 1, 0.3, 10}},
        {"f_glob", {1}},
        {"f_heart", {1}},
        {"f_helix1", {2, 5, 0.1, 0.6, 1, 1, 0}},
        {"f_helix1", {3, 4, 0.1, 0.6, 0.7, 0.5, 30}},
        {"f_helix1", {1, 2, 0.2, 0.5, 1.3, 0, 0}},
        {"f_helix2", {0, 4, 0.3, 0.5, 0, 1, 0}},
        {"f_helix2", {0, 4, 0.3, 0.5, 0, 0.6, 0}},
        {"f_hunt_surface", {1}},
        {"f_hyperbolic_torus", {1, 1, 0.5}},
        {"f_isect_ellipsoids", {0.5, 2, 1, 0.3}},
        {"f_kampyle_of_eudoxus", {1, 0.5, 1.2}},
        {"f_kampyle_of_eudoxus_2d", {1, 0.5, 1.2, 1, 0.2, 20}},
        {"f_klein_bottle", {1}},
        {"f_kummer_surface_v1", {1}},
        {"f_kummer_surface_v2", {1, -0.5, 0.7, 1.3}},
        {"f_lemniscate_of_gerono", {1}},
        {"f_lemniscate_of_gerono_2d", {1, 0.7, 1.1, 1, 0.4, -10}},
        {"f_mesh1", {0.5, 0.7, 1.1, 0.3, 1.2}},
        {"f_mitre", {1}},
        {"f_nodal_cubic", {1}},
        {"f_odd", {1}},
        {"f_ovals_of_cassini", {1, 0.5, 0.6, 3}},
        {"f_paraboloid", {1}},
        {"f_parabolic_torus", {1, 0.8, 0.3}},
        {"f_ph", {}},
        {"f_pillow", {1}},
        {"f_piriform", {1}},
        {"f_piriform_2d", {1, 1, 0.5, 1.2, 1, 0.3, 25}},
        {"f_poly4", {0.3, 0.2, -0.5, 0.1, 0.4}},
        {"f_polytubes", {5, 0.2, 0.3, 0.1, -0.2, 0.05}},
        {"f_quantum", {1}},
        {"f_quartic_paraboloid", {1}},
        {"f_quartic_saddle", {1}},
        {"f_quartic_cylinder", {1, 0.6, 0.8}},
        {"f_r", {}},
        {"f_rounded_box", {0.2, 1, 0.7, 0.5}},
        {"f_sphere", {0.8}},
        {"f_spikes", {0.1, 2, 1, 0.5, 1.5}},
        {"f_spikes_2d", {1, 3, 2, 0.5}},
        {"f_spiral", {0.3, 0.1, 1.5, 0, 0, 1}},
        {"f_spiral", {0.3, 0.1, 1.5, 0, 0, 0.5}},
        {"f_spiral", {0.3, 0.1, 1.5, 0, 0, 0}},
        {"f_steiners_roman", {1}},
        {"f_strophoid", {1, 0.5, 0.7, 1.2}},
        {"f_strophoid_2d", {1, 0.5, 0.7, 1.2, 1, 0.2, 10}},
        {"f_superellipsoid", {0.5, 0.7}},
        {"f_superellipsoid", {1, 1}},
        {"f_th", {}},
        {"f_torus", {0.8, 0.3}},
        {"f_torus2", {1, 0.8, 0.3}},
        {"f_torus_gumdrop", {1}},
        {"f_umbrella", {1}},
        {"f_witch_of_agnesi", {1, 0.5}},
        {"f_witch_of_agnesi_2d", {1, 0.5, 0.3, 1, 0.2, 30}},
    };
    return c;
}

TEST(PovFunctionTest, InternalsMatchPovRay) {
    if (!HavePovray()) GTEST_SKIP() << "povray not on PATH";
    Library lib;
    const unsigned seed = 99;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    struct Sample {
        std::string body;
        Point3 p;
    };
    std::vector<Sample> samples;
    std::ostringstream pov;
    pov.precision(17);
    pov << "#version 3.7;\n#include \"functions.inc\"\n";
    for (const InternalCase &c : InternalCases()) {
        std::string call = c.name + "(x, y, z";
        for (double v : c.params) {
            std::ostringstream s;
            s.precision(17);
            s << v;
            call += ", " + s.str();
        }
        call += ")";
        for (int k = 0; k < 8; ++k) {
            Point3 p(u(rng), u(rng), u(rng));
            int i = int(samples.size());
            samples.push_back({call, p});
            pov << "#declare F" << i << " = function { " << call << " }\n"
                << "#debug concat(\"S " << i << " \", str(F" << i << "(" << p.x << ", " << p.y
                << ", " << p.z << "), 0, 15), \"\\n\")\n";
        }
    }
    pov << "camera { location <0, 0, -1> look_at <0, 0, 0> }\n";
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("zs_povfn_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "internals.pov") << pov.str();
    PovRunOptions opt;
    opt.threads = 1;
    PovRunResult r =
        RunPovray((dir / "internals.pov").string(), (dir / "out.png").string(), 1, 1, opt);
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(r.Ok()) << r.message << "\n" << r.output.substr(0, 4000);
    std::map<int, double> got;
    std::istringstream lines(r.output);
    std::string line;
    while (std::getline(lines, line)) {
        size_t at = line.find("S ");
        if (at == std::string::npos) continue;
        std::istringstream ls(line.substr(at + 2));
        int i;
        std::string v;
        if (ls >> i >> v) got[i] = std::strtod(v.c_str(), nullptr);
    }
    ASSERT_EQ(got.size(), samples.size()) << r.output.substr(0, 2000);
    std::map<std::string, ExprProgram> progs;
    int compared = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
        const Sample &s = samples[i];
        auto it = progs.find(s.body);
        if (it == progs.end()) it = progs.emplace(s.body, Prog(Translate(lib, s.body))).first;
        double want = got[int(i)];
        double have = it->second(s.p);
        if (!std::isfinite(want)) continue;
        ++compared;
        EXPECT_NEAR(have, want, 1e-9 * (1 + std::abs(want)))
            << "seed " << seed << ": " << s.body << " at <" << s.p.x << ", " << s.p.y << ", "
            << s.p.z << ">";
    }
    EXPECT_GT(compared, int(samples.size()) * 9 / 10);
}

}  // namespace
}  // namespace zs::pov

namespace zs::pov {
namespace {

// Undefined operands (sqrt of a negative) in POV-Ray's own function VM against the translated
// native expression, point by point: POV-Ray's max(a, b) is a < b ? b : a, min(a, b) is
// a < b ? a : b, a > b is !(a <= b), int() truncates to 32 bits; the native evaluator follows
// (core/expr/dual.h, docs/expressions.md). Both NaN counts as the same answer.
TEST(PovFunctionTest, UndefinedValuesMatchPovRay) {
    if (!HavePovray()) GTEST_SKIP() << "povray not on PATH";
    Library lib;
    const std::vector<std::string> bodies = {
        "max(x, sqrt(y))",
        "max(sqrt(y), x)",
        "min(x, sqrt(y))",
        "min(sqrt(y), x)",
        "max(x, sqrt(y), 3)",
        "min(x, sqrt(y), 5)",
        "min(sqrt(y), x, 5)",
        "(sqrt(y) < x)",
        "(sqrt(y) <= x)",
        "(sqrt(y) > x)",
        "(sqrt(y) >= x)",
        "(sqrt(y) = x)",
        "(sqrt(y) != x)",
        "(sqrt(y) & x)",
        "(x | sqrt(y))",
        "select(sqrt(y), x, 2)",
        "select(sqrt(y), 1, 2, 3)",
        "select(x, 1, 2, 3)",
        "pow(sqrt(y), 0)",
        "pow(1, sqrt(y))",
        "int(sqrt(y))",
        "int(x * 2e9)",
        "div(x * 1e10, 3)",
        "mod(x, sqrt(y))",
        "abs(sqrt(y)) + x",
        "max(x, log(y))",
        "min(acos(x), y)",
    };
    const std::vector<Point3> points = {{2, -1, 0}, {-2, -1, 0}, {0, -1, 0},     {2, 4, 0},
                                        {-3, 9, 0}, {1.5, 0, 0}, {0.25, -0.5, 0}};
    std::ostringstream pov;
    pov.precision(17);
    pov << "#version 3.7;\n";
    for (size_t b = 0; b < bodies.size(); ++b) {
        pov << "#declare F" << b << " = function { " << bodies[b] << " }\n";
        for (size_t k = 0; k < points.size(); ++k)
            pov << "#debug concat(\"S " << b << " " << k << " \", str(F" << b << "(" << points[k].x
                << ", " << points[k].y << ", " << points[k].z << "), 0, 15), \"\\n\")\n";
    }
    pov << "camera { location <0, 0, -1> look_at <0, 0, 0> }\n";
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("zs_povnan_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "undefined.pov") << pov.str();
    PovRunOptions opt;
    opt.threads = 1;
    PovRunResult r =
        RunPovray((dir / "undefined.pov").string(), (dir / "out.png").string(), 1, 1, opt);
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(r.Ok()) << r.message << "\n" << r.output.substr(0, 4000);
    std::map<std::pair<int, int>, double> got;
    std::istringstream lines(r.output);
    std::string line;
    while (std::getline(lines, line)) {
        size_t at = line.find("S ");
        if (at == std::string::npos) continue;
        std::istringstream ls(line.substr(at + 2));
        int b, k;
        std::string v;
        if (ls >> b >> k >> v) got[{b, k}] = std::strtod(v.c_str(), nullptr);  // "-nan" too
    }
    ASSERT_EQ(got.size(), bodies.size() * points.size()) << r.output.substr(0, 2000);
    int undefined = 0;
    for (size_t b = 0; b < bodies.size(); ++b) {
        ExprProgram f = Prog(Translate(lib, bodies[b]));
        for (size_t k = 0; k < points.size(); ++k) {
            const double want = got[{int(b), int(k)}], have = f(points[k]);
            undefined += std::isnan(want);
            if (std::isnan(want)) {
                EXPECT_TRUE(std::isnan(have)) << bodies[b] << " at point " << k << ": " << have;
            } else {
                EXPECT_NEAR(have, want, 1e-12 * (1 + std::abs(want)))
                    << bodies[b] << " at point " << k;
            }
        }
    }
    EXPECT_GT(undefined, 10);
}

}  // namespace
}  // namespace zs::pov
