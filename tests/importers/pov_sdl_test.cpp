// importers/pov: the SDL language layer — lexer, directives, macros, includes, limits and
// expressions. Expected values printed by #debug were measured with POV-Ray 3.7.0.10 on the same
// text (see the comments); pov_povray_test.cpp checks a few files against a live povray too.
#include <gtest/gtest.h>

#include <string>

#include "tests/importers/pov_test_util.h"

namespace zs {
namespace {

using povtest::Debug;
using povtest::ErrorOf;
using povtest::Import;
using povtest::TempDir;

// Expects `haystack` to contain `needle`, printing both otherwise.
#define EXPECT_HAS(haystack, needle)                                 \
    EXPECT_NE(std::string(haystack).find(needle), std::string::npos) \
        << "expected to find: " << (needle) << "\nin: " << (haystack)

// ---- lexer -----------------------------------------------------------------------------------

TEST(PovSdl, LexerCommentsStringsAndNumbers) {
    // POV-Ray 3.7.0.10 prints: "a<TAB>b\c"d", "0.500 0.0010 250.0 1.0", "after-nested".
    const std::string out = Debug(R"(
#debug concat("a\tb\\c\"d", "\n")
#debug concat(str(.5,0,3), " ", str(1e-3,0,4), " ", str(2.5E2,0,1), " ", str(1.,0,1), "\n")
/* outer /* inner */ still comment */ #debug "after-nested\n"
// line comment #debug "no\n"
)");
    EXPECT_EQ(out, "a\tb\\c\"d\n0.500 0.0010 250.0 1.0\nafter-nested\n");
}

TEST(PovSdl, LexerReadsSubnormalsAndRefusesOverflow) {
    // strtod reports underflow as ERANGE too: 1.2e-313 (written by zeroset export) was refused.
    EXPECT_EQ(Debug("#debug str(1.1994333206923413e-313 * 1e300, 0, 3)\n"), "0.000");
    EXPECT_EQ(Debug("#debug str(2e-310 * 1e300 * 1e10, 0, 1)\n"), "2.0");
    const std::string e = ErrorOf("#declare A = 1e400;\n");
    EXPECT_HAS(e, "test.pov:1:14: error:");
    EXPECT_HAS(e, "out of the double range");
}

TEST(PovSdl, LexerBadCharacterHasLineAndColumn) {
    const std::string e = ErrorOf("sphere { 0, 1 }\n  #declare A = 1;\n    \x01\xff\n");
    EXPECT_HAS(e, "test.pov:3:5: error:");
}

TEST(PovSdl, LexerUnterminatedStringAndComment) {
    const std::string s = ErrorOf("#declare A = 1;\n#debug \"abc\n");
    EXPECT_HAS(s, "test.pov:2:8: error:");
    EXPECT_HAS(s, "string");
    const std::string c = ErrorOf("#declare A = 1;\n /* open /* nested */ never closed\n");
    EXPECT_HAS(c, "test.pov:2:2: error:");
    EXPECT_HAS(c, "comment");
}

// ---- #declare / #local -----------------------------------------------------------------------

TEST(PovSdl, LocalAndDeclareScopes) {
    // POV-Ray 3.7.0.10 prints "in:7" then "out:1 0": #declare of a name that is local in the
    // macro changes the local; the global X and the local Y are untouched / gone afterwards.
    const std::string out = Debug(R"(
#declare X = 1;
#macro M()
  #local X = 5;
  #declare X = 7;
  #debug concat("in:", str(X,0,0), "\n")
  #local Y = 3;
#end
M()
#debug concat("out:", str(X,0,0), " ", str(defined(Y),0,0), "\n")
)");
    EXPECT_EQ(out, "in:7\nout:1 0\n");
}

TEST(PovSdl, LocalInIncludeIsLocalToIt) {
    TempDir dir("localinc");
    dir.Write("inc.inc", "#local L = 4;\n#declare G = L + 1;\n");
    const std::string main = dir.Write("main.pov", R"(
#include "inc.inc"
#debug concat(str(G,0,0), " ", str(defined(L),0,0), "\n")
sphere { 0, 1 }
)");
    std::string out;
    PovImportOptions opt;
    opt.debugOut = [&out](const std::string &s) { out += s; };
    LoadPovScene(main, opt);
    EXPECT_EQ(out, "5 0\n");
}

TEST(PovSdl, Undef) {
    EXPECT_EQ(Debug("#declare A = 1;\n#undef A\n#debug str(defined(A),0,0)\n"
                    "#ifdef (A) #debug \"yes\" #else #debug \"no\" #end\n"),
              "0no");
}

// ---- conditionals and loops ------------------------------------------------------------------

TEST(PovSdl, IfElseifElseNestingSkipsUntakenBranches) {
    const std::string out = Debug(R"(
#declare A = 2;
#if (A = 1)
  #debug concat(str(Undefined_Thing,0,0), "one\n")
#elseif (A = 2)
  #if (A > 5) #debug Nope #else #debug "two\n" #end
#else
  #error "not reached"
#end
#if (0) #debug Nope #elseif (0) #debug Nope #else #debug "else\n" #end
#ifdef (A) #debug "defA\n" #end
#ifndef (B) #debug "undefB\n" #else #debug Nope #end
#ifdef (B) #if (B) #debug Nope #end #end
)");
    EXPECT_EQ(out, "two\nelse\ndefA\nundefB\n");
}

TEST(PovSdl, WhileAndFor) {
    // POV-Ray 3.7.0.10: "55", "10741", "0.00 0.25 0.50 0.75 1.00 ", and after an empty
    // #for (I, 1, 0) the variable holds its start value 1.
    const std::string out = Debug(R"(
#declare S = 0; #declare I = 1;
#while (I <= 10) #declare S = S + I; #declare I = I + 1; #end
#debug concat(str(S,0,0), "\n")
#for (J, 10, 1, -3) #debug str(J,0,0) #end
#debug "\n"
#for (J, 0, 1, 0.25) #debug concat(str(J,0,2), " ") #end
#debug "\n"
#for (K, 1, 0) #debug "never" #end
)");
    EXPECT_EQ(out, "55\n10741\n0.00 0.25 0.50 0.75 1.00 \n");
}

TEST(PovSdl, ComparisonsLoopsAndCasesUsePovraysEpsilon) {
    // POV-Ray 3.7.0.10 prints these lines: =, !=, <= and >= compare with a tolerance of 1e-10,
    // < and > exactly; #for runs while the variable is within 1e-10 of its end (so
    // #for (I, 0, 0.3, 0.1) runs 4 times), #case matches within 1e-10, #range is exact.
    const std::string out = Debug(R"(
#macro B(C) #if (C) #debug "1" #else #debug "0" #end #end
#macro T(E) #if (1 = 1 + E) #debug "1" #else #debug "0" #end #end
#macro F(E) #declare N=0; #for (I, 0, 1, 1 + E) #declare N=N+1; #end #debug str(N,0,0) #end
T(1e-11) T(1e-10) T(0.9e-10) T(1e-9) T(-1e-11) #debug "\n"
B((1 + 1e-11 <= 1)) B((1 + 1e-9 <= 1)) B((1 != 1 + 1e-11)) B((1 != 1 + 1e-9)) #debug "\n"
B((1 < 1 + 1e-11)) B((1 - 1e-11 >= 1)) B((1 - 1e-9 >= 1)) B((1 > 1 - 1e-11)) #debug "\n"
B((1 != 1 + 1.5e-10)) B((1 = 1 + 1.5e-10)) #debug "\n"
F(1e-11) F(0.9e-10) F(1e-10) F(1e-9) #debug "\n"
#declare N=0; #for (I, 1 + 1e-11, 1) #declare N=N+1; #end #debug str(N,0,0)
#declare N=0; #for (I, 1, 0, -1 - 1e-11) #declare N=N+1; #end #debug str(N,0,0)
#declare N=0; #for (I, 0, 0.3, 0.1) #declare N=N+1; #end #debug concat(str(N,0,0), "\n")
#if (0.1 + 0.2 = 0.3) #debug "eq\n" #else #debug "neq\n" #end
#switch (1 + 1e-11) #case (1) #debug "case-eq" #break #else #debug "case-ne" #end
#switch (1 + 1e-11) #range (0, 1) #debug " range-in" #break #else #debug " range-out" #end
)");
    EXPECT_EQ(out, "10101\n1001\n1101\n10\n2221\n124\neq\ncase-eq range-out");
}

TEST(PovSdl, SwitchCaseRangeBreakFallThrough) {
    // POV-Ray 3.7.0.10: "two-or-three", "four", "range", "else9".
    const std::string out = Debug(R"(
#switch (2)
 #case (1) #debug "one\n"
 #case (2)
 #case (3) #debug "two-or-three\n"
 #case (4) #debug "four\n" #break
 #else #debug "else\n"
#end
#switch (5.5) #range (5, 6) #debug "range\n" #break #else #debug "else\n" #end
#switch (9) #case (1) #debug "x\n" #else #debug "else9\n" #end
)");
    EXPECT_EQ(out, "two-or-three\nfour\nrange\nelse9\n");
}

// ---- macros ----------------------------------------------------------------------------------

TEST(PovSdl, MacrosParametersRecursionAndExpressions) {
    // POV-Ray 3.7.0.10: "120", "9 9" (arguments are values: Sq(1+2) is 9, not 1+2*1+2).
    const std::string out = Debug(R"(
#macro Fact(N) #if (N <= 1) 1 #else N*Fact(N-1) #end #end
#debug concat(str(Fact(5),0,0), "\n")
#macro Sq(A) A*A #end
#declare B = Sq(3);
#debug concat(str(B,0,0), " ", str(Sq(1+2),0,0), "\n")
#macro Ball(C, R) sphere { C, R } #end
#macro Say(S, N) #debug concat(S, str(N,0,1), "\n") #end
Say("n=", 2.5)
)");
    EXPECT_EQ(out, "120\n9 9\nn=2.5\n");
    PovImportResult r = Import(
        "#macro Ball(C, R) sphere { C, R } #end\nBall(<1,2,3>, 0.5)\n"
        "object { Ball(0, 2) translate x }\n");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const auto &s = povtest::ShapeAs<SphereDesc>(r.scene.objects[0]);
    EXPECT_EQ(s.center.y, 2);
    EXPECT_EQ(s.radius, 0.5);
    EXPECT_EQ(povtest::ShapeAs<SphereDesc>(r.scene.objects[1]).radius, 2);
}

TEST(PovSdl, MacroIdentifierArgumentsAreReferences) {
    // POV-Ray 3.7.0.10 prints "S1 5", "S2 6", "S1expr 1", "S3 P=2", "S3 2", "S1paren 1",
    // "2 1": a lone identifier argument is passed by reference (#declare and #local of the
    // parameter both assign the caller's identifier); an expression, even (M), is a value.
    const std::string out = Debug(R"(
#macro S1(P) #declare P = 5; #end
#macro S2(P) #local P = 6; #end
#macro S3(P) #declare P = P + 1; #debug concat("S3 P=", str(P,0,0), "\n") #end
#declare M = 1; S1(M) #debug concat("S1 ", str(M,0,0), "\n")
#declare M = 1; S2(M) #debug concat("S2 ", str(M,0,0), "\n")
#declare M = 1; S1(M+0) #debug concat("S1expr ", str(M,0,0), "\n")
#declare M = 1; S3(M) #debug concat("S3 ", str(M,0,0), "\n")
#declare M = 1; S1((M)) #debug concat("S1paren ", str(M,0,0), "\n")
#macro Swap(P, Q) #local T = P; #declare P = Q; #declare Q = T; #end
#declare M = 1; #declare N = 2;
Swap(M, N)
#debug concat(str(M,0,0), " ", str(N,0,0), "\n")
#macro Outer(A) S1(A) #end
#declare K = 0; Outer(K) #debug concat("nested ", str(K,0,0), "\n")
)");
    EXPECT_EQ(out, "S1 5\nS2 6\nS1expr 1\nS3 P=2\nS3 2\nS1paren 1\n2 1\nnested 5\n");
}

// Known gap (not fixed): POV-Ray 3.7.0.10 passes an array element argument by reference too
// (it prints "5"); the importer passes it by value and prints "1".
TEST(PovSdl, DISABLED_MacroArrayElementArgumentsAreReferences) {
    EXPECT_EQ(Debug("#macro S1(P) #declare P = 5; #end\n#declare Ar = array[2] {1, 2};\n"
                    "S1(Ar[0])\n#debug str(Ar[0],0,0)\n"),
              "5");
}

TEST(PovSdl, MacroArgumentCountError) {
    const std::string e = ErrorOf("#macro Two(A, B) A+B #end\n\n#declare Q = Two(1);\n");
    EXPECT_HAS(e, "test.pov:3:");
    EXPECT_HAS(e, "Two");
    EXPECT_HAS(e, "2 arguments");
    EXPECT_HAS(e, "declared at test.pov:1:8");
}

// ---- #version, #debug, #warning, #error, #default -------------------------------------------

TEST(PovSdl, VersionDebugWarningError) {
    PovImportResult r;
    std::string out;
    PovImportOptions opt;
    opt.debugOut = [&out](const std::string &s) { out += s; };
    r = ParsePovScene("#version 3.7;\n#debug \"d\"\n#warning \"careful\"\nsphere { 0, 1 }\n",
                      "test.pov", opt);
    EXPECT_EQ(out, "dcareful");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_HAS(r.warnings[0], "test.pov:3:1: warning:");
    EXPECT_HAS(r.warnings[0], "careful");
    const std::string e = ErrorOf("#declare A = 1;\n  #error concat(\"bad \", str(A,0,0))\n");
    EXPECT_HAS(e, "test.pov:2:3: error:");
    EXPECT_HAS(e, "bad 1");
}

TEST(PovSdl, DefaultFinishAppliesToLaterObjects) {
    PovImportResult r = Import(R"(
sphere { 0, 1 pigment { rgb 1 } }
#default { finish { ambient 0.3 } }
sphere { 0, 1 pigment { rgb 1 } }
sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 } }
)");
    ASSERT_EQ(r.scene.objects.size(), 3u);
    ASSERT_TRUE(r.scene.objects[0].material && r.scene.objects[1].material &&
                r.scene.objects[2].material);
    EXPECT_DOUBLE_EQ(r.scene.objects[0].material->ambient.g, 0.1);
    EXPECT_DOUBLE_EQ(r.scene.objects[1].material->ambient.g, 0.3);
    EXPECT_DOUBLE_EQ(r.scene.objects[2].material->ambient.g, 0.5);
}

