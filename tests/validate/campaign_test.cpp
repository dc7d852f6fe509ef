// Campaign files (validate/campaign.h): expansion, located errors, one result per task, resuming,
// the summary; and the Slurm script writer's pieces (system/slurm.h). The real cluster runs in
// tests/slurm/campaign_cluster_test.py.
#include "validate/campaign.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "system/slurm.h"
#include "tests/cli/run_zeroset.h"
#include "tests/povray_available.h"
#include "tests/test_output.h"

namespace zs {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(ZEROSET_SOURCE_DIR) + "/scenes";

fs::path WriteFile(const fs::path &path, const std::string &text) {
    std::ofstream(path) << text;
    return path;
}

std::string ReadFile(const fs::path &path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The error LoadCampaign throws for `text`, "" if none.
std::string CampaignError(const std::string &text) {
    fs::path dir = TestOutputDir("campaign-errors");
    fs::path f = WriteFile(dir / "c.yaml", text);
    try {
        LoadCampaign(f.string());
    } catch (const SceneError &e) {
        return e.what();
    }
    return "";
}

TEST(Campaign, ExpandsTheCrossProductInFileOrder) {
    fs::path dir = FreshTestOutputDir("campaign", "expand");
    fs::path f = WriteFile(dir / "c.yaml",
                           "campaign: ex\n"
                           "tasks:\n"
                           "  - kind: render\n"
                           "    scenes: [" +
                               kScenes + "/tori.yaml, '" + kScenes +
                               "/quadr*.yaml']\n"
                               "    sizes: [8x6, 10x4]\n"
                               "    solvers: [auto, sturm]\n"
                               "    frames: 2..3\n"
                               "  - kind: compare\n"
                               "    scenes: " +
                               kScenes + "/kummer.yaml\n");
    Campaign c = LoadCampaign(f.string());
    EXPECT_EQ(c.name, "ex");
    EXPECT_EQ(c.output, (dir / "c.out").string());
    ASSERT_EQ(c.tasks.size(), 2u * 2 * 2 * 2 + 1);
    EXPECT_EQ(c.tasks[0].id, "render-tori-8x6-auto-f0002");
    EXPECT_EQ(c.tasks[1].id, "render-tori-8x6-auto-f0003");
    EXPECT_EQ(c.tasks[2].id, "render-tori-8x6-sturm-f0002");
    EXPECT_EQ(c.tasks[4].id, "render-tori-10x4-auto-f0002");
    EXPECT_EQ(c.tasks[8].id, "render-quadrics-8x6-auto-f0002");
    EXPECT_EQ(c.tasks[16].id, "compare-kummer-scene-size-default");
    for (size_t i = 0; i < c.tasks.size(); ++i) EXPECT_EQ(c.tasks[i].index, int(i));
    EXPECT_EQ(c.tasks[16].frame, -1);
    EXPECT_EQ(c.tasks[3].firstFrame, 2);
    EXPECT_EQ(c.tasks[3].lastFrame, 3);
}

TEST(Campaign, SameStemInTwoFoldersGetsDistinctIds) {
    fs::path dir = FreshTestOutputDir("campaign", "ids");
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    fs::copy_file(kScenes + "/tori.yaml", dir / "a" / "s.yaml");
    fs::copy_file(kScenes + "/tori.yaml", dir / "b" / "s.yaml");
    fs::path f = WriteFile(dir / "c.yaml", "tasks:\n  - kind: render\n    scenes: ['*/s.yaml']\n");
    Campaign c = LoadCampaign(f.string());
    ASSERT_EQ(c.tasks.size(), 2u);
    EXPECT_EQ(c.tasks[0].sceneName, "a/s.yaml");
    EXPECT_EQ(c.tasks[1].sceneName, "b/s.yaml");
    EXPECT_NE(c.tasks[0].id, c.tasks[1].id);
    EXPECT_EQ(c.name, "c");
}

TEST(Campaign, MalformedFilesAreLocatedErrors) {
    struct Case {
        std::string text, expected;
    } cases[] = {
        {"", "the campaign is empty"},
        {",", "c.yaml:1:1: error: unexpected ','"},
        {"tasks: []\n", "c.yaml:1:8: error: expected a list of 'tasks'"},
        {"task:\n  - kind: render\n", "c.yaml:1:1: error: unknown key 'task' in the campaign"},
        {"tasks:\n  - kind: draw\n    scenes: x\n", "c.yaml:2:11: error: unknown kind 'draw'"},
        {"tasks:\n  - kind: render\n", "c.yaml:2:5: error: a task group needs 'scenes'"},
        {"tasks:\n  - kind: render\n    scenes: nothere.yaml\n",
         "c.yaml:3:13: error: scene 'nothere.yaml' not found"},
        {"tasks:\n  - kind: render\n    scenes: 'none*.yaml'\n",
         "c.yaml:3:13: error: the glob 'none*.yaml' matches no file"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    sizes: [10by4]\n",
         "c.yaml:4:13: error: expected a size WxH"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    solvers: [fast]\n",
         "c.yaml:4:15: error: unknown solver 'fast'"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    frames: 3..1\n",
         "c.yaml:4:13: error: expected frames A..B"},
        {"tasks:\n  - kind: bench\n    scenes: " + kScenes + "/tori.yaml\n    solvers: [auto]\n",
         "c.yaml:4:14: error: 'solvers' does not apply to a bench task"},
        {"tasks:\n  - kind: compare\n    scenes: " + kScenes + "/tori.yaml\n    aa: 2\n",
         "c.yaml:4:9: error: 'aa' does not apply to a compare task"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    threads: -1\n",
         "c.yaml:4:14: error: 'threads' must be in 0..1024, got -1"},
        {"thresholds: {mask: 1}\ntasks:\n  - kind: render\n    scenes: x\n",
         "c.yaml:1:14: error: unknown key 'mask' in 'thresholds'"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    frames: 0..200000\n",
         "c.yaml:4:13: error: expected frames A..B"},
        {"tasks:\n  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    sizes: [" +
             [] {
                 std::string s;
                 for (int i = 1; i <= 400; ++i) s += (i > 1 ? "," : "") + std::to_string(i) + "x1";
                 return s;
             }() +
             "]\n    frames: 0..299\n",
         "c.yaml:2:5: error: the campaign expands to more than 100000 tasks"},
    };
    for (const Case &c : cases) {
        const std::string err = CampaignError(c.text);
        EXPECT_NE(err.find(c.expected), std::string::npos) << c.text << "\n-> " << err;
    }
}

TEST(Campaign, RenderTasksWriteOneResultEachAndResume) {
    fs::path dir = FreshTestOutputDir("campaign", "resume");
    fs::path f = WriteFile(dir / "c.yaml",
                           "tasks:\n"
                           "  - kind: render\n"
                           "    scenes: " +
                               kScenes +
                               "/metaballs_animation.yaml\n"
                               "    sizes: [24x18]\n"
                               "    frames: 0..2\n");
    Campaign c = LoadCampaign(f.string());
    ASSERT_EQ(c.tasks.size(), 3u);
    EXPECT_EQ(PendingTasks(c).size(), 3u);
    TaskResult r = RunCampaignTask(c, 1, true);
    EXPECT_EQ(r.status, "pass") << r.message;
    EXPECT_TRUE(fs::exists(TaskResultPath(c, c.tasks[1])));
    EXPECT_TRUE(fs::exists(fs::path(c.output) / r.image));
    EXPECT_EQ(PendingTasks(c), (std::vector<int>{0, 2}));
    TaskResult back = ReadTaskResult(c, c.tasks[1]);
    EXPECT_TRUE(back.present);
    EXPECT_EQ(back.status, "pass");
    EXPECT_EQ(back.image, r.image);
    EXPECT_FALSE(back.node.empty());

    // The summary before the others ran lists them as missing.
    CampaignSummary s = WriteCampaignSummary(c);
    EXPECT_EQ(s.total, 3);
    EXPECT_EQ(s.passed, 1);
    EXPECT_EQ(s.missing, 2);
    std::string csv = ReadFile(s.csvPath);
    EXPECT_NE(csv.find("0,render-metaballs_animation-24x18-default-f0000,render,"),
              std::string::npos);
    EXPECT_NE(csv.find(",missing,"), std::string::npos);

    // The rest, locally: the task that has a result is not run again.
    const auto written = fs::last_write_time(TaskResultPath(c, c.tasks[1]));
    EXPECT_EQ(RunCampaignLocally(c, false, true), 0);
    EXPECT_EQ(fs::last_write_time(TaskResultPath(c, c.tasks[1])), written);
    EXPECT_TRUE(PendingTasks(c).empty());
    s = WriteCampaignSummary(c);
    EXPECT_EQ(s.passed, 3);
    // Frames of an animation differ.
    EXPECT_NE(ReadFile(fs::path(TaskFolder(c, c.tasks[0])) / "zeroset.png"),
              ReadFile(fs::path(TaskFolder(c, c.tasks[2])) / "zeroset.png"));
    std::string html = ReadFile(s.htmlPath);
    for (const CampaignTask &t : c.tasks) EXPECT_NE(html.find(t.id), std::string::npos);
}

TEST(Campaign, AnErrorIsAResultAndRerunFailedRunsItAgain) {
    fs::path dir = FreshTestOutputDir("campaign", "error");
    fs::path scene = WriteFile(dir / "s.yaml", ReadFile(kScenes + "/tori.yaml"));
    fs::path f = WriteFile(dir / "c.yaml",
                           "tasks:\n  - kind: render\n    scenes: s.yaml\n    sizes: [16x12]\n");
    Campaign c = LoadCampaign(f.string());
    WriteFile(scene, "zeroset: 1\nobjects: [{sphere: {radius: -1}}]\n");  // broken after loading
    TaskResult r = RunCampaignTask(c, 0, true);
    EXPECT_EQ(r.status, "error");
    EXPECT_NE(r.message.find("s.yaml:"), std::string::npos) << r.message;
    EXPECT_TRUE(PendingTasks(c).empty());
    EXPECT_EQ(PendingTasks(c, true), (std::vector<int>{0}));
    EXPECT_EQ(RunCampaignLocally(c, false, true), 1);
    WriteFile(scene, ReadFile(kScenes + "/tori.yaml"));
    EXPECT_EQ(RunCampaignLocally(c, true, true), 0);
    EXPECT_EQ(ReadTaskResult(c, c.tasks[0]).status, "pass");
}

TEST(Campaign, CompareTaskRecordsTheChecksAndTimes) {
    if (!testing_util::HavePovray()) GTEST_SKIP() << "povray is not installed";
    fs::path dir = FreshTestOutputDir("campaign", "compare");
    // Thresholds so strict that the normals fail: the report must show the disputed pixels.
    fs::path f = WriteFile(dir / "c.yaml",
                           "thresholds: {normal_tolerance: 0}\n"
                           "tasks:\n  - kind: compare\n    scenes: " +
                               kScenes + "/tori.yaml\n    sizes: [48x36]\n");
    Campaign c = LoadCampaign(f.string());
    TaskResult r = RunCampaignTask(c, 0, true);
    ASSERT_EQ(r.status, "fail") << r.message;
    EXPECT_GT(r.zerosetSeconds, 0);
    EXPECT_GT(r.povraySeconds, 0);
    ASSERT_EQ(r.checks.size(), 4u);
    TaskResult back = ReadTaskResult(c, c.tasks[0]);
    ASSERT_EQ(back.checks.size(), 4u);
    const ImageCheck &normal = back.checks[3];
    EXPECT_EQ(normal.name, "normal");
    EXPECT_FALSE(normal.pass);
    ASSERT_FALSE(normal.disputed.empty());
    EXPECT_LE(normal.disputed.size(), size_t(kMaxDisputed));
    EXPECT_EQ(normal.disputed.size(), r.checks[3].disputed.size());
    EXPECT_EQ(normal.disputed[0].x, r.checks[3].disputed[0].x);
    EXPECT_DOUBLE_EQ(normal.disputed[0].referenceDepth, r.checks[3].disputed[0].referenceDepth);
    EXPECT_TRUE(fs::exists(fs::path(c.output) / back.report));
    CampaignSummary s = WriteCampaignSummary(c);
    EXPECT_EQ(s.failed, 1);
    std::string html = ReadFile(s.htmlPath);
    EXPECT_NE(html.find("Failing compares"), std::string::npos);
    EXPECT_NE(html.find("<circle"), std::string::npos);
    EXPECT_NE(html.find(normal.disputed[0].verdict), std::string::npos);
}

TEST(Campaign, PovRaySampleScenesAreComparedFromTheOriginal) {
    const std::string sample = "/usr/share/doc/povray/examples/radiosity/rad_def_test_16.pov";
    if (!testing_util::HavePovray() || !fs::exists(sample))
        GTEST_SKIP() << "povray or its sample scenes are not installed";
    fs::path dir = FreshTestOutputDir("campaign", "pov");
    fs::path f = WriteFile(dir / "c.yaml", "tasks:\n  - kind: compare\n    scenes: ['" + sample +
                                               "']\n    sizes: [48x36]\n");
    Campaign c = LoadCampaign(f.string());
    ASSERT_EQ(c.tasks.size(), 1u);
    EXPECT_EQ(c.tasks[0].id, "compare-rad_def_test_16-48x36-default");
    TaskResult r = RunCampaignTask(c, 0, true);
    // rad_def_test_16.pov is lit by radiosity, which the import leaves out: the beauty image is
    // not counted, and the task says so.
    EXPECT_EQ(r.status, "geometry-only") << r.message;
    // A .pov is also rendered by POV-Ray from the original: the round-trip check is there.
    ASSERT_EQ(r.checks.size(), 5u);
    EXPECT_EQ(r.checks[4].name, "roundtrip");
}

TEST(Campaign, AnArrayTaskRefusesAnEditedCampaign) {
    fs::path dir = FreshTestOutputDir("campaign", "fingerprint");
    const std::string group =
        "  - kind: render\n    scenes: " + kScenes + "/tori.yaml\n    sizes: [8x6]\n";
    fs::path f = WriteFile(dir / "c.yaml", "tasks:\n" + group);
    const std::string before = CampaignFingerprint(LoadCampaign(f.string()));
    EXPECT_EQ(before, CampaignFingerprint(LoadCampaign(f.string())));
    WriteFile(f, "tasks:\n" + group + "    solvers: [sturm]\n");
    const std::string after = CampaignFingerprint(LoadCampaign(f.string()));
    EXPECT_NE(before, after);
    test::RunResult r =
        test::RunZeroset("campaign " + f.string() + " --task 0 --fingerprint " + before);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("expands to other tasks than when it was submitted"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "c.out" / "results"));
    r = test::RunZeroset("campaign " + f.string() + " --task 0 -q --fingerprint " + after);
    EXPECT_EQ(r.status, 0) << r.output;
}

TEST(Slurm, ArraySpecCompressesRuns) {
    EXPECT_EQ(SlurmArraySpec({0, 1, 2, 3}, 0), "0-3");
    EXPECT_EQ(SlurmArraySpec({0, 2, 3, 4, 7, 9, 10}, 2), "0,2-4,7,9-10%2");
    EXPECT_EQ(SlurmArraySpec({5}, 1), "5%1");
}

TEST(Slurm, ShellQuote) {
    EXPECT_EQ(ShellQuote("/a/b.yaml"), "/a/b.yaml");
    EXPECT_EQ(ShellQuote("a b"), "'a b'");
    EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
    EXPECT_EQ(ShellQuote(""), "''");
    EXPECT_EQ(ShellQuote("$HOME"), "'$HOME'");
}

TEST(Slurm, DryRunWritesTheScriptsAndSubmitsNothing) {
    fs::path dir = FreshTestOutputDir("campaign", "dry-run");
    fs::path f = WriteFile(dir / "c.yaml",
                           "campaign: dry\ntasks:\n  - kind: render\n    scenes: " + kScenes +
                               "/tori.yaml\n    sizes: [8x6, 9x6, 10x6]\n");
    // PATH without sbatch: a dry run never calls it.
    test::RunResult r = test::RunZeroset("campaign " + f.string() +
                                         " --slurm --dry-run --max-parallel 2 --partition debug "
                                         "--time 5:00 --sbatch-arg=--qos=low");
    ASSERT_EQ(r.status, 0) << r.output;
    const fs::path slurm = dir / "c.out" / "slurm";
    const std::string array = ReadFile(slurm / "array.sbatch");
    EXPECT_NE(array.find("#SBATCH --partition=debug"), std::string::npos) << array;
    EXPECT_NE(array.find("#SBATCH --time=5:00"), std::string::npos);
    EXPECT_NE(array.find("--task \"$TASK\" --fingerprint 3-"), std::string::npos);
    EXPECT_NE(array.find("does not exist on node"), std::string::npos);
    // The scene of the three tasks is checked once.
    const std::string scene = kScenes + "/tori.yaml";
    EXPECT_EQ(array.find(scene), array.rfind(scene)) << array;
    const std::string submit = ReadFile(slurm / "submit.sh");
    EXPECT_NE(submit.find("--array=0-2%2"), std::string::npos) << submit;
    EXPECT_NE(submit.find("--qos=low"), std::string::npos);
    EXPECT_NE(submit.find("--dependency=afterany:"), std::string::npos);
    EXPECT_NE(ReadFile(slurm / "summary.sbatch").find("--summary"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir / "c.out" / "results"));

    // Slurm options without --slurm are an error, as is --tiles without it.
    r = test::RunZeroset("campaign " + f.string() + " --max-parallel 2");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--max-parallel goes with --slurm"), std::string::npos) << r.output;
    r = test::RunZeroset("render " + kScenes + "/tori.yaml -o " + (dir / "x.png").string() +
                         " --tiles 3");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--tiles goes with --slurm"), std::string::npos) << r.output;
}

TEST(Slurm, RenderDryRunSplitsFramesAndTiles) {
    fs::path dir = FreshTestOutputDir("campaign", "render-dry-run");
    test::RunResult r = test::RunZeroset(
        "render " + kScenes + "/metaballs_animation.yaml -o " + (dir / "a.png").string() +
        " --width 16 --height 12 --frames 3..6 --slurm --dry-run -q");
    ASSERT_EQ(r.status, 0) << r.output;
    std::string array = ReadFile(dir / "a.slurm" / "array.sbatch");
    EXPECT_NE(array.find("--only-frame \"$((3 + TASK))\""), std::string::npos) << array;
    EXPECT_EQ(array.find("--slurm"), std::string::npos);
    EXPECT_EQ(array.find("--dry-run"), std::string::npos);
    EXPECT_NE(ReadFile(dir / "a.slurm" / "submit.sh").find("--array=0-3 "), std::string::npos);
    EXPECT_NE(ReadFile(dir / "a.slurm" / "check.sbatch").find("a.0006.png"), std::string::npos);

    r = test::RunZeroset("render " + kScenes + "/tori.yaml -o " + (dir / "t.png").string() +
                         " --tiles 4 --slurm --dry-run --max-parallel=3");
    ASSERT_EQ(r.status, 0) << r.output;
    array = ReadFile(dir / "t.slurm" / "array.sbatch");
    EXPECT_NE(array.find("--tile \"$TASK\"/4 -o "), std::string::npos) << array;
    EXPECT_EQ(array.find("--max-parallel"), std::string::npos);
    EXPECT_EQ(array.find("--tiles"), std::string::npos);
    const std::string submit = ReadFile(dir / "t.slurm" / "submit.sh");
    EXPECT_NE(submit.find("--dependency=afterok:"), std::string::npos) << submit;
    EXPECT_NE(submit.find("--kill-on-invalid-dep=yes"), std::string::npos);
    EXPECT_NE(ReadFile(dir / "t.slurm" / "stitch.sbatch").find("t.tile3.png"), std::string::npos);

    // --missing-only: the frames whose file exists are not submitted again.
    auto haveFrames = [&](std::initializer_list<int> frames) {
        for (int f : frames) {
            char name[32];
            std::snprintf(name, sizeof name, "a.%04d.png", f);
            WriteFile(dir / name, "x");
        }
    };
    haveFrames({3, 5});
    r = test::RunZeroset(
        "render " + kScenes + "/metaballs_animation.yaml -o " + (dir / "a.png").string() +
        " --width 16 --height 12 --frames 3..6 --slurm --dry-run -q --missing-only");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(ReadFile(dir / "a.slurm" / "submit.sh").find("--array=1,3 "), std::string::npos)
        << ReadFile(dir / "a.slurm" / "submit.sh");
    EXPECT_EQ(ReadFile(dir / "a.slurm" / "array.sbatch").find("--missing-only"), std::string::npos);
    haveFrames({4, 6});
    r = test::RunZeroset("render " + kScenes + "/metaballs_animation.yaml -o " +
                         (dir / "a.png").string() +
                         " --frames 3..6 --slurm --dry-run --missing-only");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("nothing to submit"), std::string::npos) << r.output;
    r = test::RunZeroset("render " + kScenes + "/metaballs_animation.yaml -o " +
                         (dir / "a.png").string() + " --frames 3..6 --missing-only");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--missing-only goes with --slurm"), std::string::npos) << r.output;

    // --only-frame outside the range.
    r = test::RunZeroset("render " + kScenes + "/metaballs_animation.yaml -o " +
                         (dir / "b.png").string() + " --frames 0..2 --only-frame 5 -q");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--only-frame 5 is not in --frames 0..2"), std::string::npos);
}

}  // namespace
}  // namespace zs
