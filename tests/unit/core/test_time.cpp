#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "froude/core/io/case.hpp"
#include "froude/core/io/parser.hpp"
#include "froude/core/io/time.hpp"

using namespace froude;

TEST(TimeName, AsOpenFoamNamesDirectories) {
    EXPECT_EQ(time_name(0.5), "0.5");
    EXPECT_EQ(time_name(0.005), "0.005");
    EXPECT_EQ(time_name(1e-05), "1e-05");
    EXPECT_EQ(time_name(0.1 + 0.2), "0.3");
    EXPECT_EQ(time_name(100), "100");
    EXPECT_EQ(time_name(1234567), "1.23457e+06");
    EXPECT_EQ(time_name(-0.0), "0");
    EXPECT_EQ(time_name(0.5, TimeFormat::fixed, 3), "0.500");
    EXPECT_EQ(time_name(0.5, TimeFormat::scientific, 2), "5.00e-01");
}

namespace {
RunControl control(const std::string& text) { return RunControl::from_dict(parse_dictionary(text, "system/controlDict")); }
}  // namespace

TEST(RunControl, ReadsCavityControlDict) {
    const Dict d = read_dictionary(std::filesystem::path(FROUDE_SOURCE_DIR) / "tutorials" / "cavity" / "system" / "controlDict");
    const RunControl c = RunControl::from_dict(d);
    EXPECT_DOUBLE_EQ(c.end_time, 0.5);
    EXPECT_DOUBLE_EQ(c.delta_t, 0.005);
    EXPECT_EQ(c.write_control, WriteControl::timeStep);
    EXPECT_DOUBLE_EQ(c.write_interval, 20);
    std::vector<const Entry*> unread;
    d.collect_unread(unread);
    EXPECT_TRUE(unread.empty()) << unread.front()->key();
}

TEST(RunControl, BadChoiceListsValidOnes) {
    try {
        control("endTime 1; deltaT 0.1; writeInterval 1; writeControl runtime;");
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("unknown writeControl 'runtime'"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'runTime'?"), std::string::npos) << m;
    }
}

TEST(Time, TimeStepWrites) {
    Time t(control("endTime 1; deltaT 0.1; writeControl timeStep; writeInterval 3;"), 0);
    std::vector<long> writes;
    while (t.advance())
        if (t.is_write_time()) writes.push_back(t.index());
    EXPECT_EQ(writes, (std::vector<long>{3, 6, 9, 10}));  // and the last step
}

TEST(Time, AdjustableRunTimeLandsOnWriteTimes) {
    Time t(control("endTime 0.3; deltaT 0.03; writeControl adjustableRunTime; writeInterval 0.1;"), 0);
    std::vector<std::string> written;
    while (t.advance()) {
        if (t.is_write_time()) written.push_back(t.name());
        t.set_delta_t(0.03);
    }
    EXPECT_EQ(written, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
}

TEST(Case, UnreadKeysReportedWithFileLineAndSuggestion) {
    const auto dir = std::filesystem::temp_directory_path() / "froude_case_unread";
    std::filesystem::create_directories(dir / "system");
    std::ofstream(dir / "system" / "controlDict") << "FoamFile { format ascii; class dictionary; }\nendTime 1;\ndeltaT 0.1;\n"
                                                     "writeInterval 1;\nwriteIntervall 2;\n";
    Case c(dir);
    RunControl::from_dict(c.dict("system/controlDict"));
    const std::string r = c.unread_report();
    EXPECT_EQ(r, "warning: system/controlDict:5: key 'writeIntervall' was never read; did you mean 'writeInterval'?\n");
}

TEST(Case, ListsTimeDirectoriesInOrder) {
    const auto dir = std::filesystem::temp_directory_path() / "froude_case_times";
    std::filesystem::remove_all(dir);
    for (const char* t : {"0", "0.5", "1e-05", "10", "constant", "0.orig"}) std::filesystem::create_directories(dir / t);
    Case c(dir);
    std::vector<std::string> names;
    for (const auto& [v, n] : c.times()) names.push_back(n);
    EXPECT_EQ(names, (std::vector<std::string>{"0", "1e-05", "0.5", "10"}));
    EXPECT_EQ(c.latest_time(), "10");
}

TEST(RunControl, UnsupportedFunctionObjectsAreOneWarning) {
    const RunControl c = control(R"D(
endTime 1; deltaT 0.1; writeInterval 1;
libs ("libmyBCs.so");
functions
{
    #includeFunc residuals(p, U)
    lines { type streamLine; libs ("libfieldFunctionObjects.so"); fields (U); }
}
)D");
    EXPECT_EQ(c.function_objects_warning(),
              "warning: function objects not available in Froude yet, ignored: residuals (residuals) lines (streamLine)");
}

TEST(Time, PrecisionGrowsWhenNamesWouldCollide) {
    Time t(control("startTime 0.1; endTime 0.2; deltaT 1e-7; writeControl timeStep; writeInterval 1;"), 0.1);
    EXPECT_EQ(t.name(), "0.1");
    ASSERT_TRUE(t.advance());
    EXPECT_EQ(t.time_precision(), 7);
    EXPECT_EQ(t.name(), "0.1000001");
}