// ---- arrays ----------------------------------------------------------------------------------

TEST(PovSdl, Arrays) {
    // POV-Ray 3.7.0.10: "2 3 2 6", "20".
    const std::string out = Debug(R"(
#declare Arr = array[2][3] { {1,2,3}, {4,5,6} };
#debug concat(str(dimension_size(Arr,1),0,0), " ", str(dimension_size(Arr,2),0,0), " ",
              str(dimensions(Arr),0,0), " ", str(Arr[1][2],0,0), "\n")
#declare Arr[0][1] = 20;
#debug concat(str(Arr[0][1],0,0), "\n")
#declare V = array[3] { <1,2,3>, x, 7 };
#declare I = 0; #declare S = 0;
#while (I < dimension_size(V,1)) #declare S = S + V[I].x; #declare I = I + 1; #end
#debug concat(str(S,0,0), "\n")
)");
    EXPECT_EQ(out, "2 3 2 6\n20\n9\n");
}

TEST(PovSdl, ArrayErrors) {
    // POV-Ray 3.7.0.10: "Array subscript out of range" and "Attempt to access uninitialized
    // array element", both at line 2.
    const std::string range = ErrorOf("#declare U = array[3] {1,2,3};\n#debug str(U[3],0,0)\n");
    EXPECT_HAS(range, "test.pov:2:");
    EXPECT_HAS(range, "range");
    const std::string uninit = ErrorOf("#declare U = array[3];\n#debug str(U[1],0,0)\n");
    EXPECT_HAS(uninit, "test.pov:2:");
    EXPECT_HAS(uninit, "not initialised");
    const std::string assign = ErrorOf("#declare U = array[3];\n#declare U[-1] = 2;\n");
    EXPECT_HAS(assign, "test.pov:2:");
    EXPECT_HAS(assign, "out of range");
}

