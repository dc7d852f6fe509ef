// libFuzzer target: the isosurface expression parser and its evaluators.
// Input: the expression on the first line; the bytes after it choose a box.
// Properties: parsing either succeeds or reports an offset inside the text; the interval value over
// the box encloses the point values at its corners and centre, and is marked partial where one of
// them is undefined (the interval tracer's soundness);
// the expression written in POV-Ray syntax (ToPov, as `zeroset export` writes it) and read back
// by the SDL importer has the same values.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <variant>

#include "core/expr/expr.h"
#include "core/math/interval.h"
#include "importers/pov/pov_importer.h"

using namespace zs;

namespace {

[[noreturn]] void Fail(const std::string &text, const char *what, double v, double lo, double hi) {
    std::fprintf(stderr, "expression \"%s\": %s (value %.17g, interval [%.17g, %.17g])\n",
                 text.c_str(), what, v, lo, hi);
    std::abort();
}

// A coordinate in [-4, 4] from two bytes.
double Coord(const uint8_t *&p, const uint8_t *end) {
    unsigned v = 0;
    for (int i = 0; i < 2; ++i) v = v * 256 + (p < end ? *p++ : 0x80);
    return (double(v) / 65535.0 - 0.5) * 8;
}

bool SameValue(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) == std::isnan(b);
    if (a == b) return true;
    return std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 4096) return -1;
    const uint8_t *nl = static_cast<const uint8_t *>(std::memchr(data, '\n', size));
    const uint8_t *exprEnd = nl ? nl : data + size;
    std::string text(reinterpret_cast<const char *>(data), exprEnd - data);
    auto parsed = ParseExpression(text);
    if (auto *err = std::get_if<ExprError>(&parsed)) {
        if (err->offset > text.size()) Fail(text, "error offset past the end", 0, 0, 0);
        return 0;
    }
    const ExprProgram &f = std::get<ExprProgram>(parsed);
    const uint8_t *p = nl ? nl + 1 : data + size, *end = data + size;
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        double u = Coord(p, end), v = Coord(p, end);
        lo[a] = std::min(u, v);
        hi[a] = std::max(u, v);
    }
    Interval box =
        f.Eval<Interval>(Interval(lo[0], hi[0]), Interval(lo[1], hi[1]), Interval(lo[2], hi[2]));
    // The POV-Ray text (what `zeroset export` writes) read back by the SDL importer.
    const std::string pov = f.ToPov();
    std::shared_ptr<const ExprProgram> back;
    try {
        PovImportOptions opt;
        opt.debugOut = [](const std::string &) {};
        PovImportResult r =
            ParsePovScene("isosurface { function { " + pov + " } contained_by { box { -1, 1 } } }",
                          "fuzz.pov", opt);
        if (r.scene.objects.size() != 1) Fail(text, "the SDL importer read no isosurface", 0, 0, 0);
        const auto *iso = std::get_if<IsosurfaceDesc>(&r.scene.objects[0].shape);
        if (!iso) return 0;  // imported as another exact shape (a polynomial): not compared here
        back = iso->program;
    } catch (const SceneError &e) {
        Fail(text,
             ("ToPov() is not read back by the SDL importer: " + pov + ": " + e.what()).c_str(), 0,
             0, 0);
    }
    const ExprProgram &g = *back;
    // The interval value encloses every defined point value, and is marked partial (or empty)
    // where a point value is undefined: with POV-Ray's semantics an undefined operand of max,
    // min, a comparison, select or pow(x, 0) gives a number, so the interval must know where
    // its operands may be undefined (core/math/interval.h), comparisons and logic included.
    for (int k = 0; k < 9; ++k) {
        double q[3];
        for (int a = 0; a < 3; ++a)
            q[a] = k == 8 ? 0.5 * (lo[a] + hi[a]) : ((k >> a) & 1 ? hi[a] : lo[a]);
        double v = f.Eval<double>(q[0], q[1], q[2]);
        if (!std::isnan(v) && !(box.lo <= v && v <= box.hi))
            Fail(text, "the interval value does not enclose a point value", v, box.lo, box.hi);
        if (std::isnan(v) && !box.IsEmpty() && !box.partial)
            Fail(text, "a point value is undefined but the interval is not marked partial", v,
                 box.lo, box.hi);
        if (!SameValue(v, g.Eval<double>(q[0], q[1], q[2])))
            Fail(text, ("ToPov() read back evaluates differently: " + pov).c_str(), v,
                 g.Eval<double>(q[0], q[1], q[2]), 0);
        (void)f.Gradient(Point3(q[0], q[1], q[2]));
    }
    (void)f.GradientBound(Interval(lo[0], hi[0]), Interval(lo[1], hi[1]), Interval(lo[2], hi[2]));
    (void)f.ToPoly();
    return 0;
}
