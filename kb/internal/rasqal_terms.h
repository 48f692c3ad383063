#pragma once
// Between Rasqal's literals and the store's terms, for the query translation
// (rasqal_query.cc) and the expressions the bench computes inside Rasqal's trees
// (rasqal_functions.cc). Included only where Rasqal is.

#include <rasqal.h>

#include <optional>
#include <string>

#include "kb/internal/sparql_algebra.h"
#include "kb/term.h"

namespace faultbench::kb::internal {

// The RDF term a constant of the query denotes; unsupported() for a kind that has none.
Term term_of(rasqal_literal* l);

// The RDF term an expression computed; nullopt for a value that is no RDF term.
std::optional<Term> value_term(rasqal_literal* l);

// A new Rasqal literal for `t` (the caller owns it). xsd:string and language-tagged literals
// go in plain, as RDF 1.1 equates them.
rasqal_literal* new_rasqal_literal(rasqal_world* world, const Term& t);

}  // namespace faultbench::kb::internal
