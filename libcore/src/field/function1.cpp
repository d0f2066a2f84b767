#include "froude/core/field/function1.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"

namespace froude {

namespace {

template <class T>
class Constant final : public Function1<T> {
public:
    explicit Constant(T v) : v_(v) {}
    T value(double) const override { return v_; }
    std::string write() const override { return "constant"; }

private:
    T v_;
};

template <class T>
class Table final : public Function1<T> {
public:
    explicit Table(std::vector<std::pair<double, T>> rows) : rows_(std::move(rows)) {}
    T value(double t) const override {
        if (t <= rows_.front().first) return rows_.front().second;
        if (t >= rows_.back().first) return rows_.back().second;
        const auto it = std::upper_bound(rows_.begin(), rows_.end(), t, [](double x, const auto& r) { return x < r.first; });
        const auto& [t1, v1] = *it;
        const auto& [t0, v0] = *(it - 1);
        const double w = (t - t0) / (t1 - t0);
        return v0 * (1 - w) + v1 * w;
    }
    std::string write() const override { return "table"; }

private:
    std::vector<std::pair<double, T>> rows_;
};

template <class T>
class Sine final : public Function1<T> {
public:
    Sine(double amplitude, double frequency, double t0, T scale, T level)
        : a_(amplitude), f_(frequency), t0_(t0), scale_(scale), level_(level) {}
    T value(double t) const override {
        return a_ * std::sin(2 * std::numbers::pi * f_ * (t - t0_)) * scale_ + level_;
    }
    std::string write() const override { return "sine"; }

private:
    double a_, f_, t0_;
    T scale_, level_;
};

enum class RampShape { linear, quadratic, halfCosine, quarterSine, quarterCosine };

class Ramp final : public Function1<scalar> {
public:
    Ramp(RampShape s, double start, double duration) : shape_(s), start_(start), duration_(duration) {}
    scalar value(double t) const override {
        const double r = std::clamp((t - start_) / duration_, 0.0, 1.0);
        switch (shape_) {
            case RampShape::linear: return r;
            case RampShape::quadratic: return r * r;
            case RampShape::halfCosine: return 0.5 * (1 - std::cos(std::numbers::pi * r));
            case RampShape::quarterSine: return std::sin(0.5 * std::numbers::pi * r);
            case RampShape::quarterCosine: return 1 - std::cos(0.5 * std::numbers::pi * r);
        }
        return r;
    }
    std::string write() const override { return "ramp"; }

private:
    RampShape shape_;
    double start_, duration_;
};

template <class T>
class Scale final : public Function1<T> {
public:
    Scale(std::unique_ptr<Function1<scalar>> s, std::unique_ptr<Function1<T>> v) : s_(std::move(s)), v_(std::move(v)) {}
    T value(double t) const override { return s_->value(t) * v_->value(t); }
    std::string write() const override { return "scale"; }

private:
    std::unique_ptr<Function1<scalar>> s_;
    std::unique_ptr<Function1<T>> v_;
};

const std::vector<std::string> ramp_names{"linearRamp", "quadraticRamp", "halfCosineRamp", "quarterSineRamp", "quarterCosineRamp"};

template <class T>
T read_inline(TokenCursor& cur) {
    return cur.read_value<T>();
}

}  // namespace

std::vector<std::string> function1_types() {
    std::vector<std::string> t{"constant", "uniform", "table", "sine", "scale"};
    t.insert(t.end(), ramp_names.begin(), ramp_names.end());
    return t;
}

template <class T>
std::unique_ptr<Function1<T>> read_function1(const Dict& dict, const std::string& key) {
    const Entry& e = dict.at(key);
    std::string type;
    const Dict* coeffs = &dict;
    std::optional<TokenCursor> cur;
    if (e.is_dict()) {
        coeffs = &e.dict();
        type = coeffs->get<std::string>("type");
    } else {
        e.mark_read();
        cur.emplace(e.tokens(), e);
        if (cur->peek().is_word()) {
            type = cur->read_word();
            if (const Dict* c = dict.sub_or_null(key + "Coeffs")) coeffs = c;
        } else {
            type = "constant";
        }
    }
    const auto types = function1_types();
    if (std::find(types.begin(), types.end(), type) == types.end()) {
        e.fail("unknown function type '" + type + "'", "", types);
    }
    const bool inline_args = cur && !cur->at_end();
    if (type == "constant" || type == "uniform") {
        T v = inline_args ? cur->read_value<T>() : coeffs->get<T>("value");
        if (cur) cur->expect_end();
        return std::make_unique<Constant<T>>(v);
    }
    if (type == "table") {
        std::vector<std::pair<double, T>> rows;
        auto read_rows = [&](TokenCursor& c) {
            c.expect_punct('(');
            while (!c.accept_punct(')')) {
                c.expect_punct('(');
                const double t = c.read_scalar();
                rows.emplace_back(t, c.read_value<T>());
                c.expect_punct(')');
            }
            c.expect_end();
        };
        if (inline_args) {
            read_rows(*cur);
        } else {
            const Entry& v = coeffs->at("values");
            TokenCursor c(v.tokens(), v);
            read_rows(c);
        }
        if (rows.empty()) e.fail("table has no rows", "((t0 value0) (t1 value1) ...)");
        for (std::size_t i = 1; i < rows.size(); ++i) {
            if (!(rows[i].first > rows[i - 1].first)) e.fail("table times must increase", "increasing times");
        }
        return std::make_unique<Table<T>>(std::move(rows));
    }
    if (type == "sine") {
        const double amplitude = coeffs->get<double>("amplitude");
        const double frequency = coeffs->get<double>("frequency");
        const double t0 = coeffs->get_or<double>("t0", 0.0);
        T scale{};
        if constexpr (std::is_same_v<T, scalar>) {
            scale = coeffs->get_or<double>("scale", 1.0);
        } else {
            scale = coeffs->get<T>("scale");
        }
        const T level = coeffs->contains("level") ? coeffs->get<T>("level") : T{};
        return std::make_unique<Sine<T>>(amplitude, frequency, t0, scale, level);
    }
    if (type == "scale") {
        return std::make_unique<Scale<T>>(read_function1<scalar>(*coeffs, "scale"), read_function1<T>(*coeffs, "value"));
    }
    // A ramp: scalar only.
    if constexpr (std::is_same_v<T, scalar>) {
        const auto shape = static_cast<RampShape>(std::find(ramp_names.begin(), ramp_names.end(), type) - ramp_names.begin());
        const double duration = coeffs->get<double>("duration");
        if (duration <= 0) coeffs->at("duration").fail("ramp duration must be positive", "a number > 0");
        return std::make_unique<Ramp>(shape, coeffs->get_or<double>("start", 0.0), duration);
    } else {
        e.fail("'" + type + "' gives a scalar, but this entry needs a " + std::string(foam_type_name<T>()),
               "scale with scale " + type + " and value (a " + std::string(foam_type_name<T>()) + ")");
    }
}

template std::unique_ptr<Function1<scalar>> read_function1(const Dict&, const std::string&);
template std::unique_ptr<Function1<Vec3>> read_function1(const Dict&, const std::string&);
template std::unique_ptr<Function1<SymmTensor>> read_function1(const Dict&, const std::string&);
template std::unique_ptr<Function1<Tensor>> read_function1(const Dict&, const std::string&);

}  // namespace froude