// ---- #include --------------------------------------------------------------------------------

TEST(PovSdl, IncludeSearchesSceneFolderThenIncludePaths) {
    TempDir dir("inc");
    dir.Write("scene/local.inc", "#declare FromScene = 1;\n");
    dir.Write("lib/extra.inc", "#declare FromLib = 2;\n");
    dir.Write("lib/local.inc", "#declare FromScene = 99;\n");  // the scene's folder comes first
    const std::string main = dir.Write("scene/main.pov", R"(
#include "local.inc"
#include "extra.inc"
#debug concat(str(FromScene,0,0), " ", str(FromLib,0,0), "\n")
sphere { 0, 1 }
)");
    std::string out;
    PovImportOptions opt;
    opt.debugOut = [&out](const std::string &s) { out += s; };
    EXPECT_THROW(LoadPovScene(main, opt), SceneError);  // extra.inc needs -L
    out.clear();
    opt.includePaths = {(dir.path / "lib").string()};
    LoadPovScene(main, opt);
    EXPECT_EQ(out, "1 2\n");
}

TEST(PovSdl, IncludeNotFoundListsFolders) {
    TempDir dir("incnf");
    const std::string main = dir.Write("main.pov", "\n  #include \"nowhere.inc\"\n");
    PovImportOptions opt;
    opt.includePaths = {(dir.path / "mylib").string()};
    try {
        LoadPovScene(main, opt);
        FAIL() << "expected an error";
    } catch (const SceneError &e) {
        const std::string w = e.what();
        EXPECT_HAS(w, main + ":2:3: error:");
        EXPECT_HAS(w, "nowhere.inc");
        EXPECT_HAS(w, dir.path.string());
        EXPECT_HAS(w, (dir.path / "mylib").string());
    }
}

