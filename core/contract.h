#pragma once
// Contracts: one macro family, one failure path (GSL's Expects/Ensures, with the spec clause named).
// OMNITOPO_EXPECTS: precondition; OMNITOPO_ENSURES: postcondition; OMNITOPO_INVARIANT: a type's invariant.
// Policy (CMake OMNITOPO_CONTRACTS): abort (default; tests, fuzz, debug) writes the violation to stderr and
// aborts; report (flight builds) throws ContractViolation for the edge to catch, report and hover.
// A violation is a bug in omnitopo or its caller, never an expected failure: those are returned as Error.

#include <stdexcept>
#include <string>

namespace omnitopo {

/// What kind of contract failed.
enum class ContractKind { Precondition, Postcondition, Invariant };

/// Thrown by a failed contract under the report policy.
class ContractViolation : public std::logic_error {
 public:
  /// kind and clause as the failed macro named them; message is the full text ("omnitopo: precondition DESC-1
  /// violated: <expression> (file:line)"), what() returns it.
  ContractViolation(ContractKind kind, std::string clause, const std::string& message)
      : std::logic_error(message), kind_(kind), clause_(std::move(clause)) {}
  /// Which contract kind failed.
  ContractKind kind() const noexcept { return kind_; }
  /// The spec clause named by the contract (for example "GRAPH-1"), or "" if none.
  const std::string& clause() const noexcept { return clause_; }

 private:
  ContractKind kind_;
  std::string clause_;
};

namespace detail {
/// The single failure path of every contract macro.
[[noreturn]] void contractFailed(ContractKind kind, const char* clause, const char* expr, const char* file, int line);
}  // namespace detail

}  // namespace omnitopo

#define OMNITOPO_CONTRACT_CHECK_(kind, clause, cond)                                                         \
  do {                                                                                                       \
    if (!(cond)) [[unlikely]]                                                                                \
      ::omnitopo::detail::contractFailed(::omnitopo::ContractKind::kind, clause, #cond, __FILE__, __LINE__); \
  } while (false)

/// Precondition naming a spec clause: OMNITOPO_EXPECTS("DESC-1", cond).
#define OMNITOPO_EXPECTS(clause, cond) OMNITOPO_CONTRACT_CHECK_(Precondition, clause, cond)
/// Postcondition naming a spec clause.
#define OMNITOPO_ENSURES(clause, cond) OMNITOPO_CONTRACT_CHECK_(Postcondition, clause, cond)
/// Invariant naming a spec clause.
#define OMNITOPO_INVARIANT(clause, cond) OMNITOPO_CONTRACT_CHECK_(Invariant, clause, cond)
