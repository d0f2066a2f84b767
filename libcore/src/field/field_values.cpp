#include "froude/core/field/field_values.hpp"

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

template <class T>
std::vector<T> read_field_values(const Entry& e, std::size_t n) {
    e.mark_read();
    if (e.is_dict()) e.fail("expected field values, found a dictionary", "uniform value or nonuniform List<...> N(...)");
    TokenCursor cur(e.tokens(), e);
    const std::string kind = cur.read_word();
    std::vector<T> v;
    if (kind == "uniform") {
        v.assign(n, cur.read_value<T>());
    } else if (kind == "nonuniform") {
        v = cur.read_list<T>();
        if (v.size() != n) {
            e.fail("field has " + std::to_string(v.size()) + " values but " + std::to_string(n) + " are needed",
                   std::to_string(n) + " values (one per cell or face)");
        }
    } else {
        e.fail("unknown field value kind '" + kind + "'", "", {"uniform", "nonuniform"});
    }
    cur.expect_end();
    return v;
}

template <class T>
std::string write_value(const T& v, int precision) {
    if constexpr (std::is_same_v<T, scalar>) {
        return format_scalar(v, precision);
    } else {
        std::string s = "(";
        for (int c = 0; c < T::n_components; ++c) s += (c ? " " : "") + format_scalar(v[c], precision);
        return s + ")";
    }
}

template <class T>
std::string write_field_values(std::span<const T> values, int precision, bool binary) {
    bool uniform = !values.empty();
    for (const T& x : values) {
        if (!(x == values.front())) {
            uniform = false;
            break;
        }
    }
    if (uniform) return "uniform " + write_value(values.front(), precision);
    std::string s = "nonuniform List<" + std::string(foam_type_name<T>()) + "> " + std::to_string(values.size());
    if (binary) {
        s += "(";
        s.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
        return s + ")";
    }
    s += "\n(\n";
    for (const T& x : values) s += write_value(x, precision) + "\n";
    return s + ")\n";
}

#define FROUDE_INSTANTIATE(T)                                                            \
    template std::vector<T> read_field_values<T>(const Entry&, std::size_t);              \
    template std::string write_field_values<T>(std::span<const T>, int, bool);            \
    template std::string write_value<T>(const T&, int);
FROUDE_INSTANTIATE(scalar)
FROUDE_INSTANTIATE(Vec3)
FROUDE_INSTANTIATE(SymmTensor)
FROUDE_INSTANTIATE(Tensor)
#undef FROUDE_INSTANTIATE

}  // namespace froude
