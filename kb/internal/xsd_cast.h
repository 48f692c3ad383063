#pragma once
// SPARQL 1.1's XPath constructor functions (section 17.5): xsd:string, xsd:boolean,
// xsd:integer, xsd:decimal, xsd:float and xsd:double applied to a term, by XPath and XQuery
// Functions and Operators 3.1, section 19 (casting), with its canonical lexical forms.

#include <optional>
#include <string_view>

#include "kb/term.h"

namespace faultbench::kb::internal {

// Whether `datatype` is one of the six casts.
bool is_xsd_cast(std::string_view datatype);

// `value` cast to `datatype`; nullopt where the cast is an error (a lexical form outside the
// target's space, NaN or an infinity to an integer or a decimal, a blank node, an IRI to
// anything but a string).
std::optional<Term> xsd_cast(const Term& value, std::string_view datatype);

}  // namespace faultbench::kb::internal