TEST(PovSdl, IncludeCycleIsAnErrorWithTheChain) {
    TempDir dir("cycle");
    dir.Write("a.inc", "#include \"b.inc\"\n");
    dir.Write("b.inc", "#declare X = 1;\n#include \"a.inc\"\n");
    const std::string main = dir.Write("main.pov", "#include \"a.inc\"\n");
    PovImportOptions opt;
    opt.maxIncludeDepth = 16;
    try {
        LoadPovScene(main, opt);
        FAIL() << "expected an error";
    } catch (const SceneError &e) {
        const std::string w = e.what();
        EXPECT_HAS(w, "error:");
        EXPECT_HAS(w, "included from");
        EXPECT_HAS(w, "a.inc");
        EXPECT_HAS(w, "b.inc");
        EXPECT_HAS(w, main + ":1:");
    }
}

TEST(PovSdl, FileIoIsRefusedWithLocation) {
    const std::string e = ErrorOf("#declare A = 1;\n #fopen F \"out.txt\" write\n");
    EXPECT_HAS(e, "test.pov:2:2: error:");
    EXPECT_HAS(e, "#fopen");
    const std::string w = ErrorOf("#write (F, \"x\")\n");
    EXPECT_HAS(w, "test.pov:1:1: error:");
    EXPECT_HAS(w, "#write");
}

