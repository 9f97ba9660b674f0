// Probe classes for the function-table tests: each counts its calls and
// throws on request, so a test sees whether the wrapper called it and how
// the wrapper mapped what it threw.
#ifndef AIDRL_TESTS_SDK_PROBES_HPP
#define AIDRL_TESTS_SDK_PROBES_HPP

#include <aidrl/sdk/error.hpp>

#include <new>
#include <stdexcept>

namespace sdk_test {

/** What a probe throws on its next call. */
enum class Fault { none, error, bad_alloc, std_exception, unknown };

/** Throws what fault names (an Error carries AIDRL_E_IO). */
inline void raise(Fault fault) {
  switch (fault) {
    case Fault::none: return;
    case Fault::error: throw aidrl::sdk::Error(AIDRL_E_IO, "sensor read failed; check the cable");
    case Fault::bad_alloc: throw std::bad_alloc();
    case Fault::std_exception: throw std::runtime_error("model diverged");
    case Fault::unknown: throw 42;
  }
}

/** Each fault with the status and last_error text the wrapper must give. */
struct FaultCase {
  Fault fault;
  aidrl_status status;
  const char *text;
};
constexpr FaultCase kFaultCases[] = {
    {Fault::error, AIDRL_E_IO, "sensor read failed; check the cable"},
    {Fault::bad_alloc, AIDRL_E_NOMEM, "out of memory"},
    {Fault::std_exception, AIDRL_E_INTERNAL, "model diverged"},
    {Fault::unknown, AIDRL_E_INTERNAL, "unknown exception"},
};

}  // namespace sdk_test

#endif  // AIDRL_TESTS_SDK_PROBES_HPP
