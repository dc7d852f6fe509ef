// Deliberate errors, for the mutation tests of the validation itself (tests/mutation/README.md):
// does `zeroset compare` fail, and name the right check, when the renderer or the importer is
// wrong in a known way? A mutant exists only in a build configured with -DZEROSET_MUTATIONS=ON
// and is switched on at run time by the environment, one at a time:
//
//     ZEROSET_MUTANT=hit-distance:1e-4 zeroset compare scene.yaml
//
// In every other build ZS_MUTANT(name) is the constant false and the code it guards compiles away.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace zs::mutation {

struct Mutant {
    const char *name;
    double defaultAmount;  // what :AMOUNT means is in `what`; NaN: takes no amount
    const char *what;
};

// Every mutant the code knows, in the order of tests/mutation/README.md.
const std::vector<Mutant> &AllMutants();

#ifdef ZEROSET_MUTATIONS
inline constexpr bool kBuilt = true;
#else
inline constexpr bool kBuilt = false;
#endif

// ZEROSET_MUTANT checked against AllMutants(): "" if it is unset or names one, else the error
// message (the program stops with it). Without ZEROSET_MUTATIONS, any value is an error: a test
// that sets it must not pass by running the correct code.
std::string CheckEnvironment();

// The active mutant's name ("" if none) and amount (its default if none was given).
std::string_view ActiveName();
double ActiveAmount();

}  // namespace zs::mutation

#ifdef ZEROSET_MUTATIONS
#define ZS_MUTANT(name) (::zs::mutation::ActiveName() == (name))
#define ZS_MUTANT_AMOUNT() (::zs::mutation::ActiveAmount())
#else
#define ZS_MUTANT(name) false
#define ZS_MUTANT_AMOUNT() 0.0
#endif
