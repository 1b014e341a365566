// Checked integer division for generated guards and actions: a reported error, never SIGFPE.
#pragma once

#include <limits>
#include <type_traits>

#include "kse/runtime/error.h"

namespace kse::rt {

class Engine;

/// Reports E600 or E601 through `engine`'s error handler (defined in engine.cc).
void ReportArithmeticError(const Engine& engine, ErrorId id);

/// The divisor of a `/` or `%` whose divisor is not a constant: generated code writes
/// `a / k.Divisor(b)` (Engine::Divisor). Left-associative chains stay flat: `a / k.Divisor(b) / k.Divisor(c)`.
template <typename T>
struct CheckedDivisor {
  T value;
  const Engine* engine;
};

/// `a / b` with C++'s types and rounding, except where C++ has no result: an integer `a / 0` is 0
/// (E600) and the lowest value divided by -1 is the lowest value (E601). Floating point is IEEE.
template <typename A, typename B>
auto operator/(A a, CheckedDivisor<B> d) -> decltype(a / d.value) {
  using R = decltype(a / d.value);
  if constexpr (std::is_integral_v<R>) {
    if (d.value == 0) {
      ReportArithmeticError(*d.engine, ErrorId::kDivisionByZero);
      return 0;
    }
    if constexpr (std::is_signed_v<R>) {
      if (static_cast<R>(d.value) == -1 && static_cast<R>(a) == std::numeric_limits<R>::min()) {
        ReportArithmeticError(*d.engine, ErrorId::kDivisionOverflow);
        return std::numeric_limits<R>::min();
      }
    }
  }
  return a / d.value;
}

/// `a % b` (integers only): `a % 0` is `a` (E600), so a == (a / b) * b + a % b still holds, and
/// the lowest value % -1 is 0 (exact: no error).
template <typename A, typename B>
auto operator%(A a, CheckedDivisor<B> d) -> decltype(a % d.value) {
  using R = decltype(a % d.value);
  if (d.value == 0) {
    ReportArithmeticError(*d.engine, ErrorId::kDivisionByZero);
    return static_cast<R>(a);
  }
  if constexpr (std::is_signed_v<R>) {
    if (static_cast<R>(d.value) == -1) return 0;
  }
  return a % d.value;
}

}  // namespace kse::rt