// ---- limits ----------------------------------------------------------------------------------

TEST(PovSdl, RunawayWhileStopsAtTheWhile) {
    PovImportOptions opt;
    opt.maxLoopIterations = 1000;
    const std::string e =
        ErrorOf("#declare A = 1;\n   #while (1)\n #declare A = A + 1;\n#end\n", opt);
    EXPECT_HAS(e, "test.pov:2:4: error:");
    EXPECT_HAS(e, "1000");
}

TEST(PovSdl, RunawayForAndRecursionStop) {
    PovImportOptions opt;
    opt.maxLoopIterations = 500;
    EXPECT_HAS(ErrorOf("#for (I, 0, 1e9) #end\n", opt), "test.pov:1:1: error:");
    opt.maxMacroDepth = 50;
    const std::string e = ErrorOf("#macro R(N) R(N+1) #end\n#declare Z = R(0);\n", opt);
    EXPECT_HAS(e, "error:");
    EXPECT_HAS(e, "50");
    EXPECT_HAS(e, "in macro R called at");
}

TEST(PovSdl, MaxTokens) {
    PovImportOptions opt;
    opt.maxTokens = 200;
    const std::string e =
        ErrorOf("#declare I = 0;\n#while (I < 1000) #declare I = I + 1; #end\n", opt);
    EXPECT_HAS(e, "error:");
    EXPECT_HAS(e, "200");
    opt.maxTokens = 100000;
    EXPECT_NO_THROW(Import(
        "#declare I = 0;\n#while (I < 1000) #declare I = I + 1; #end\nsphere { 0, 1 }\n", opt));
}

