#include "core/mutation.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace zs::mutation {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct Active {
    std::string name;
    double amount = 0;
    std::string error;
};

const Active &Parse() {
    static const Active active = [] {
        Active a;
        const char *env = std::getenv("ZEROSET_MUTANT");
        if (!env || !*env) return a;
        const std::string value = env;
        if (!kBuilt) {
            a.error = "ZEROSET_MUTANT=" + value +
                      " is set, but this build has no mutants (configure with "
                      "-DZEROSET_MUTATIONS=ON)";
            return a;
        }
        const size_t colon = value.find(':');
        const std::string name = value.substr(0, colon);
        const Mutant *m = nullptr;
        for (const Mutant &k : AllMutants())
            if (name == k.name) m = &k;
        if (!m) {
            a.error = "ZEROSET_MUTANT: unknown mutant '" + name + "' (expected one of:";
            for (const Mutant &k : AllMutants()) a.error += std::string(" ") + k.name;
            a.error += ")";
            return a;
        }
        a.amount = m->defaultAmount;
        if (colon != std::string::npos) {
            const std::string text = value.substr(colon + 1);
            char *end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (std::isnan(m->defaultAmount)) {
                a.error = "ZEROSET_MUTANT: '" + name + "' takes no amount (got '" + text + "')";
                return a;
            }
            if (text.empty() || *end || !std::isfinite(v)) {
                a.error =
                    "ZEROSET_MUTANT: expected a number after '" + name + ":' (got '" + text + "')";
                return a;
            }
            a.amount = v;
        }
        a.name = name;
        return a;
    }();
    return active;
}

}  // namespace

const std::vector<Mutant> &AllMutants() {
    static const std::vector<Mutant> all = {
        {"hit-distance", 1e-4, "every first hit's distance along the ray times (1 + AMOUNT)"},
        {"blob-component", 1,
         "the first blob component's field times (1 - AMOUNT) in the "
         "intersection (1: dropped); Inside() keeps it"},
        {"normal-tilt", 180,
         "spheres' normals turned by AMOUNT degrees about the object's z axis "
         "(180: their x and y reversed)"},
        {"normal-flip", kNone, "spheres' normals reversed (outward becomes inward)"},
        {"torus-sheet", kNone,
         "where a ray crosses a torus's tube twice, the near crossing pair "
         "is lost"},
        {"pixel-column", 1, "the middle column of the image traced AMOUNT pixels to the right"},
        {"grazing-root", 0.05,
         "where a ray's first two crossings of an object lie within AMOUNT "
         "(relative) of each other, the second is taken"},
        {"highlight", 0.2, "every phong and specular highlight times (1 + AMOUNT)"},
        {"layer-order", kNone, "a layered texture's layers composited bottom first"},
        {"import-drop-object", kNone, "the .pov import leaves out the scene's last object"},
        {"import-add-object", kNone, "the .pov import adds a sphere at the camera's look_at"},
        {"import-drop-transform", kNone, "the .pov import ignores an object's first translate"},
        {"import-csg-op", kNone, "the .pov import reads difference and intersection as union"},
        {"import-inverse", kNone, "the .pov import ignores inverse"},
    };
    return all;
}

std::string CheckEnvironment() { return Parse().error; }
std::string_view ActiveName() { return Parse().name; }
double ActiveAmount() { return Parse().amount; }

}  // namespace zs::mutation
