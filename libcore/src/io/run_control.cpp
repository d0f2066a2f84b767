#include "froude/core/io/run_control.hpp"

#include "froude/core/io/writer.hpp"

namespace froude {

namespace {
template <class E>
E choose(const Dict& d, std::string_view key, const std::vector<std::pair<std::string, E>>& options, E fallback,
         bool required) {
    std::vector<std::string> names;
    for (const auto& [n, v] : options) names.push_back(n);
    if (!required && !d.contains(key)) return fallback;
    const std::string w = d.get_choice(key, names);
    for (const auto& [n, v] : options)
        if (n == w) return v;
    return fallback;
}
}  // namespace

RunControl RunControl::from_dict(const Dict& d) {
    RunControl c;
    c.start_from = choose<StartFrom>(d, "startFrom",
                                     {{"firstTime", StartFrom::firstTime},
                                      {"startTime", StartFrom::startTime},
                                      {"latestTime", StartFrom::latestTime}},
                                     StartFrom::startTime, false);
    c.start_time = d.get_or<double>("startTime", 0.0);
    c.stop_at = choose<StopAt>(d, "stopAt",
                               {{"endTime", StopAt::endTime},
                                {"writeNow", StopAt::writeNow},
                                {"noWriteNow", StopAt::noWriteNow},
                                {"nextWrite", StopAt::nextWrite}},
                               StopAt::endTime, false);
    c.end_time = d.get<double>("endTime");
    c.delta_t = d.get<double>("deltaT");
    if (c.delta_t <= 0) d.at("deltaT").fail("deltaT must be positive", "a number > 0");
    c.write_control = choose<WriteControl>(d, "writeControl",
                                           {{"timeStep", WriteControl::timeStep},
                                            {"runTime", WriteControl::runTime},
                                            {"adjustableRunTime", WriteControl::adjustableRunTime},
                                            {"adjustable", WriteControl::adjustableRunTime},
                                            {"cpuTime", WriteControl::cpuTime},
                                            {"clockTime", WriteControl::clockTime}},
                                           WriteControl::timeStep, false);
    c.write_interval = d.get<double>("writeInterval");
    if (c.write_interval <= 0) d.at("writeInterval").fail("writeInterval must be positive", "a number > 0");
    c.purge_write = d.get_or<label>("purgeWrite", 0);
    c.write_binary = d.get_choice_or("writeFormat", {"ascii", "binary"}, "ascii") == "binary";
    c.write_precision = d.get_or<label>("writePrecision", 6);
    if (const Entry* e = d.find("writeCompression")) {
        // OpenFOAM accepts a switch or "compressed"/"uncompressed".
        const std::string w = e->get<std::string>();
        c.write_compression = w == "on" || w == "true" || w == "yes" || w == "compressed";
        if (!c.write_compression && w != "off" && w != "false" && w != "no" && w != "uncompressed")
            e->fail("unknown writeCompression '" + w + "'", {}, {"on", "off", "compressed", "uncompressed"});
    }
    c.time_format = choose<TimeFormat>(d, "timeFormat",
                                       {{"general", TimeFormat::general},
                                        {"fixed", TimeFormat::fixed},
                                        {"scientific", TimeFormat::scientific}},
                                       TimeFormat::general, false);
    c.time_precision = d.get_or<label>("timePrecision", 6);
    c.adjust_time_step = d.get_or<bool>("adjustTimeStep", false);
    c.max_co = d.get_or<double>("maxCo", 1.0);
    c.max_delta_t = d.get_or<double>("maxDeltaT", 1e300);
    // Read by OpenFOAM for run-time re-reading; Froude reads dictionaries once.
    if (const Entry* e = d.find("runTimeModifiable")) e->get<bool>();
    if (const Entry* e = d.find("application")) e->get<std::string>();
    // Function objects Froude has (probes, fieldMinMax; yPlus, wallShearStress with a turbulence
    // model; forces, forceCoeffs in the incompressible solver; interfaceHeight in the two-phase solver) are read by the solver (FunctionObjects);
    // every other one asked for is listed once, none is an error.
    if (const Dict* functions = d.sub_or_null("functions")) {
        for (std::size_t i = 0; i < functions->size(); ++i) {
            const Entry& f = functions->entry(i);
            std::string type = "?";
            if (f.is_dict()) {
                if (const Entry* t = f.dict().find("type")) type = write_tokens(t->tokens());
                if (type == "probes" || type == "fieldMinMax" || type == "yPlus" || type == "wallShearStress" || type == "interfaceHeight" ||
                    type == "forces" || type == "forceCoeffs")
                    continue;
                f.dict().mark_all_read();
            }
            f.mark_read();
            c.unsupported_functions.push_back(f.key() + " (" + type + ")");
        }
    }
    if (const Entry* libs = d.find("libs")) libs->mark_read();  // OpenFOAM shared libraries: not loadable here
    return c;
}

std::string RunControl::function_objects_warning() const {
    if (unsupported_functions.empty()) return {};
    std::string s = "warning: function objects not available in Froude yet, ignored:";
    for (const auto& f : unsupported_functions) s += " " + f;
    return s;
}

}  // namespace froude