// A directive met inside another's arguments runs inside it: an #end in a #debug's concat() loops
// back into the #debug, one recursion level deeper per turn of the #while. It overflowed the
// stack (fuzz_scene_pov, 2026-12-24); it now counts against the nesting limit and is a located
// error. (tests/fuzz/regressions/fuzz_scene_pov/end-inside-debug-arguments)
TEST(PovSdl, DirectivesInsideDirectiveArgumentsAreNesting) {
    PovImportOptions opt;
    opt.maxNesting = 100;
    const std::string e = ErrorOf(
        "#declare I = 0;\n#while (I < 10)\n  #debug concat(\" \", #end \"x\")\n"
        "  #declare I = I + 1;\n#end\n",
        opt);
    EXPECT_HAS(e, "test.pov:");
    EXPECT_HAS(e, "nested deeper than 100 levels");
    EXPECT_HAS(e, "directives");
}

// ---- expressions -----------------------------------------------------------------------------

TEST(PovSdl, ExpressionsMatchPovray) {
    // Each expected line was printed by POV-Ray 3.7.0.10 for the same #debug line (+K0.25,
    // +W8 +H8 there; image_width/height and clock here come from the options).
    struct Case {
        const char *expr, *expected;
    };
    const Case cases[] = {
        {"str(2+3*4,0,3)", "14.000"},
        {"str(-2*3,0,3)", "-6.000"},
        {"str(-(2+3),0,3)", "-5.000"},
        {"str(7/2,0,3)", "3.500"},
        {"str(2*3-4/2+1,0,3)", "5.000"},
        {"str(-2*-3,0,3)", "6.000"},
        {"vstr(3,<1,2,3>*2,\",\",0,3)", "2.000,4.000,6.000"},
        {"vstr(3,1+<1,2,3>,\",\",0,3)", "2.000,3.000,4.000"},
        {"vstr(3,x*2,\",\",0,3)", "2.000,0.000,0.000"},
        {"str(vlength(<3,4,12>),0,6)", "13.000000"},
        {"vstr(3,vnormalize(<1,2,2>),\",\",0,6)", "0.333333,0.666667,0.666667"},
        {"vstr(3,vcross(<1,2,3>,<4,5,6>),\",\",0,6)", "-3.000000,6.000000,-3.000000"},
        {"str(vdot(<1,2,3>,<4,5,6>),0,6)", "32.000000"},
        {"vstr(3,vrotate(<1,2,3>,<30,45,60>),\",\",0,6)", "1.424704,2.931761,1.837117"},
        {"vstr(3,vaxis_rotate(<1,2,3>,<1,1,0>,37),\",\",0,6)", "2.377325,0.622675,2.821454"},
        {"concat(str(mod(7.5,2),0,6),\" \",str(mod(-7.5,2),0,6))", "1.500000 -1.500000"},
        {"concat(str(int(-2.5),0,1),\" \",str(floor(-2.5),0,1),\" \",str(ceil(-2.5),0,1),\" \","
         "str(int(2.7),0,1))",
         "-2.0 -3.0 -2.0 2.0"},
        {"concat(str(min(5,3,8,-1,4),0,1),\" \",str(max(5,3,8,-1,4),0,1))", "-1.0 8.0"},
        {"concat(str(select(-1,1,2,3),0,1),\" \",str(select(0,1,2,3),0,1),\" \","
         "str(select(1,1,2,3),0,1),\" \",str(select(-1,1,2),0,1),\" \",str(select(0,1,2),0,1))",
         "1.0 2.0 3.0 1.0 2.0"},
        {"concat(str(pow(2,10),0,1),\" \",str(pow(9,0.5),0,3))", "1024.0 3.000"},
        {"concat(str(radians(180),0,6),\" \",str(degrees(pi/2),0,6))", "3.141593 90.000000"},
        {"str(atan2(1,-1),0,6)", "2.356194"},
        {"concat(str(1.23456,0,-1),\"|\",str(-7,5,2),\"|\",str(3,-4,1),\"|\",str(12.5,8,2),\"|\","
         "str(0.000123,0,-1))",
         "1.234560|-7.00|03.0|   12.50|0.000123"},
        {"concat(chr(65),chr(98),\"|\",substr(\"Hello World\",7,5),\"|\",str(strlen(\"abcdef\"),0,"
         "0),\"|\",strupr(\"aBc\"),\"|\",strlwr(\"XyZ\"))",
         "Ab|World|6|ABC|xyz"},
        {"concat(vstr(2,<1.5,2.25>,\"; \",0,2),\"|\",vstr(5,<1,2,3,4,5>,\",\",2,1))",
         "1.50; 2.25|1.0,2.0,3.0,4.0,5.0"},
        {"concat(str(image_width,0,0),\" \",str(image_height,0,0),\" \",str(clock,0,3))",
         "8 8 0.250"},
        {"concat(str(true,0,0),str(false,0,0),str(on,0,0),str(off,0,0),str(yes,0,0),str(no,0,0)"
         ")",
         "101010"},
        {"concat(str(sqrt(2),0,-1),\" \",str(abs(-3),0,0),\" \",str(exp(1),0,6),\" \","
         "str(log(100),0,6),\" \",str(ln(10),0,6))",
         "1.414214 3 2.718282 2.000000 2.302585"},
        {"concat(str(div(7,2),0,1),\" \",str(div(-7,2),0,1))", "3.0 -3.0"},
        // Signed zeros: int and div go through an integer (no sign), the others keep it.
        {"concat(str(ceil(-0.5),0,0),\" \",str(-0,0,0),\" \",str(0*-1,0,0),\" "
         "\",str(div(-1,2),0,0),"
         "\" \",str(int(-0.5),0,0),\" \",str(mod(-4,2),0,0),\" \",str(-0.0001,0,2))",
         "-0 -0 -0 0 0 -0 -0.00"},
    };
    PovImportOptions opt;
    opt.width = 8;
    opt.height = 8;
    opt.clock = 0.25;
    for (const Case &c : cases) {
        std::string out;
        try {
            out = Debug(std::string("#declare V = <4,5,6>;\n#debug ") + c.expr + "\n", opt);
        } catch (const SceneError &e) {
            out = std::string("SceneError: ") + e.what();
        }
        EXPECT_EQ(out, c.expected) << "for " << c.expr;
    }
}

