// froude help: what Froude provides, from the registries themselves.
//   froude help                 the topics
//   froude help bc              boundary conditions, with their summaries
//   froude help bc fixedValue   one condition's parameters
//   froude help function1       the functions of time
//   froude help schemes [kind]  fvSchemes: ddt, grad, interpolation (div), laplacian, snGrad
#include <algorithm>
#include <iostream>

#include "froude/core/bc/register_bcs.hpp"
#include "froude/vof/bc/register_vof_bcs.hpp"
#include "froude/core/field/function1.hpp"
#include "froude/core/schemes/ddt/ddt_scheme.hpp"
#include "froude/core/schemes/grad/grad_scheme.hpp"
#include "froude/core/schemes/interpolation/interpolation_scheme.hpp"
#include "froude/core/util/error.hpp"

namespace {

/// One line per registered name: name, summary, and `note` where `also_in` lacks the name.
template <class R, class Other = R>
void list(const R& registry, const std::string& note = {}, const Other* also_in = nullptr) {
    for (const auto& n : registry.names()) {
        std::string left = "  " + n;
        left.resize(22, ' ');
        std::cout << left << registry.schema(n).summary() << (also_in && !also_in->contains(n) ? note : "") << "\n";
    }
}

int help_schemes(const std::string& kind) {
    if (kind.empty() || kind == "ddt") {
        froude::DdtRegistry r{"ddt scheme"};
        froude::register_ddt_schemes(r);
        std::cout << "ddtSchemes (ddt(U), default, ...):\n";
        list(r);
    }
    if (kind.empty() || kind == "grad") {
        froude::GradRegistry<froude::scalar> r{"gradient scheme"};
        froude::register_grad_schemes(r);
        std::cout << "gradSchemes (grad(p), grad(U), ...): Gauss <interpolation> | leastSquares | cellLimited <grad> k | cellMDLimited <grad> k\n";
        list(r);
    }
    if (kind.empty() || kind == "interpolation" || kind == "div") {
        froude::InterpolationRegistry<froude::scalar> s{"interpolation scheme"};
        froude::InterpolationRegistry<froude::Vec3> v{"interpolation scheme"};
        froude::register_interpolation_schemes(s);
        froude::register_interpolation_schemes(v);
        std::cout << "interpolationSchemes, and divSchemes as [bounded] Gauss <interpolation>:\n";
        list(s, " (scalars only)", &v);
    }
    if (kind.empty() || kind == "laplacian" || kind == "snGrad") {
        std::cout << "laplacianSchemes: Gauss <interpolation> <snGrad>\n"
                     "snGradSchemes:\n"
                     "  orthogonal          (phi_N - phi_P)/|d|\n"
                     "  uncorrected         (phi_N - phi_P)/max(n.d, 0.05|d|)\n"
                     "  corrected           uncorrected + explicit non-orthogonal correction\n"
                     "  limited psi         the correction limited to psi/(1-psi) of the uncorrected part\n";
    }
    if (!kind.empty() && kind != "ddt" && kind != "grad" && kind != "interpolation" && kind != "div" && kind != "laplacian" &&
        kind != "snGrad") {
        std::cerr << "error: unknown scheme kind '" << kind << "'\n  valid choices: ddt, div, grad, interpolation, laplacian, snGrad\n";
        return 1;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string topic = argc > 1 ? argv[1] : "";
    if (topic.empty() || topic == "-help" || topic == "--help") {
        std::cout << "Usage: froude help <topic> [name]\n\nTopics:\n"
                     "  bc          boundary conditions (froude help bc <type> for one)\n"
                     "  function1   functions of time (uniformValue, ...)\n"
                     "  schemes     fvSchemes entries (froude help schemes <ddt|grad|interpolation|laplacian>)\n";
        return topic.empty() ? 1 : 0;
    }
    if (topic == "bc") {
        froude::BcRegistries r;
        froude::register_bcs(r);
        froude::register_vof_bcs(r);
        std::vector<std::string> names = r.vector_bcs.names();
        for (const auto& n : r.scalar_bcs.names())
            if (!r.vector_bcs.contains(n)) names.push_back(n);
        std::sort(names.begin(), names.end());
        auto schema = [&](const std::string& n) -> const froude::ParamSchema& {
            return r.vector_bcs.contains(n) ? r.vector_bcs.schema(n) : r.scalar_bcs.schema(n);
        };
        if (argc > 2) {
            const std::string name = argv[2];
            if (std::find(names.begin(), names.end(), name) == names.end()) {
                std::cerr << "error: unknown boundary condition '" << name << "'";
                const std::string guess = froude::did_you_mean(name, names);
                if (!guess.empty()) std::cerr << "; did you mean '" << guess << "'?";
                std::cerr << "\n";
                return 1;
            }
            std::cout << schema(name).help_text();
            return 0;
        }
        std::size_t width = 0;
        for (const auto& n : names) width = std::max(width, n.size());
        for (const auto& n : names) {
            std::string left = "  " + n;
            left.resize(width + 4, ' ');
            const char* only = !r.scalar_bcs.contains(n) ? " (vectors only)" : !r.vector_bcs.contains(n) ? " (scalars only)" : "";
            std::cout << left << schema(n).summary() << only << "\n";
        }
        return 0;
    }
    if (topic == "schemes") return help_schemes(argc > 2 ? argv[2] : "");
    if (topic == "function1") {
        for (const auto& n : froude::function1_types()) std::cout << "  " << n << "\n";
        return 0;
    }
    std::cerr << "error: unknown help topic '" << topic << "'\n  valid choices: bc, function1, schemes\n";
    return 1;
}
