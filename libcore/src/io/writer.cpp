#include "froude/core/io/writer.hpp"

#include <charconv>
#include <sstream>

namespace froude {

std::string foam_header(const HeaderInfo& h) {
    std::ostringstream os;
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "  =========                 |\n"
          "  \\\\      /  F ield         | Written by Froude (OpenFOAM format)\n"
          "   \\\\    /   O peration     |\n"
          "    \\\\  /    A nd           |\n"
          "     \\\\/     M anipulation  |\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n"
          "    version     2.0;\n"
       << "    format      " << (h.binary ? "binary" : "ascii") << ";\n";
    if (h.binary) os << "    arch        \"LSB;label=" << (sizeof(label) * 8) << ";scalar=64\";\n";
    os << "    class       " << h.class_name << ";\n";
    if (!h.note.empty()) os << "    note        \"" << h.note << "\";\n";
    if (!h.location.empty()) os << "    location    \"" << h.location << "\";\n";
    os << "    object      " << h.object << ";\n}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return os.str();
}

std::string foam_footer() {
    return "\n\n// ************************************************************************* //\n";
}

std::string format_vector(const Vec3& v, int precision) {
    return "(" + format_scalar(v[0], precision) + " " + format_scalar(v[1], precision) + " " + format_scalar(v[2], precision) + ")";
}

std::string format_scalar(double v, int precision) {
    // Same text as a C++ stream in general format at this precision (printf's %g), much faster.
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
    return std::string(buf, r.ptr);
}

std::string write_tokens(const Tokens& tokens) {
    std::string s;
    const Token* prev = nullptr;
    for (const Token& t : tokens) {
        const bool no_space = !prev || prev->is_punct('(') || prev->is_punct('[') || t.is_punct(')') ||
                              t.is_punct(']');
        if (!no_space) s += ' ';
        if (t.kind == TokenKind::Block && t.block) {
            const NumericBlock& b = *t.block;
            const std::size_t nc = static_cast<std::size_t>(b.n_components);
            s += std::to_string(b.n_items()) + "\n(\n";
            for (std::size_t i = 0; i < b.n_items(); ++i) {
                if (nc > 1) s += '(';
                for (std::size_t c = 0; c < nc; ++c) {
                    if (c) s += ' ';
                    s += format_scalar(b.values[i * nc + c], 15);
                }
                s += nc > 1 ? ")\n" : "\n";
            }
            s += ")\n";
        } else {
            s += t.spelling();
        }
        prev = &t;
    }
    return s;
}

std::string write_dict_entries(const Dict& d, int indent) {
    std::string s;
    const std::string pad(static_cast<std::size_t>(indent) * 4, ' ');
    for (std::size_t i = 0; i < d.size(); ++i) {
        const Entry& e = d.entry(i);
        const std::string key = e.is_pattern() ? "\"" + e.key() + "\"" : e.key();
        if (e.is_dict()) {
            s += pad + key + "\n" + pad + "{\n";
            s += write_dict_entries(*e.raw_dict(), indent + 1);
            s += pad + "}\n";
        } else {
            std::string k = key;
            if (k.size() < 16) k.resize(16, ' ');
            else k += ' ';
            s += pad + k + write_tokens(e.tokens()) + ";\n";
        }
    }
    return s;
}

}  // namespace froude
