#pragma once
// Helpers shared by the unit tests.
#include <functional>
#include <string>

namespace froude::test {

/// The message of the exception `f` throws, or "<no error>" (error texts are part of the contract).
inline std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "<no error>";
}

}  // namespace froude::test
