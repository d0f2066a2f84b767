// froude help: what Froude provides, from the registries themselves.
//   froude help                 the topics
//   froude help bc              boundary conditions, with their summaries
//   froude help bc fixedValue   one condition's parameters
//   froude help function1       the functions of time
#include <iostream>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/core/field/function1.hpp"
#include "froude/core/util/error.hpp"

int main(int argc, char** argv) {
    const std::string topic = argc > 1 ? argv[1] : "";
    if (topic.empty() || topic == "-help" || topic == "--help") {
        std::cout << "Usage: froude help <topic> [name]\n\nTopics:\n"
                     "  bc          boundary conditions (froude help bc <type> for one)\n"
                     "  function1   functions of time (uniformValue, ...)\n";
        return topic.empty() ? 1 : 0;
    }
    if (topic == "bc") {
        froude::BcRegistries r;
        froude::register_bcs(r);
        const auto& bcs = r.vector_bcs;  // every type exists for vectors; noSlip only for them
        if (argc > 2) {
            const std::string name = argv[2];
            if (!bcs.contains(name)) {
                std::cerr << "error: unknown boundary condition '" << name << "'";
                const std::string guess = froude::did_you_mean(name, bcs.names());
                if (!guess.empty()) std::cerr << "; did you mean '" << guess << "'?";
                std::cerr << "\n";
                return 1;
            }
            std::cout << bcs.schema(name).help_text();
            return 0;
        }
        for (const auto& n : bcs.names()) {
            std::string left = "  " + n;
            left.resize(22, ' ');
            std::cout << left << bcs.schema(n).summary() << (r.scalar_bcs.contains(n) ? "" : " (vectors only)") << "\n";
        }
        return 0;
    }
    if (topic == "function1") {
        for (const auto& n : froude::function1_types()) std::cout << "  " << n << "\n";
        return 0;
    }
    std::cerr << "error: unknown help topic '" << topic << "'\n  valid choices: bc, function1\n";
    return 1;
}
