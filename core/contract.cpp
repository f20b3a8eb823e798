#include "omnitopo/core/contract.h"

#include <cstdio>
#include <cstdlib>

namespace omnitopo::detail {

namespace {
const char* kindName(ContractKind kind) {
  switch (kind) {
    case ContractKind::Precondition: return "precondition";
    case ContractKind::Postcondition: return "postcondition";
    case ContractKind::Invariant: return "invariant";
  }
  return "contract";
}
}  // namespace

// The only place in core/ that writes anything: a contract failure under the abort policy has nobody else
// to tell before the process ends.
void contractFailed(ContractKind kind, const char* clause, const char* expr, const char* file, int line) {
  std::string message = std::string("omnitopo: ") + kindName(kind) + " " + clause + " violated: " + expr + " (" + file +
                        ":" + std::to_string(line) + ")";
#ifdef OMNITOPO_CONTRACTS_REPORT
  throw ContractViolation(kind, clause, message);
#else
  std::fputs(message.c_str(), stderr);
  std::fputc('\n', stderr);
  std::abort();
#endif
}

}  // namespace omnitopo::detail