TEST(PovSdl, MembersDefinedAndLogic) {
    // POV-Ray 3.7.0.10: "4.000 5.000 6.000", "0.100 0.200 0.300", "1 0", "and-yes", "or-yes".
    const std::string out = Debug(R"(
#declare V = <4,5,6>;
#debug concat(str(V.x,0,3)," ",str(V.y,0,3)," ",str(V.z,0,3), "\n")
#declare C = rgb <0.1,0.2,0.3>;
#debug concat(str(C.red,0,3)," ",str(C.green,0,3)," ",str(C.blue,0,3), "\n")
#debug concat(str(defined(V),0,0)," ",str(defined(Nope),0,0), "\n")
#declare A = 2; #declare B = 1;
#if ((A > 1) & (B < 2)) #debug "and-yes\n" #else #debug "and-no\n" #end
#if ((A < 1) | (B < 2)) #debug "or-yes\n" #else #debug "or-no\n" #end
#if ((A < 1) & (B < 2)) #debug "and2-yes\n" #else #debug "and2-no\n" #end
#if (!(A = 2)) #debug "not-yes\n" #else #debug "not-no\n" #end
)");
    EXPECT_EQ(out, "4.000 5.000 6.000\n0.100 0.200 0.300\n1 0\nand-yes\nor-yes\nand2-no\nnot-no\n");
}

