// The SPARQL 1.1 parser alone (kb/internal/sparql_parser.h: the lexer, the Bison grammar and
// the rules after it), seeded with the W3C suites' queries. A query it reads must also print.

#include "kb/internal/sparql_parser.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  faultbench::fuzz::refused_or_done([&] {
    const faultbench::kb::internal::SyntaxTree tree =
        faultbench::kb::internal::parse_sparql(faultbench::fuzz::as_text(data, size));
    if (tree.dump().empty()) __builtin_trap();
  });
  return 0;
}
