#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "froude/core/io/run_context.hpp"

using namespace froude;

namespace {

struct Argv {
    std::vector<std::string> items;
    std::vector<char*> ptrs;
    explicit Argv(std::vector<std::string> a) : items(std::move(a)) {
        for (auto& s : items) ptrs.push_back(s.data());
    }
    int argc() { return static_cast<int>(ptrs.size()); }
    char** argv() { return ptrs.data(); }
};

std::filesystem::path case_with_typo() {
    const auto dir = std::filesystem::temp_directory_path() / "froude_run_context";
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << "endTime 1;\nendTme 2;\n";
    return dir;
}

}  // namespace

TEST(RunContext, StrictTurnsUnreadKeysIntoAnError) {
    Argv a({"froude-test", "-case", case_with_typo().string(), "--strict"});
    RunContext run = RunContext::from_command_line(a.argc(), a.argv(), "test", "a test tool");
    ASSERT_FALSE(run.help_requested());
    run.case_dir().dict("system/controlDict").get<double>("endTime");
    try {
        run.check_inputs();
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("-strict: keys that were never read"), std::string::npos) << m;
        EXPECT_NE(m.find("system/controlDict:2: key 'endTme' was never read; did you mean 'endTime'?"), std::string::npos) << m;
    }
}

TEST(RunContext, WithoutStrictUnreadKeysAreWarnings) {
    Argv a({"froude-test", "-case", case_with_typo().string()});
    RunContext run = RunContext::from_command_line(a.argc(), a.argv(), "test", "a test tool");
    run.case_dir().dict("system/controlDict").get<double>("endTime");
    EXPECT_NO_THROW(run.check_inputs());
}

TEST(RunContext, ToolOptionsAndHelp) {
    Argv a({"froude-test", "-help"});
    testing::internal::CaptureStdout();
    RunContext run = RunContext::from_command_line(a.argc(), a.argv(), "test", "a test tool",
                                                   [](CommandLine& cl) { cl.flag("noXdmf", "skip the XDMF file"); });
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_TRUE(run.help_requested());
    EXPECT_NE(out.find("-noXdmf"), std::string::npos);
    EXPECT_NE(out.find("-strict"), std::string::npos);
}

TEST(RunContext, SigtermBecomesAStopRequest) {
    Argv a({"froude-test", "-case", case_with_typo().string()});
    RunContext run = RunContext::from_command_line(a.argc(), a.argv(), "test", "a test tool");
    RunContext::clear_stop_request();
    EXPECT_FALSE(RunContext::stop_requested());
    std::raise(SIGTERM);
    EXPECT_TRUE(RunContext::stop_requested());
    RunContext::clear_stop_request();
}
