// The solver linked into a shared object and loaded with dlopen (embed_check.cpp, as a Python
// module will be): it runs, in the loading thread and in one started after, with the result of
// the solver linked here; it exports nothing of the libraries; and its thread-locals use a
// dynamic TLS model. An object marked DF_STATIC_TLS (initial-exec thread-locals) needs room in
// the static TLS block that glibc sizes at start-up, and fails to dlopen once that is used up.
#include <dlfcn.h>
#include <elf.h>
#include <gtest/gtest.h>
#include <link.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

#include "rfem/integrators.hpp"
#include "rfem/model.hpp"
#include "rfem/scene.hpp"
#include "test_support.hpp"

namespace rfem {
namespace {

using RunFunction = int (*)(const char*, double, double*, long*, char*, std::size_t);

constexpr double kEnd = 0.5;

struct Outcome {
    int status = -1;
    double peakU2 = 0.0;
    long samples = 0;
    std::string error;
};

class EmbedCheck : public ::testing::Test {
protected:
    void SetUp() override {
        handle_ = ::dlopen(RFEM_EMBED_MODULE, RTLD_NOW | RTLD_LOCAL);
        ASSERT_NE(handle_, nullptr) << ::dlerror();
        run_ = reinterpret_cast<RunFunction>(::dlsym(handle_, "rfem_embed_check_run"));
        ASSERT_NE(run_, nullptr) << ::dlerror();
    }
    void TearDown() override {
        if (handle_) ::dlclose(handle_);
    }
    Outcome run(const std::string& path) const {
        Outcome o;
        char error[512] = "";
        o.status = run_(path.c_str(), kEnd, &o.peakU2, &o.samples, error, sizeof error);
        o.error = error;
        return o;
    }
    void* handle_ = nullptr;
    RunFunction run_ = nullptr;
};

// The same run with the solver linked into this test
Outcome runHere(const std::string& path) {
    const Scene scene = loadScene(path, {"time.end=0.5"});
    const RunResult r = integrate(Model(scene.model), scene.solver, scene.time);
    Outcome o;
    o.status = r.status == RunStatus::Ok ? 0 : 1;
    for (const Sample& s : r.samples) o.peakU2 = std::max(o.peakU2, std::abs(s.tip.U2));
    o.samples = static_cast<long>(r.samples.size());
    return o;
}

TEST_F(EmbedCheck, IntegratesTheSpinUpAsTheSolverLinkedHereDoes) {
    const Outcome here = runHere(test::scenePath("spinup.toml"));
    ASSERT_EQ(here.status, 0);
    const Outcome there = run(test::scenePath("spinup.toml"));
    ASSERT_EQ(there.status, 0) << there.error;
    EXPECT_EQ(there.samples, here.samples);
    EXPECT_GT(there.samples, 10);
    EXPECT_GT(there.peakU2, 0.0);
    EXPECT_EQ(there.peakU2, here.peakU2);  // the same code on the same data
}

TEST_F(EmbedCheck, RunsInAThreadStartedAfterTheLoad) {
    const Outcome first = run(test::scenePath("spinup.toml"));
    ASSERT_EQ(first.status, 0) << first.error;
    Outcome second;
    std::thread([&] { second = run(test::scenePath("spinup.toml")); }).join();  // scratch pools of its own
    ASSERT_EQ(second.status, 0) << second.error;
    EXPECT_EQ(second.samples, first.samples);
    EXPECT_EQ(second.peakU2, first.peakU2);
}

TEST_F(EmbedCheck, ReportsABadSceneAsAMessage) {
    const Outcome o = run(test::scenePath("no_such_scene.toml"));
    EXPECT_EQ(o.status, 1);
    EXPECT_NE(o.error.find("no_such_scene.toml"), std::string::npos) << o.error;
}

TEST_F(EmbedCheck, ExportsNoneOfTheLibrariesSymbols) {
    // rfem::loadScene(const std::string&, const std::vector<std::string>&): in the module, hidden
    EXPECT_EQ(::dlsym(handle_, "_ZN4rfem9loadSceneERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEERKSt6"
                               "vectorIS5_SaIS5_EE"),
              nullptr);
}

TEST_F(EmbedCheck, ItsThreadLocalsNeedNoStaticTls) {
    link_map* map = nullptr;
    ASSERT_EQ(::dlinfo(handle_, RTLD_DI_LINKMAP, &map), 0) << ::dlerror();
    bool staticTls = false;
    for (const ElfW(Dyn)* d = map->l_ld; d->d_tag != DT_NULL; ++d)
        if (d->d_tag == DT_FLAGS && (d->d_un.d_val & DF_STATIC_TLS)) staticTls = true;
    EXPECT_FALSE(staticTls) << "the module has initial-exec thread-locals (DF_STATIC_TLS)";

    // ... and it has thread-locals (the scratch pools), so that the check says something
    struct Search {
        ElfW(Addr) base;
        bool found, hasTls;
    } search{map->l_addr, false, false};
    ::dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            auto* s = static_cast<Search*>(data);
            if (info->dlpi_addr != s->base) return 0;
            s->found = true;
            for (int i = 0; i < info->dlpi_phnum; ++i)
                if (info->dlpi_phdr[i].p_type == PT_TLS) s->hasTls = true;
            return 1;
        },
        &search);
    ASSERT_TRUE(search.found);
    EXPECT_TRUE(search.hasTls);
}

}  // namespace
}  // namespace rfem
