// Provenance (studies/provenance.hpp): SHA-256 against the FIPS 180-4 examples and sha256sum,
// the settings as `--set` lines that rebuild the scene, the CSV comment lines, which the trace
// reader skips, and the caption.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "rfem/scene.hpp"
#include "rfem/studies/provenance.hpp"
#include "rfem/studies/sha256.hpp"
#include "rfem/studies/trace_csv.hpp"
#include "test_support.hpp"

namespace {

using namespace rfem::studies;

TEST(Sha256, KnownDigests) {
    // FIPS 180-4 / NIST examples: empty, one block, two blocks (448 bits), a million 'a'
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    // 55, 56 and 64 bytes: the padding's edge cases, against the system's sha256sum
    for (size_t size : {55u, 56u, 63u, 64u, 65u}) {
        const std::string text(size, 'x');
        FILE* pipe = ::popen(("printf '%s' '" + text + "' | sha256sum").c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        char digest[65] = {};
        ASSERT_EQ(std::fread(digest, 1, 64, pipe), 64u);
        ::pclose(pipe);
        EXPECT_EQ(sha256Hex(text), digest) << size;
    }
}

TEST(Provenance, RecordsVersionSceneHashOverridesAndSettings) {
    const std::string path = rfem::test::scenePath("spinup.toml");
    const rfem::Scene scene = rfem::loadScene(path, {"beam.n=12", "solver.dt = 0.01"});
    const Provenance p = provenanceOf(path, {"beam.n=12", "solver.dt = 0.01"}, scene);
    EXPECT_EQ(p.program.rfind("rfem 0.", 0), 0u) << p.program;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(p.sceneSha256, sha256Hex(text.str()));
    EXPECT_EQ(p.overrides, (std::vector<std::string>{"beam.n = 12", "solver.dt = 0.01"}));
    // the settings are `--set` lines: given to the spin-up's file they rebuild the scene that
    // ran (its n and dt among them)
    std::vector<std::string> sets = p.settings;
    EXPECT_EQ(rfem::sceneToToml(rfem::loadScene(path, sets)), rfem::sceneToToml(scene));
    EXPECT_NE(std::find(sets.begin(), sets.end(), "beam.n = 12"), sets.end());
    EXPECT_NE(std::find(sets.begin(), sets.end(), "solver.dt = 0.01"), sets.end());
    EXPECT_NE(std::find(sets.begin(), sets.end(), "base.joints[1].profile.kind = \"spin-up\""), sets.end());

    const std::string comments = csvComments(p);
    std::istringstream lines(comments);
    std::string line;
    std::vector<std::string> all;
    while (std::getline(lines, line)) all.push_back(line);
    ASSERT_EQ(all.size(), 4 + p.settings.size());
    for (const std::string& l : all) EXPECT_EQ(l.rfind("# ", 0), 0u) << l;
    EXPECT_EQ(all[0], "# " + p.program);
    EXPECT_EQ(all[1], "# scene: " + path);
    EXPECT_EQ(all[2], "# scene sha256: " + p.sceneSha256);
    EXPECT_EQ(all[3], "# overrides: beam.n = 12; solver.dt = 0.01");
    EXPECT_EQ(all[4], "# setting: title = \"" + scene.title + "\"");

    const std::string c = caption(p);
    EXPECT_EQ(c, p.program + " | spinup.toml (sha256 " + p.sceneSha256.substr(0, 12) + ") | beam.n = 12, solver.dt = 0.01");
    for (char ch : c) EXPECT_LT(static_cast<unsigned char>(ch), 128u) << c;  // the chart font is ASCII
}

TEST(Provenance, WithoutAFileOrOverrides) {
    const rfem::Scene scene = rfem::loadScene(rfem::test::scenePath("spinup.toml"));
    const Provenance p = provenanceOf("", {}, scene);
    EXPECT_EQ(p.sceneSha256, "");
    const std::string comments = csvComments(p);
    EXPECT_NE(comments.find("# scene: (made in memory, no file)\n"), std::string::npos);
    EXPECT_NE(comments.find("# overrides: none\n"), std::string::npos);
    EXPECT_EQ(provenanceOf("/no/such/file.toml", {}, scene).sceneSha256, "");
    EXPECT_EQ(normalizedOverride(" beam.n=  12 "), "beam.n = 12");
    EXPECT_EQ(normalizedOverride("title=a=b"), "title = a=b");
}

TEST(Provenance, TraceCsvStartsWithItAndReadsBack) {
    rfem::RunResult r;
    for (int k = 0; k < 3; ++k) {
        rfem::Sample s;
        s.t = 0.5 * k;
        s.tip = {1e-3 * k, 2e-3 * k, 3e-3 * k, 4e-3 * k};
        r.samples.push_back(s);
    }
    const rfem::Scene scene = rfem::loadScene(rfem::test::scenePath("spinup.toml"));
    const std::string comments = csvComments(provenanceOf(rfem::test::scenePath("spinup.toml"), {"beam.n=3"}, scene));
    const std::string text = traceCsv(r, comments);
    EXPECT_EQ(text.rfind(comments, 0), 0u);
    EXPECT_EQ(text.substr(comments.size()), traceCsv(r));  // the rest as without it
    const std::vector<rfem::Sample> back = parseTraceCsv(text, "t.csv");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[2].tip.U, 8e-3);
}

}  // namespace