TEST(PovSdl, RandSeedSequence) {
    // POV-Ray 3.7.0.10: seed(42) gives 0.723582911 0.329979260 0.755761670; seed(0) gives
    // 0.000002874 0.466563685.
    const std::string out = Debug(R"(
#declare R = seed(42);
#debug concat(str(rand(R),0,9)," ",str(rand(R),0,9)," ",str(rand(R),0,9), "\n")
#declare R2 = seed(0);
#debug concat(str(rand(R2),0,9)," ",str(rand(R2),0,9), "\n")
)");
    EXPECT_EQ(out, "0.723582911 0.329979260 0.755761670\n0.000002874 0.466563685\n");
}

TEST(PovSdl, ExpressionValuesReachTheScene) {
    PovImportResult r = Import(R"(
#declare R = 2+3*4;
sphere { <1,2,3>*2, R/7 scale 2 }
sphere { 1+<1,2,3>, -2*-0.25 }
)");
    ASSERT_EQ(r.scene.objects.size(), 2u);
    const auto &a = povtest::ShapeAs<SphereDesc>(r.scene.objects[0]);
    EXPECT_EQ(a.center.x, 2);
    EXPECT_EQ(a.center.z, 6);
    EXPECT_DOUBLE_EQ(a.radius, 2);
    ASSERT_EQ(r.scene.objects[0].transform.ops.size(), 1u);
    EXPECT_EQ(r.scene.objects[0].transform.ops[0].kind, TransformOp::Kind::Scale);
    EXPECT_EQ(r.scene.objects[0].transform.ops[0].v.y, 2);  // `scale 2` is <2,2,2>
    EXPECT_EQ(r.scene.objects[0].transform.ops[0].v.z, 2);
    const auto &b = povtest::ShapeAs<SphereDesc>(r.scene.objects[1]);
    EXPECT_EQ(b.center.x, 2);
    EXPECT_EQ(b.center.z, 4);
    EXPECT_DOUBLE_EQ(b.radius, 0.5);
}

}  // namespace
}  // namespace zs
